#include "core/iteration_map.h"

#include "core/follow.h"
#include "core/geometry.h"
#include "core/parallel.h"
#include "core/rk4_batch.h"
#include "core/simulation.h"
#include "core/step_limits.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>

namespace stickslip {

MapOptions defaultMapOptions(const Parameters& p) {
    MapOptions o;
    if (p.Kp > 0) {
        o.from = p.Fs / (4.0 * p.Kp);
        o.to = 9.0 * p.Fs / (8.0 * p.Kp);
    }
    o.points = 36;
    o.simulation.tEnd = 60.0;  // time limit for one return to S1
    o.simulation.recordSamples = false;
    return o;
}

std::optional<ValidationError> validate(const Parameters& p, const MapOptions& o) {
    if (auto e = validate(p, o.simulation)) return e;
    if (p.control != Control::PID || p.Ki <= 0)
        return ValidationError{"control", "the iteration map needs PID control with Ki > 0 "
                                          "(the sticking band S1 is defined by the integral term)"};
    if (!std::isfinite(o.from) || !std::isfinite(o.to) || !(o.from > 0))
        return ValidationError{"from", "the map range must start at x > 0 m (inside S1)"};
    if (!(o.from < o.to))
        return ValidationError{"from", "the map range must satisfy from < to"};
    if (o.points < 3)
        return ValidationError{"points", "the map needs at least 3 points for its quadratic fit"};
    if (o.points > 100000)
        return ValidationError{"points", "the map takes at most 100000 points"};
    return std::nullopt;
}

State mapStartState(const Parameters& p, double xi) {
    return State(equilibriumSetPID(p).hi - (p.Kp / p.integralGain()) * xi, xi, 0.0);
}

MapStep mapNext(const Parameters& p, double xi, const SimulationOptions& options,
                const CancelToken& cancel) {
    SimulationOptions o = options;
    o.recordSamples = false;
    MapStep step;
    bool leftStart = false;
    // Sticks are followed to their end on the closed form (core/follow.h): the time limit of one
    // return bounds the motion, not the waiting of the integral term.
    const FollowResult f = followMotion(p, mapStartState(p, xi), o, cancel, [&](const Event& e) {
        if (e.kind == EventKind::BreakFree) leftStart = true;
        if (e.kind != EventKind::Stick) return true;
        if (e.z[1] < 0 && step.xOpposite == 0.0) step.xOpposite = e.z[1];
        if (e.z[1] > 0 && (leftStart || e.t > 0)) {
            step.returned = true;
            step.next = e.z[1];
            step.stickEntry = e.z[1];
            step.time = e.t;
            return false;
        }
        return true;
    });
    detail::finishReturn(step, f);
    return step;
}

namespace detail {

void finishReturn(MapStep& step, const FollowResult& f) {
    step.stopReason = f.stoppedByObserver ? StopReason::Observer : f.stopReason;
    step.endedStuck = !step.returned && f.endedStuck;
    step.stuckJumped = f.jumped;
    if (!step.returned && f.rests) {
        // It slides into E_PID without sticking again: the section is 0, the motion at rest.
        step.returned = true;
        step.rests = true;
        step.next = step.stickEntry = 0.0;
        step.time = f.endTime;
    }
}

}  // namespace detail

QuadraticFit fitQuadratic(const std::vector<double>& xs, const std::vector<double>& ys) {
    QuadraticFit fit;
    const int n = static_cast<int>(std::min(xs.size(), ys.size()));
    if (n < 3) return fit;
    Eigen::MatrixXd V(n, 3);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) {
        V(i, 0) = 1.0;
        V(i, 1) = xs[i];
        V(i, 2) = xs[i] * xs[i];
        b[i] = ys[i];
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(V);
    if (qr.rank() < 3) return fit;  // fewer than 3 distinct x: the quadratic is not determined
    const Eigen::Vector3d a = qr.solve(b);
    fit.a0 = a[0];
    fit.a1 = a[1];
    fit.a2 = a[2];
    fit.points = n;
    for (int i = 0; i < n; ++i) fit.maxResidual = std::max(fit.maxResidual, std::abs(fit(xs[i]) - ys[i]));
    fit.valid = a.allFinite() && std::isfinite(fit.maxResidual);
    fit.hasResidual = fit.valid && n > 3;
    return fit;
}

namespace {

// x_{n+1} = f(x_n) until |x_{n+1} - x_n| < 1e-9 (the paper's procedure).
std::optional<double> iterateToFixedPoint(const QuadraticFit& f, double shift, double guess,
                                          int* iterations) {
    double x = guess;
    for (int i = 1; i <= 1000000; ++i) {
        const double next = f(x) + shift;
        if (!std::isfinite(next) || std::abs(next) > 1e6) return std::nullopt;
        if (std::abs(next - x) < 1e-9) {
            if (iterations) *iterations = i;
            return next;
        }
        x = next;
    }
    return std::nullopt;
}

// Brent's method on a bracket [a, b] with f(a) f(b) <= 0.
template <class F>
double brent(F&& f, double a, double b, double fa, double fb, double xtol, const CancelToken& cancel) {
    if (fa == 0) return a;
    if (fb == 0) return b;
    double c = a, fc = fa, d = b - a, e = d;
    for (int iter = 0; iter < 100 && !cancel.cancelled(); ++iter) {
        if ((fb > 0) == (fc > 0)) { c = a; fc = fa; d = e = b - a; }
        if (std::abs(fc) < std::abs(fb)) { a = b; b = c; c = a; fa = fb; fb = fc; fc = fa; }
        const double tol = 2 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * xtol;
        const double m = 0.5 * (c - b);
        if (std::abs(m) <= tol || fb == 0) return b;
        if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
            double p, q, r, s = fb / fa;
            if (a == c) { p = 2 * m * s; q = 1 - s; }
            else {
                q = fa / fc; r = fb / fc;
                p = s * (2 * m * q * (q - r) - (b - a) * (r - 1));
                q = (q - 1) * (r - 1) * (s - 1);
            }
            if (p > 0) q = -q; else p = -p;
            if (2 * p < std::min(3 * m * q - std::abs(tol * q), std::abs(e * q))) { e = d; d = p / q; }
            else { d = m; e = m; }
        } else { d = m; e = m; }
        a = b; fa = fb;
        b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
        fb = f(b);
    }
    return b;
}

}  // namespace

FitFixedPoint fitFixedPoint(const QuadraticFit& fit, double guess) {
    FitFixedPoint r;
    if (!fit.valid) return r;
    const auto x = iterateToFixedPoint(fit, 0.0, guess, &r.iterations);
    if (!x) return r;
    r.found = true;
    r.x = *x;
    // The paper's conservative estimate: fixed points of the band edges f ± max residual.
    if (!fit.hasResidual) {  // 3 points: the fit interpolates, its residual says nothing
        r.epsilon = std::numeric_limits<double>::infinity();
        return r;
    }
    const auto up = iterateToFixedPoint(fit, fit.maxResidual, *x, nullptr);
    const auto down = iterateToFixedPoint(fit, -fit.maxResidual, *x, nullptr);
    r.epsilon = (up && down) ? std::max(std::abs(*up - *x), std::abs(*down - *x))
                             : std::numeric_limits<double>::infinity();
    return r;
}

std::vector<double> mapRoots(const std::vector<MapPoint>& points,
                             const std::function<double(double)>& g, const CancelToken& cancel) {
    std::vector<double> roots;
    for (std::size_t i = 0; i < points.size() && !cancel.cancelled(); ++i) {
        const MapPoint& a = points[i];
        if (!a.returned) continue;
        const double ga = a.next - a.x;
        if (ga == 0.0) { roots.push_back(a.x); continue; }
        if (i + 1 >= points.size()) break;
        const MapPoint& b = points[i + 1];
        if (!b.returned) continue;
        const double gb = b.next - b.x;
        if (gb == 0.0 || (ga > 0) == (gb > 0)) continue;  // a root at b is taken from b
        bool lost = false;
        auto gSafe = [&](double x) {
            const double value = g(x);
            if (!std::isfinite(value)) { lost = true; return 0.0; }  // ends the search at once
            return value;
        };
        const double x = brent(gSafe, a.x, b.x, ga, gb, 1e-10, cancel);
        if (!lost && !cancel.cancelled()) roots.push_back(x);
    }
    return roots;
}

namespace {

// mapRoots for a map evaluated many starts at a time (the RK4 lanes of core/rk4_batch.h): every
// bracket is cut into nine by eight probes per round, all brackets' probes in one batch, and the
// first sub-bracket with a change of sign is kept, down to Brent's tolerance (a width of 1e-10 m
// and a few ulps). The same brackets as mapRoots, the same rule for a probe that does not return
// (the root is dropped), and the end nearer to zero returned; nine rounds take a grid cell to
// 1e-10 m where Brent's method, falling back to bisection on the fixed-step map's step noise,
// needs about forty single evaluations.
template <class EvaluateMany>
std::vector<double> mapRootsBatched(const std::vector<MapPoint>& points, EvaluateMany&& g,
                                    const CancelToken& cancel) {
    constexpr int probes = 8;
    constexpr double xtol = 1e-10;  // as mapRoots' Brent
    struct Root {
        double a, b, ga, gb;
        bool searching = true, lost = false;
    };
    std::vector<Root> roots;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const MapPoint& a = points[i];
        if (!a.returned) continue;
        const double ga = a.next - a.x;
        if (ga == 0.0) { roots.push_back({a.x, a.x, 0.0, 0.0, false}); continue; }
        if (i + 1 >= points.size()) break;
        const MapPoint& b = points[i + 1];
        if (!b.returned) continue;
        const double gb = b.next - b.x;
        if (gb == 0.0 || (ga > 0) == (gb > 0)) continue;  // a root at b is taken from b
        roots.push_back({a.x, b.x, ga, gb});
    }
    const auto narrow = [&](const Root& r) {
        return r.b - r.a <= 4 * std::numeric_limits<double>::epsilon() * std::max(std::abs(r.a), std::abs(r.b)) + xtol;
    };
    for (Root& r : roots)
        if (r.searching && narrow(r)) r.searching = false;
    std::vector<double> xs;
    for (int round = 0; round < 100 && !cancel.cancelled(); ++round) {
        xs.clear();
        for (const Root& r : roots)
            if (r.searching)
                for (int k = 1; k <= probes; ++k) xs.push_back(r.a + (r.b - r.a) * k / (probes + 1));
        if (xs.empty()) break;
        const std::vector<double> gs = g(xs);
        if (cancel.cancelled()) break;
        std::size_t next = 0;
        for (Root& r : roots) {
            if (!r.searching) continue;
            const double* x = xs.data() + next;
            const double* gx = gs.data() + next;
            next += probes;
            double lo = r.a, glo = r.ga;
            bool found = false;
            for (int k = 0; k < probes && !found; ++k) {
                if (!std::isfinite(gx[k])) {  // a probe that does not return: no root here
                    r.lost = true;
                    r.searching = false;
                    found = true;
                } else if (gx[k] == 0.0) {
                    r.a = r.b = x[k];
                    r.ga = r.gb = 0.0;
                    r.searching = false;
                    found = true;
                } else if ((gx[k] > 0) != (glo > 0)) {
                    r.a = lo;
                    r.ga = glo;
                    r.b = x[k];
                    r.gb = gx[k];
                    found = true;
                } else {
                    lo = x[k];
                    glo = gx[k];
                }
            }
            if (!found) {  // the change is in the last ninth
                r.a = lo;
                r.ga = glo;
            }
            if (r.searching && narrow(r)) r.searching = false;
        }
    }
    std::vector<double> out;
    if (cancel.cancelled()) return out;
    for (const Root& r : roots)
        if (!r.lost) out.push_back(std::abs(r.ga) < std::abs(r.gb) ? r.a : r.b);
    return out;
}

}  // namespace

MapResult iterationMap(const Parameters& p, const MapOptions& o, const CancelToken& cancel) {
    if (auto e = validate(p, o)) throw std::invalid_argument(e->message);
    MapResult result;
    result.parameters = p;
    result.options = o;
    result.warnings = stepWarnings(p, o.simulation);
    const int n = o.points;
    result.points.resize(static_cast<std::size_t>(n));
    const double dx = (o.to - o.from) / (n - 1);

    const int threads = parallelThreads(o.threads, static_cast<std::size_t>(n));
    const auto xAt = [&](int i) { return i == n - 1 ? o.to : o.from + i * dx; };
    // On the fixed-step engine the starts go through the lanes of core/rk4_batch.h, one
    // contiguous share of the points per thread, each share started whatever the token says
    // (the lanes check it themselves).
    const bool batch = resolveIntegrator(p, o.simulation.integrator) == Integrator::RK4;
    if (batch) {
        parallelFor(static_cast<std::size_t>(threads), threads, [&](std::size_t share) {
            const int first = static_cast<int>(share) * n / threads, last = static_cast<int>(share + 1) * n / threads;
            std::vector<double> xs;
            for (int i = first; i < last; ++i) xs.push_back(xAt(i));
            const std::vector<MapStep> steps = detail::mapNextBatchRK4(p, xs, o.simulation, cancel);
            for (int i = first; i < last; ++i) {
                const MapStep& s = steps[static_cast<std::size_t>(i - first)];
                result.points[static_cast<std::size_t>(i)] = {xAt(i), s.next, s.returned};
            }
        });
    } else {
        parallelFor(static_cast<std::size_t>(n), threads, [&](std::size_t k) {
            const int i = static_cast<int>(k);
            const double xi = xAt(i);
            const MapStep s = mapNext(p, xi, o.simulation, cancel);
            result.points[k] = {xi, s.next, s.returned};
        }, cancel);
    }
    if (cancel.cancelled()) {
        result.cancelled = true;
        return result;
    }

    std::vector<double> xs, ys;
    for (const MapPoint& pt : result.points)
        if (pt.returned) { xs.push_back(pt.x); ys.push_back(pt.next); }
    result.fit = fitQuadratic(xs, ys);
    result.fitFixed = fitFixedPoint(result.fit, 0.5 * (o.from + o.to));

    if (o.findMapFixedPoints) {
        const bool smooth = resolveIntegrator(p, o.simulation.integrator) != Integrator::RK4;
        auto g = [&](double x) {
            const MapStep s = mapNext(p, x, o.simulation, cancel);
            return s.returned ? s.next - x : std::numeric_limits<double>::quiet_NaN();
        };
        const std::vector<double> roots =
            batch ? mapRootsBatched(result.points,
                                    [&](const std::vector<double>& starts) {
                                        const std::vector<MapStep> steps =
                                            detail::mapNextBatchRK4(p, starts, o.simulation, cancel);
                                        std::vector<double> values(starts.size());
                                        for (std::size_t i = 0; i < starts.size(); ++i)
                                            values[i] = steps[i].returned
                                                            ? steps[i].next - starts[i]
                                                            : std::numeric_limits<double>::quiet_NaN();
                                        return values;
                                    },
                                    cancel)
                  : mapRoots(result.points, g, cancel);
        for (const double x : roots) {
            if (cancel.cancelled()) break;
            FixedPoint fp;
            fp.x = x;
            if (smooth) {
                const double h = 1e-4 * (o.to - o.from);
                const double gp = g(x + h), gm = g(x - h);
                fp.slope = 1.0 + (gp - gm) / (2 * h);
            } else {
                // The fixed-step map carries step noise; take the slope of a local least-squares
                // quadratic through the neighbouring grid points instead.
                std::vector<double> lx, ly;
                for (const MapPoint& q : result.points)
                    if (q.returned && std::abs(q.x - x) <= 3.5 * dx) { lx.push_back(q.x); ly.push_back(q.next); }
                const QuadraticFit local = fitQuadratic(lx, ly);
                fp.slope = local.valid ? local.a1 + 2 * local.a2 * x : std::nan("");
            }
            fp.stable = std::isfinite(fp.slope) && std::abs(fp.slope) < 1.0;
            result.fixedPoints.push_back(fp);
        }
        if (cancel.cancelled()) result.cancelled = true;
    }
    return result;
}

}  // namespace stickslip
