#include "core/sweep.h"

#include "core/cycle.h"
#include "core/iteration_map.h"
#include "core/parallel.h"
#include "core/rk4_batch.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

namespace stickslip {

const ParameterRow* findSweepRow(std::string_view name) {
    const ParameterRow* row = findParameterRow(name);
    if (!row) row = findParameterRowByOption(name);
    return row && row->parameter ? row : nullptr;
}

std::string sweepRowList() {
    std::string list;
    for (const ParameterRow& row : parameterRows()) {
        if (!row.parameter) continue;
        if (!list.empty()) list += ", ";
        list += std::string(row.key);
    }
    return list;
}

std::vector<double> sweepValues(double from, double to, int points, bool logarithmic) {
    std::vector<double> values;
    if (points < 1) return values;
    if (points == 1) return {from};
    for (int i = 0; i < points; ++i) {
        const double f = static_cast<double>(i) / (points - 1);
        values.push_back(logarithmic ? from * std::pow(to / from, f) : from + f * (to - from));
    }
    values.back() = to;
    return values;
}

SweepOptions defaultSweepOptions() {
    SweepOptions o;
    o.simulation.tEnd = 60.0;
    o.simulation.recordSamples = false;
    return o;
}

std::optional<ValidationError> validate(const Parameters& p, const SweepOptions& o) {
    if (!o.row || !o.row->parameter)
        return ValidationError{"param", "the sweep needs a parameter among " + sweepRowList()};
    if (!std::isfinite(o.from) || !std::isfinite(o.to))
        return ValidationError{"from", "the sweep range must be finite"};
    if (!(o.from != o.to)) return ValidationError{"from", "the sweep range is empty (from = to)"};
    if (o.logarithmic && !(o.from > 0 && o.to > 0))
        return ValidationError{"log", "a logarithmic sweep needs from > 0 and to > 0"};
    if (o.points < 2 || o.points > kMaxSweepPoints)
        return ValidationError{"points", "the sweep takes 2 to " + std::to_string(kMaxSweepPoints) + " points"};
    if (o.scanPoints < 3) return ValidationError{"scanPoints", "the scan needs at least 3 points"};
    if (o.mapFrom != 0.0 || o.mapTo != 0.0) {
        if (!(o.mapFrom > 0 && o.mapFrom < o.mapTo))
            return ValidationError{"mapFrom", "the map range must satisfy 0 < from < to"};
    }
    if (p.control != Control::PID)
        return ValidationError{"control", "the sweep follows the iteration map: it needs PID control"};
    return std::nullopt;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The orbit diagram's default start: the middle of the paper-like range [F_s/(40 K_p), 1.5 F_s/K_p].
double defaultOrbitStart(const Parameters& p, const SweepOptions& o) {
    if (o.orbitStart > 0) return o.orbitStart;
    if (o.mapFrom > 0) return 0.5 * (o.mapFrom + o.mapTo);
    return 0.5 * (p.Fs / (40.0 * p.Kp) + 1.5 * p.Fs / p.Kp);
}

struct Evaluator {
    const Parameters& p;
    const SimulationOptions& sim;
    const CancelToken& cancel;
    std::atomic<long>* count;
    // g(x) = map(x) - x, NaN when the motion does not return to S1.
    double operator()(double x) const {
        ++*count;
        const MapStep s = mapNext(p, x, sim, cancel);
        return s.returned ? s.next - x : kNaN;
    }
};

// The root of g in [a, b] (g(a), g(b) of opposite signs) by Brent (mapRoots' bracket rule).
std::optional<double> refine(const Evaluator& g, double a, double ga, double b, double gb, const CancelToken& cancel) {
    if (a > b) {
        std::swap(a, b);
        std::swap(ga, gb);
    }
    const std::vector<MapPoint> bracket{{a, a + ga, true}, {b, b + gb, true}};
    const std::vector<double> roots = mapRoots(bracket, g, cancel);
    if (roots.empty()) return std::nullopt;
    return roots.front();
}

// Continues one root from the prediction xp: a bracket within `width`, doubled up to 5 times, then
// Brent.
std::optional<double> continueRoot(const Evaluator& g, double xp, double width, const CancelToken& cancel) {
    if (!(xp > 0)) return std::nullopt;
    const double g0 = g(xp);
    if (!std::isfinite(g0)) return std::nullopt;
    if (g0 == 0.0) return xp;
    double d = width;
    for (int k = 0; k < 5 && !cancel.cancelled(); ++k, d *= 2) {
        for (const int side : {+1, -1}) {
            const double x1 = xp + side * d;
            if (!(x1 > 0)) continue;
            const double g1 = g(x1);
            if (!std::isfinite(g1)) continue;
            if ((g1 > 0) != (g0 > 0) || g1 == 0.0) return refine(g, xp, g0, x1, g1, cancel);
        }
    }
    return std::nullopt;
}

// The extremum of g over [a, b] that decides whether a pair of roots exists: the minimum of
// phi = sigma g (sigma = -sign of g between the pair, so phi < 0 between the roots), by golden
// section. {x at the minimum, phi there}; phi NaN when a probe does not return.
struct PairMinimum {
    double x = 0.0, phi = kNaN;
};
PairMinimum pairMinimum(const Evaluator& g, double a, double b, double sigma, const CancelToken& cancel) {
    constexpr double r = 0.6180339887498949;
    double c = b - r * (b - a), d = a + r * (b - a);
    double fc = sigma * g(c), fd = sigma * g(d);
    for (int k = 0; k < 40 && !cancel.cancelled(); ++k) {
        if (!std::isfinite(fc) || !std::isfinite(fd)) return {};
        if (b - a <= 1e-9 * std::abs(b) + 1e-13) break;
        if (fc < fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = sigma * g(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = sigma * g(d);
        }
    }
    return fc < fd ? PairMinimum{c, fc} : PairMinimum{d, fd};
}

// One value of the sweep: its parameters, its scan, the roots on branches.
struct ScanRoot {
    double x = 0.0, slope = kNaN;
    bool stable = false;
    int branch = -1;  // the branch it is on (-1: none yet)
};
struct Value {
    Parameters q;
    bool valid = true;
    double width = 0.0;  // the cluster width w of the header
    double noise = 0.0;  // the fixed-step map's noise in g (m), 0 on the smooth engines
    std::vector<ScanRoot> roots;  // sorted by x
};

// The slope map'(x) at a refined root, nullopt when x is no fixed point: a sign change across
// which g jumps (the map is discontinuous there: below it the motion comes to rest, above it
// hunts, say) or a probe that does not return. Smooth engines: the central difference of mapSlope
// (h = 1e-4 max(x, 1e-3 m)), whose two probes also decide the jump: |g(x -+ h)| > 0.1 x (a root
// would need |map'| > 1000 for that). RK4: |g| at x -+ (1e-6 x + w) above 1e-2 x + 10 nu is a
// jump; then mapSlope's local quadratic.
std::optional<double> rootSlope(const Evaluator& g, double x, double width, double noise, bool rk4) {
    if (!rk4) {
        const double h = 1e-4 * std::max(std::abs(x), 1e-3);
        const double gp = g(x + h), gm = g(x - h);
        if (!std::isfinite(gp) || !std::isfinite(gm) || std::max(std::abs(gp), std::abs(gm)) > 0.1 * x) return std::nullopt;
        return 1.0 + (gp - gm) / (2 * h);
    }
    const double d = 1e-6 * x + width;
    const double gl = g(x - d), gr = g(x + d);
    if (!std::isfinite(gl) || !std::isfinite(gr) || std::max(std::abs(gl), std::abs(gr)) > 1e-2 * x + 10.0 * noise)
        return std::nullopt;
    *g.count += 7;
    const std::optional<double> slope = mapSlope(g.p, x, g.sim, g.cancel);
    return slope ? slope : std::optional<double>(kNaN);
}

double clusterWidth(const Parameters& q, const SweepOptions& o, double* noise) {
    const MapRange range = sweepScanRange(q, o);
    if (resolveIntegrator(q, o.simulation.integrator) == Integrator::RK4) {
        *noise = o.simulation.step * q.Fs / std::sqrt(q.m * q.Kp);
        return 5.0 * *noise;
    }
    *noise = 0.0;
    return 1e-9 * range.to;
}

// Cells of the grid that may hide a pair of roots (g of one sign at both ends, but the parabola
// through the cell and a neighbour has its vertex inside the cell, at a value of the other sign
// or within a quarter of the smaller end's |g|) get their midpoint, up to four passes: a pair
// closer than a grid cell, as next to a fold, is seen. Smooth engines only (on RK4 the step
// noise would subdivide everywhere).
void refineHiddenPairs(std::vector<MapPoint>& grid, const Evaluator& g, const CancelToken& cancel) {
    auto gv = [](const MapPoint& m) { return m.next - m.x; };
    for (int pass = 0; pass < 4 && !cancel.cancelled(); ++pass) {
        std::vector<double> mids;
        for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
            const MapPoint& a = grid[i];
            const MapPoint& b = grid[i + 1];
            if (!a.returned || !b.returned) continue;
            const double ga = gv(a), gb = gv(b);
            if ((ga > 0) != (gb > 0) || ga == 0.0 || gb == 0.0) continue;
            bool suspect = false;
            for (const std::size_t k : {i > 0 ? i - 1 : grid.size(), i + 2}) {
                if (k >= grid.size() || !grid[k].returned) continue;
                // The parabola through (a, b, grid[k]) in Newton form; its vertex.
                const double x0 = a.x, x1 = b.x, x2 = grid[k].x;
                const double f01 = (gb - ga) / (x1 - x0), f12 = (gv(grid[k]) - gb) / (x2 - x1);
                const double c2 = (f12 - f01) / (x2 - x0);
                if (c2 == 0.0) continue;
                const double xv = 0.5 * (x0 + x1) - f01 / (2 * c2);
                if (!(xv > x0 && xv < x1)) continue;
                const double gvx = ga + f01 * (xv - x0) + c2 * (xv - x0) * (xv - x1);
                const double side = ga > 0 ? 1.0 : -1.0;
                if (side * gvx < 0.25 * std::min(std::abs(ga), std::abs(gb))) suspect = true;
            }
            if (suspect) mids.push_back(0.5 * (a.x + b.x));
        }
        if (mids.empty()) return;
        for (const double x : mids) {
            const MapStep st = mapNext(g.p, x, g.sim, g.cancel);
            ++*g.count;
            grid.push_back({x, st.next, st.returned});
        }
        std::sort(grid.begin(), grid.end(), [](const MapPoint& l, const MapPoint& r) { return l.x < r.x; });
    }
}

// The scan of one value: g on the grid, every sign change refined, clusters merged, slopes.
void scanValue(Value& v, const SweepOptions& o, const CancelToken& cancel, std::atomic<long>& count) {
    const Parameters& q = v.q;
    const MapRange range = sweepScanRange(q, o);
    const std::vector<double> xs = sweepScanGrid(range, o.scanPoints);
    std::vector<MapPoint> grid(xs.size());
    const bool rk4 = resolveIntegrator(q, o.simulation.integrator) == Integrator::RK4;
    if (rk4) {
        const std::vector<MapStep> steps = detail::mapNextBatchRK4(q, xs, o.simulation, cancel);
        for (std::size_t i = 0; i < xs.size(); ++i) grid[i] = {xs[i], steps[i].next, steps[i].returned};
    } else {
        for (std::size_t i = 0; i < xs.size() && !cancel.cancelled(); ++i) {
            const MapStep s = mapNext(q, xs[i], o.simulation, cancel);
            grid[i] = {xs[i], s.next, s.returned};
        }
    }
    count += static_cast<long>(xs.size());
    // Found adaptively above the range: while the largest sections still grow (g > 0 at the
    // top), a larger cycle may attract; the grid goes on up by factors of 4 to 1e3 F_s/K_p.
    const double highest = 1e3 * q.Fs / q.Kp;
    while (!cancel.cancelled() && !grid.empty() && grid.back().returned && grid.back().next > grid.back().x &&
           grid.back().x < highest) {
        const double top = grid.back().x;
        const int n = std::max(3, o.scanPoints / 4);
        std::vector<double> more;
        for (int i = 1; i <= n; ++i) more.push_back(top * std::pow(4.0, static_cast<double>(i) / n));
        for (const double x : more) {
            const MapStep s = mapNext(q, x, o.simulation, cancel);
            grid.push_back({x, s.next, s.returned});
        }
        count += static_cast<long>(more.size());
    }
    Evaluator g{q, o.simulation, cancel, &count};
    if (!rk4) refineHiddenPairs(grid, g, cancel);
    const std::vector<double> found = mapRoots(grid, g, cancel);
    // Clusters: roots closer than w to the previous one are one root, at the cluster's middle.
    std::vector<double> merged;
    double first = 0.0, last = 0.0;
    for (std::size_t i = 0; i < found.size(); ++i) {
        if (i == 0 || found[i] - last > v.width) {
            if (i > 0) merged.push_back(0.5 * (first + last));
            first = found[i];
        }
        last = found[i];
    }
    if (!found.empty()) merged.push_back(0.5 * (first + last));
    for (const double x : merged) {
        if (cancel.cancelled()) break;
        const std::optional<double> slope = rootSlope(g, x, v.width, v.noise, rk4);
        if (!slope) continue;
        ScanRoot r;
        r.x = x;
        r.slope = *slope;
        r.stable = std::abs(*slope) < 1.0;  // false for NaN
        v.roots.push_back(r);
    }
}

OrbitColumn orbitColumn(const Parameters& p, const SweepOptions& o, int index, double value,
                        const std::vector<double>& stableRoots, const CancelToken& cancel, std::atomic<long>& count) {
    OrbitColumn column;
    column.index = index;
    column.value = value;
    double x = defaultOrbitStart(p, o);
    double older = 0.0;  // the iterate before `before`
    for (int k = 0; k < o.transients + o.orbitSamples && !cancel.cancelled(); ++k) {
        const MapStep s = mapNext(p, x, o.simulation, cancel);
        ++count;
        if (!s.returned) {
            column.end = s.stopReason == StopReason::Settled || s.endedStuck ? OrbitEnd::Settles
                         : s.stopReason == StopReason::Diverged || s.stopReason == StopReason::NonFinite
                             ? OrbitEnd::Leaves
                             : OrbitEnd::NoReturn;
            break;
        }
        const double before = x;
        x = s.next;
        if (s.rests || !(x > 1e-6)) {
            column.end = OrbitEnd::Settles;
            break;
        }
        // Iterates that contract geometrically towards 0 settle (the ideal Coulomb loop's
        // x_{i+1} = a_1 x_i): each stick is followed to its end, so they return for ever. Their
        // Aitken limit lies at 0; a cycle's lies at its amplitude.
        // Not while a stable fixed point of this value lies below: the iterates go there.
        const bool stableBelow = std::any_of(stableRoots.begin(), stableRoots.end(), [&](double r) { return r < x; });
        if (older > 0 && !stableBelow) {
            const double d1 = before - older, d2 = x - before;
            if (d1 < 0 && d2 < 0 && d2 > d1) {
                const double limit = x - d2 * d2 / (d2 - d1);
                if (std::abs(limit) <= 1e-2 * x) {
                    column.end = OrbitEnd::Settles;
                    break;
                }
            }
        }
        older = before;
        if (k >= o.transients) column.xs.push_back(x);
    }
    return column;
}

// A branch under construction: points in the order of the values; `alive` false once joined into
// another.
struct Work {
    std::vector<BranchPoint> points;
    bool alive = true;
};

}  // namespace

MapRange sweepScanRange(const Parameters& p, const SweepOptions& o) {
    if (o.mapFrom > 0) return {o.mapFrom, o.mapTo};
    return {p.Fs / (1000.0 * p.Kp), 2.0 * p.Fs / p.Kp};
}

std::vector<double> sweepScanGrid(const MapRange& range, int points) {
    // Uniform in log(x + c): geometric near the small end, nearly even at the large one.
    const double c = range.to / 40.0;
    const double u0 = std::log(range.from + c), u1 = std::log(range.to + c);
    std::vector<double> xs(static_cast<std::size_t>(std::max(points, 2)));
    for (std::size_t i = 0; i < xs.size(); ++i)
        xs[i] = std::exp(u0 + (u1 - u0) * static_cast<double>(i) / static_cast<double>(xs.size() - 1)) - c;
    xs.front() = range.from;
    xs.back() = range.to;
    return xs;
}

SweepResult continueFixedPoints(const Parameters& base, const SweepOptions& o, const CancelToken& cancel,
                                const SweepProgress& progress) {
    if (auto e = validate(base, o)) throw std::invalid_argument(e->message);
    SweepResult result;
    result.parameters = base;
    result.options = o;
    result.values = sweepValues(o.from, o.to, o.points, o.logarithmic);
    const int n = static_cast<int>(result.values.size());
    SimulationOptions unused;
    const bool smooth = resolveIntegrator(base, o.simulation.integrator) != Integrator::RK4;

    // The parameters at a value, nullopt when they fail validation (with the reason in *why).
    auto parametersAt = [&](double value, std::string* why) -> std::optional<Parameters> {
        Parameters q = base;
        o.row->set(q, unused, value);
        auto error = validate(q);
        if (!error && !(q.Kp > 0)) error = ValidationError{"Kp", "the map range needs Kp > 0"};
        if (!error) {
            MapOptions mo;
            mo.simulation = o.simulation;
            const MapRange range = sweepScanRange(q, o);
            mo.from = range.from;
            mo.to = range.to;
            mo.points = o.scanPoints;
            error = validate(q, mo);
        }
        if (error) {
            if (why) *why = error->message;
            return std::nullopt;
        }
        return q;
    };
    std::vector<Value> vs(static_cast<std::size_t>(n));
    std::vector<int> validIndices;
    for (int j = 0; j < n; ++j) {
        Value& v = vs[static_cast<std::size_t>(j)];
        std::string why;
        const std::optional<Parameters> q = parametersAt(result.values[static_cast<std::size_t>(j)], &why);
        if (!q) {
            v.valid = false;
            result.skipped.push_back(std::string(o.row->key) + " = " + std::to_string(result.values[static_cast<std::size_t>(j)]) +
                                     ": " + why);
            continue;
        }
        v.q = *q;
        v.width = clusterWidth(v.q, o, &v.noise);
        validIndices.push_back(j);
    }
    auto at = [&](int j) -> Value& { return vs[static_cast<std::size_t>(j)]; };

    // The scans, values in parallel; progress in the order of the values, from this thread.
    std::atomic<long> count{0};
    const int threads = parallelThreads(o.threads, static_cast<std::size_t>(n));
    {
        std::unique_ptr<std::atomic<bool>[]> finished(new std::atomic<bool>[static_cast<std::size_t>(n)]);
        for (int j = 0; j < n; ++j) finished[static_cast<std::size_t>(j)] = !at(j).valid;
        int reported = 0;
        auto report = [&] {
            while (progress && reported < n && finished[static_cast<std::size_t>(reported)] && !cancel.cancelled())
                progress(++reported, n);
        };
        const std::thread::id caller = std::this_thread::get_id();
        parallelFor(validIndices.size(), threads, [&](std::size_t k) {
            const int j = validIndices[k];
            scanValue(at(j), o, cancel, count);
            finished[static_cast<std::size_t>(j)] = true;
            if (std::this_thread::get_id() == caller) report();
        }, cancel);
        report();
    }

    // Linking: the roots of neighbouring valid values joined into branches.
    std::vector<Work> work;
    auto prevValid = [&](int j) {
        for (int k = j - 1; k >= 0; --k)
            if (at(k).valid) return k;
        return -1;
    };
    // The end point of a branch on the side `forward` (its last) or backward (its first); k = 1
    // the one before it.
    auto endPoint = [&](const Work& w, bool forward, std::size_t k = 0) -> const BranchPoint& {
        return forward ? w.points[w.points.size() - 1 - k] : w.points[k];
    };
    auto predict = [&](const Work& w, bool forward, double value) {
        const BranchPoint& e = endPoint(w, forward);
        double xp = e.x;
        if (w.points.size() >= 2) {
            const BranchPoint& d = endPoint(w, forward, 1);
            if (d.value != e.value) xp = e.x + (e.x - d.x) * (value - e.value) / (e.value - d.value);
        }
        return std::clamp(xp, 0.5 * e.x, 2.0 * e.x);
    };
    auto attach = [&](int b, bool forward, int j, std::size_t r) {
        ScanRoot& root = at(j).roots[r];
        root.branch = b;
        const BranchPoint bp{j, result.values[static_cast<std::size_t>(j)], root.x, root.slope, root.stable};
        std::vector<BranchPoint>& pts = work[static_cast<std::size_t>(b)].points;
        if (forward) pts.push_back(bp);
        else pts.insert(pts.begin(), bp);
    };
    // A root found by gap closing at value j: the root there within w if any (its index, or
    // nullopt when that one is on a branch already), else a new root with its slope.
    auto addRoot = [&](int j, double x) -> std::optional<std::size_t> {
        Value& v = at(j);
        for (std::size_t r = 0; r < v.roots.size(); ++r)
            if (std::abs(v.roots[r].x - x) <= v.width) {
                if (v.roots[r].branch >= 0) return std::nullopt;
                return r;
            }
        Evaluator g{v.q, o.simulation, cancel, &count};
        const std::optional<double> slope = rootSlope(g, x, v.width, v.noise, !smooth);
        if (!slope) return std::nullopt;
        ScanRoot root;
        root.x = x;
        root.slope = *slope;
        root.stable = std::abs(*slope) < 1.0;
        const auto it = std::lower_bound(v.roots.begin(), v.roots.end(), x,
                                         [](const ScanRoot& a, double y) { return a.x < y; });
        const std::size_t r = static_cast<std::size_t>(it - v.roots.begin());
        v.roots.insert(it, root);
        return r;
    };
    auto rootIndex = [&](int j, int b) -> std::size_t {
        const Value& v = at(j);
        for (std::size_t r = 0; r < v.roots.size(); ++r)
            if (v.roots[r].branch == b) return r;
        return v.roots.size();
    };
    // Whether two branches' end points at value j are neighbours there (no root in between).
    auto adjacent = [&](int j, int b1, int b2) {
        const std::size_t r1 = rootIndex(j, b1), r2 = rootIndex(j, b2);
        return r1 < at(j).roots.size() && r2 < at(j).roots.size() && (r1 + 1 == r2 || r2 + 1 == r1);
    };
    struct FoldCandidate {
        int present, absent;  // value indices: the pair exists at `present`, not at `absent`
        int lower, upper;     // work branches, by x at `present`
        double xl, xr, sigma, lo, hi;
    };
    std::vector<FoldCandidate> candidates;
    // The pair procedure: two neighbouring branches with ends at jf, continued to jt together:
    // the minimum of phi = sigma g between and around them decides whether the pair is still there.
    auto pairStep = [&](int b1, int b2, int jf, int jt, bool forward) {
        const Work& w1 = work[static_cast<std::size_t>(b1)];
        const Work& w2 = work[static_cast<std::size_t>(b2)];
        int lower = b1, upper = b2;
        if (endPoint(w1, forward).x > endPoint(w2, forward).x) std::swap(lower, upper);
        const Work& wl = work[static_cast<std::size_t>(lower)];
        const Work& wu = work[static_cast<std::size_t>(upper)];
        const double xl = endPoint(wl, forward).x, xr = endPoint(wu, forward).x;
        const double value = result.values[static_cast<std::size_t>(jt)];
        const double pl = predict(wl, forward, value), pu = predict(wu, forward, value);
        Evaluator gf{at(jf).q, o.simulation, cancel, &count};
        const double gm = gf(0.5 * (xl + xr));
        if (!std::isfinite(gm) || gm == 0.0) return false;
        const double sigma = gm > 0 ? -1.0 : 1.0;
        const double delta = std::max(xr - xl, 0.1 * 0.5 * (xl + xr)) + at(jf).width;
        double lo = std::max(std::min(xl, pl) - delta, 0.5 * std::min(xl, pl));
        double hi = std::max(xr, pu) + delta;
        // Not beyond the neighbouring roots, at either value.
        for (const int j : {jf, jt})
            for (const ScanRoot& r : at(j).roots) {
                if (r.branch == lower || r.branch == upper) continue;
                if (r.x < xl && r.x > lo - at(j).width) lo = std::max(lo, 0.5 * (r.x + xl));
                if (r.x > xr && r.x < hi + at(j).width) hi = std::min(hi, 0.5 * (r.x + xr));
            }
        Evaluator gt{at(jt).q, o.simulation, cancel, &count};
        const PairMinimum pm = pairMinimum(gt, lo, hi, sigma, cancel);
        if (!std::isfinite(pm.phi)) return false;
        if (pm.phi < -at(jt).noise) {
            const double glo = gt(lo), ghi = gt(hi);
            if (!(sigma * glo > 0) || !(sigma * ghi > 0)) return false;
            const std::optional<double> rl = refine(gt, lo, glo, pm.x, pm.phi * sigma, cancel);
            const std::optional<double> ru = refine(gt, pm.x, pm.phi * sigma, hi, ghi, cancel);
            if (!rl || !ru || *ru - *rl <= at(jt).width) return false;
            const std::optional<std::size_t> il = addRoot(jt, *rl);
            if (!il) return false;
            at(jt).roots[*il].branch = -3;  // reserved while the other is added (ru - rl > w)
            const std::optional<std::size_t> iu = addRoot(jt, *ru);
            const std::size_t ilNow = rootIndex(jt, -3);
            at(jt).roots[ilNow].branch = -1;
            if (!iu) return false;
            attach(lower, forward, jt, ilNow);
            attach(upper, forward, jt, *iu);
            return true;
        }
        candidates.push_back({jf, jt, lower, upper, xl, xr, sigma, lo, hi});
        return false;
    };
    // A single branch continued from its end at jf to jt by local bracketing around the prediction.
    auto singleStep = [&](int b, int jt, bool forward) -> std::optional<std::size_t> {
        const Work& w = work[static_cast<std::size_t>(b)];
        const double xp = predict(w, forward, result.values[static_cast<std::size_t>(jt)]);
        Evaluator g{at(jt).q, o.simulation, cancel, &count};
        const std::optional<double> x = continueRoot(g, xp, std::max(0.02 * xp, at(jt).width), cancel);
        if (!x) return std::nullopt;
        return addRoot(jt, *x);
    };

    // Forward: each value's roots matched to the predictions of the branches that reached the
    // previous valid value; the rest by gap closing; the roots left over start branches.
    int prev = -1;
    for (const int j : validIndices) {
        if (cancel.cancelled()) break;
        Value& v = at(j);
        std::vector<int> live;
        if (prev >= 0)
            for (std::size_t b = 0; b < work.size(); ++b)
                if (work[b].points.back().index == prev) live.push_back(static_cast<int>(b));
        struct Pair {
            double d;
            int b;
            std::size_t r;
        };
        std::vector<Pair> pairs;
        for (const int b : live) {
            const Work& w = work[static_cast<std::size_t>(b)];
            const double last = w.points.back().x;
            const double xp = predict(w, true, result.values[static_cast<std::size_t>(j)]);
            // With one point there is no slope to extrapolate: a wider window (the clamp of predict).
            const double accept = w.points.size() < 2 ? 0.6 * last
                                                      : std::max({2.0 * std::abs(xp - last), 0.05 * last, 3.0 * v.width});
            for (std::size_t r = 0; r < v.roots.size(); ++r) {
                const double d = std::abs(v.roots[r].x - xp);
                if (d <= accept) pairs.push_back({d, b, r});
            }
        }
        std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
        std::vector<int> matched;
        for (const Pair& pr : pairs) {
            if (v.roots[pr.r].branch >= 0 || std::find(matched.begin(), matched.end(), pr.b) != matched.end()) continue;
            matched.push_back(pr.b);
            attach(pr.b, true, j, pr.r);
        }
        std::vector<int> open;
        for (const int b : live)
            if (std::find(matched.begin(), matched.end(), b) == matched.end()) open.push_back(b);
        std::sort(open.begin(), open.end(),
                  [&](int a, int b) { return work[static_cast<std::size_t>(a)].points.back().x < work[static_cast<std::size_t>(b)].points.back().x; });
        std::vector<bool> handled(open.size(), false);
        for (std::size_t k = 0; k + 1 < open.size(); ++k) {
            if (handled[k] || handled[k + 1] || !adjacent(prev, open[k], open[k + 1])) continue;
            handled[k] = handled[k + 1] = true;
            pairStep(open[k], open[k + 1], prev, j, true);
        }
        for (std::size_t k = 0; k < open.size(); ++k) {
            if (handled[k]) continue;
            if (const std::optional<std::size_t> r = singleStep(open[k], j, true)) attach(open[k], true, j, *r);
        }
        for (std::size_t r = 0; r < v.roots.size(); ++r) {
            if (v.roots[r].branch >= 0) continue;
            work.push_back(Work{});
            attach(static_cast<int>(work.size() - 1), true, j, r);
        }
        prev = j;
    }

    // Backward: a branch that starts after the first valid value is continued towards the lower
    // values; one that runs into the end of another there is joined to it.
    std::vector<bool> done(work.size(), false);
    for (bool progressMade = true; progressMade && !cancel.cancelled();) {
        progressMade = false;
        for (std::size_t b = 0; b < work.size() && !cancel.cancelled(); ++b) {
            if (done[b] || !work[b].alive) continue;
            const int j0 = work[b].points.front().index;
            const int pv = prevValid(j0);
            if (pv < 0) {
                done[b] = true;
                continue;
            }
            progressMade = true;
            int partner = -1;
            for (std::size_t c = 0; c < work.size(); ++c)
                if (c != b && work[c].alive && !done[c] && work[c].points.front().index == j0 &&
                    adjacent(j0, static_cast<int>(b), static_cast<int>(c))) {
                    // The pair's other member must not continue to pv on its own (it was matched).
                    partner = static_cast<int>(c);
                    break;
                }
            if (partner >= 0) {
                if (!pairStep(static_cast<int>(b), partner, j0, pv, false))
                    done[b] = done[static_cast<std::size_t>(partner)] = true;
                continue;
            }
            const Work& w = work[b];
            const double xp = predict(w, false, result.values[static_cast<std::size_t>(pv)]);
            Evaluator g{at(pv).q, o.simulation, cancel, &count};
            const std::optional<double> x = continueRoot(g, xp, std::max(0.02 * xp, at(pv).width), cancel);
            if (!x) {
                done[b] = true;
                continue;
            }
            const std::optional<std::size_t> r = addRoot(pv, *x);
            if (r) {
                attach(static_cast<int>(b), false, pv, *r);
                continue;
            }
            // On a branch already: a join when that branch ends at pv.
            int other = -1;
            for (const ScanRoot& root : at(pv).roots)
                if (std::abs(root.x - *x) <= at(pv).width) other = root.branch;
            if (other >= 0 && static_cast<std::size_t>(other) != b && work[static_cast<std::size_t>(other)].points.back().index == pv) {
                Work& target = work[static_cast<std::size_t>(other)];
                for (const BranchPoint& bp : work[b].points) {
                    target.points.push_back(bp);
                    Value& vv = at(bp.index);
                    for (ScanRoot& root : vv.roots)
                        if (root.branch == static_cast<int>(b)) root.branch = other;
                }
                for (FoldCandidate& fc : candidates) {
                    if (fc.lower == static_cast<int>(b)) fc.lower = other;
                    if (fc.upper == static_cast<int>(b)) fc.upper = other;
                }
                work[b].alive = false;
            }
            done[b] = true;
        }
    }

    // Folds: the parameter by bisection on whether the pair is still there (smooth engines).
    for (const FoldCandidate& fc : candidates) {
        if (cancel.cancelled()) break;
        // A branch of the pair that a later join carried on to the other value: no fold there.
        const auto reaches = [&](int b) {
            const std::vector<BranchPoint>& pts = work[static_cast<std::size_t>(b)].points;
            return std::any_of(pts.begin(), pts.end(), [&](const BranchPoint& bp) { return bp.index == fc.absent; });
        };
        if (reaches(fc.lower) || reaches(fc.upper)) continue;
        Fold f;
        double a = result.values[static_cast<std::size_t>(fc.present)], b = result.values[static_cast<std::size_t>(fc.absent)];
        f.cyclesAbove = a > b;
        f.x = 0.5 * (fc.xl + fc.xr);
        f.located = smooth;
        if (smooth) {
            for (int k = 0; k < 80 && std::abs(b - a) > 1e-4 * 0.5 * std::abs(a + b) && !cancel.cancelled(); ++k) {
                const double m = 0.5 * (a + b);
                const std::optional<Parameters> q = parametersAt(m, nullptr);
                bool present = false;
                if (q) {
                    Evaluator g{*q, o.simulation, cancel, &count};
                    const PairMinimum pm = pairMinimum(g, fc.lo, fc.hi, fc.sigma, cancel);
                    present = std::isfinite(pm.phi) && pm.phi < 0;
                    if (present) f.x = pm.x;
                }
                (present ? a : b) = m;
            }
        }
        f.value = 0.5 * (a + b);
        f.valueError = 0.5 * std::abs(b - a);
        f.branches = {fc.lower, fc.upper};
        const Value& vp = at(fc.present);
        const std::size_t rl = rootIndex(fc.present, fc.lower), ru = rootIndex(fc.present, fc.upper);
        f.stable = {rl < vp.roots.size() && vp.roots[rl].stable, ru < vp.roots.size() && vp.roots[ru].stable};
        result.folds.push_back(f);
    }

    // The branches, in the order of their first value; fold references renumbered.
    std::vector<int> order;
    for (std::size_t b = 0; b < work.size(); ++b)
        if (work[b].alive) order.push_back(static_cast<int>(b));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const BranchPoint& pa = work[static_cast<std::size_t>(a)].points.front();
        const BranchPoint& pb = work[static_cast<std::size_t>(b)].points.front();
        return pa.index != pb.index ? pa.index < pb.index : pa.x < pb.x;
    });
    std::vector<int> number(work.size(), -1);
    for (std::size_t k = 0; k < order.size(); ++k) {
        number[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
        result.branches.push_back(Branch{work[static_cast<std::size_t>(order[k])].points});
    }
    for (Fold& f : result.folds)
        for (int& b : f.branches) b = number[static_cast<std::size_t>(b)];
    std::sort(result.folds.begin(), result.folds.end(), [](const Fold& a, const Fold& b) { return a.value < b.value; });

    // The orbit diagram, values in parallel.
    if (o.orbit && !cancel.cancelled()) {
        result.orbit.resize(static_cast<std::size_t>(n));
        parallelFor(static_cast<std::size_t>(n), threads, [&](std::size_t k) {
            const int j = static_cast<int>(k);
            if (!vs[k].valid) {
                result.orbit[k] = OrbitColumn{j, result.values[k], {}, OrbitEnd::Leaves};
                return;
            }
            std::vector<double> stable;
            for (const ScanRoot& r : vs[k].roots)
                if (r.stable) stable.push_back(r.x);
            result.orbit[k] = orbitColumn(vs[k].q, o, j, result.values[k], stable, cancel, count);
        }, cancel);
        // Invalid values have no column.
        result.orbit.erase(std::remove_if(result.orbit.begin(), result.orbit.end(),
                                          [&](const OrbitColumn& c) { return !vs[static_cast<std::size_t>(c.index)].valid; }),
                           result.orbit.end());
    }
    result.mapEvaluations = count;
    result.cancelled = cancel.cancelled();
    return result;
}

}  // namespace stickslip
