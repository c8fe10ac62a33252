#include "core/attractors.h"

#include "core/follow.h"
#include "core/geometry.h"
#include "core/parallel.h"
#include "core/simulation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>

namespace stickslip {

std::string_view name(AttractorKind k) {
    switch (k) {
    case AttractorKind::Rest: return "settles";
    case AttractorKind::Cycle: return "limit cycle";
    case AttractorKind::Growth: return "grows";
    }
    return "";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool isFixedStep(const Parameters& p, const SimulationOptions& s) {
    return resolveIntegrator(p, s.integrator) == Integrator::RK4;
}

bool motionIsPaper(const Parameters& p, SectionMap map) {
    return map == SectionMap::Paper || p.formulation == Formulation::Ideal;
}

std::string fmt(double v, int digits = 3) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    return buffer;
}

}  // namespace

State motionSectionState(const Parameters& p, double xb) {
    if (p.formulation == Formulation::Ideal) return mapStartState(p, xb);
    const double v = p.alpha;
    // u = -K_i y - K_p x - K_d v = -F_s (eq. 5): the creep in S1 ends here.
    return State((p.Fs - p.Kp * xb - p.Kd * v) / p.integralGain(), xb, v);
}

MapStep sectionNext(const Parameters& p, SectionMap map, double x, const SimulationOptions& sim,
                    const CancelToken& cancel) {
    if (motionIsPaper(p, map)) return mapNext(p, x, sim, cancel);
    // The band's motion: from break-free at x_b to the next break-free from a stick in S1,
    // sticks followed to their end (core/follow.h).
    SimulationOptions o = sim;
    o.recordSamples = false;
    MapStep step;
    bool stuckInS1 = false;
    const FollowResult f = followMotion(p, motionSectionState(p, x), o, cancel, [&](const Event& e) {
        if (e.kind == EventKind::Stick) {
            stuckInS1 = e.z[1] > 0 && e.t > 0;
            if (stuckInS1) step.stickEntry = e.z[1];
            if (e.z[1] < 0 && step.xOpposite == 0.0) step.xOpposite = e.z[1];
            return true;
        }
        if (e.kind != EventKind::BreakFree) return true;
        if (stuckInS1 && e.z[1] > 0) {
            step.returned = true;
            step.next = e.z[1];
            step.time = e.t;
            return false;
        }
        stuckInS1 = false;
        return true;
    });
    detail::finishReturn(step, f);
    return step;
}

std::optional<double> sectionSlope(const Parameters& p, SectionMap map, double x, const SimulationOptions& sim,
                                   const CancelToken& cancel) {
    if (isFixedStep(p, sim)) {
        std::vector<double> xs, ys;
        for (int j = -3; j <= 3; ++j) {
            const double xi = x * (1.0 + 0.05 * j);
            const MapStep s = sectionNext(p, map, xi, sim, cancel);
            if (!s.returned) return std::nullopt;
            xs.push_back(xi);
            ys.push_back(s.next);
        }
        const QuadraticFit fit = fitQuadratic(xs, ys);
        if (!fit.valid) return std::nullopt;
        return fit.a1 + 2 * fit.a2 * x;
    }
    const double h = 1e-4 * std::abs(x);
    const MapStep a = sectionNext(p, map, x + h, sim, cancel), b = sectionNext(p, map, x - h, sim, cancel);
    if (!a.returned || !b.returned) return std::nullopt;
    return (a.next - b.next) / (2 * h);
}

double returnTimeLimit(const Parameters& p) {
    // Several time constants of the slip mode's loop (eq. 2): its natural period and its
    // damping's time scale; 60 s for the paper's parameters.
    const double tau = std::max(p.Kp > 0 ? std::sqrt(p.m / p.Kp) : 1.0, p.Kp > 0 ? (p.Kd + p.b) / p.Kp : 1.0);
    return std::clamp(60.0 * tau, 60.0, 1e5);
}

AttractorScanOptions defaultAttractorScanOptions(const Parameters& p) {
    AttractorScanOptions o;
    o.simulation.tEnd = returnTimeLimit(p);
    o.simulation.recordSamples = false;
    return o;
}

int AttractorScan::stableCycles() const {
    return static_cast<int>(std::count_if(attractors.begin(), attractors.end(),
                                          [](const Attractor& a) { return a.kind == AttractorKind::Cycle; }));
}

const Attractor* AttractorScan::attractorOf(double x) const {
    for (const Attractor& a : attractors)
        if (x > a.basinFrom && x < a.basinTo) return &a;
    return nullptr;
}

std::string AttractorScan::summary() const {
    if (attractors.empty()) return "no attractor found in " + fmt(from) + " to " + fmt(to) + " m";
    const auto what = [](const Attractor& a) {
        switch (a.kind) {
        case AttractorKind::Rest: return std::string("it settles");
        case AttractorKind::Growth: return std::string("the oscillation grows");
        case AttractorKind::Cycle: return "it hunts at x = " + fmt(a.amplitude) + " m";
        }
        return std::string();
    };
    std::vector<const Attractor*> sections, fromStart;
    for (const Attractor& a : attractors) (a.fromStartOnly ? fromStart : sections).push_back(&a);
    std::string s;
    if (sections.size() == 1) {
        s = "from every stick in S1 " + what(*sections.front());
    } else {
        for (std::size_t i = 0; i < sections.size(); ++i) {
            const Attractor& a = *sections[i];
            if (i == 0) s = "from a stick at x below " + fmt(a.basinTo) + " m " + what(a);
            else if (i + 1 == sections.size()) s += "; above " + fmt(a.basinFrom) + " m " + what(a);
            else s += "; between " + fmt(a.basinFrom) + " and " + fmt(a.basinTo) + " m " + what(a);
        }
    }
    for (const Attractor* a : fromStart)
        s += std::string(s.empty() ? "" : "; ") + "from this start " + what(*a) +
             (a->kind == AttractorKind::Rest ? " (it comes to rest in E_PID, where no stick in S1 leads)"
                                             : " (no stick in S1 leads there)");
    return s;
}

AttractorScan scanAttractors(const Parameters& p, const AttractorScanOptions& o, const CancelToken& cancel) {
    AttractorScan scan;
    scan.map = o.map;
    const bool fixedStep = isFixedStep(p, o.simulation);
    const double scale = p.Fs / p.Kp;
    if (!(scale > 0) || !std::isfinite(scale) || p.control != Control::PID || !(p.integralGain() > 0)) {
        scan.from = scan.to = 0.0;
        return scan;  // no sticking band S1 to take sections on
    }
    const bool adaptive = !(o.from > 0 && o.to > o.from);
    double lo = adaptive ? o.lowFactor * scale : o.from;
    double hi = adaptive ? o.highFactor * scale : o.to;
    const double lowest = o.lowestFactor * scale, highest = o.highestFactor * scale;

    // A return that leaves far above the range is growth: no need to follow it to 1e6.
    AttractorScanOptions bounded = o;
    bounded.simulation.divergenceBound = std::min(o.simulation.divergenceBound, 1e3 * highest);
    // One return takes a few events: a motion that creeps across x = 0 and never returns to S1
    // is not followed through thousands of them.
    bounded.simulation.maxEvents = std::min<long>(o.simulation.maxEvents, 2000);
    // On the event-located engines the step only spaces samples, none of which a return keeps.
    if (!fixedStep) bounded.simulation.step = std::max(o.simulation.step, o.simulation.tEnd / 1e6);
    const SimulationOptions& sim = bounded.simulation;
    std::atomic<long> evaluations{0};
    const auto evaluate = [&](std::vector<double> xs) {
        std::vector<MapPoint> pts(xs.size());
        parallelFor(xs.size(), o.threads, [&](std::size_t i) {
            MapStep s;
            try {
                s = sectionNext(p, o.map, xs[i], sim, cancel);
            } catch (const std::exception&) {
                s = MapStep{};  // a start the engine refuses does not return
            }
            ++evaluations;
            pts[i] = {xs[i], s.returned ? s.next : kNaN, s.returned};
        }, cancel);
        return pts;
    };
    const auto grid = [&](double a, double b, bool includeA, bool includeB) {
        std::vector<double> xs;
        const int n = std::max(2, static_cast<int>(std::ceil(o.pointsPerDecade * std::log10(b / a))) + 1);
        for (int i = 0; i < n; ++i) {
            if ((i == 0 && !includeA) || (i == n - 1 && !includeB)) continue;
            xs.push_back(a * std::pow(b / a, static_cast<double>(i) / (n - 1)));
        }
        return xs;
    };
    std::vector<MapPoint> pts = evaluate(grid(lo, hi, true, true));
    const auto g = [](const MapPoint& m) { return m.returned ? m.next - m.x : kNaN; };
    if (adaptive && o.extend) {
        while (!cancel.cancelled() && lo > lowest && !pts.empty() && pts.front().returned && g(pts.front()) > 0) {
            const double a = std::max(lowest, lo / 10);
            std::vector<MapPoint> more = evaluate(grid(a, lo, true, false));
            pts.insert(pts.begin(), more.begin(), more.end());
            lo = a;
        }
        while (!cancel.cancelled() && hi < highest && !pts.empty() && pts.back().returned && g(pts.back()) > 0) {
            const double b = std::min(highest, hi * 4);
            std::vector<MapPoint> more = evaluate(grid(hi, b, false, true));
            pts.insert(pts.end(), more.begin(), more.end());
            hi = b;
        }
    }
    scan.from = lo;
    scan.to = hi;
    scan.grid = pts;
    if (cancel.cancelled()) {
        scan.cancelled = true;
        scan.evaluations = evaluations;
        return scan;
    }

    // Roots of g, refined; RK4 clusters merged.
    const auto gx = [&](double x) {
        ++evaluations;
        const MapStep s = sectionNext(p, o.map, x, sim, cancel);
        return s.returned ? s.next - x : kNaN;
    };
    std::vector<double> roots = mapRoots(pts, gx, cancel);
    if (fixedStep && roots.size() > 1) {
        std::vector<double> merged;
        std::size_t i = 0;
        while (i < roots.size()) {
            std::size_t j = i;
            while (j + 1 < roots.size() && roots[j + 1] - roots[j] <= kRk4RootMerge * roots[j + 1]) ++j;
            // An even number of sign changes in a cluster is noise around a root-free stretch
            // unless g changes sign across the cluster as a whole: keep it only then.
            const std::size_t count = j - i + 1;
            if (count % 2 == 1) merged.push_back(roots[i + (j - i) / 2]);
            i = j + 1;
        }
        roots = merged;
    }
    for (const double x : roots) {
        if (cancel.cancelled()) break;
        FixedPoint fp;
        fp.x = x;
        const std::optional<double> slope = sectionSlope(p, o.map, x, sim, cancel);
        evaluations += fixedStep ? 7 : 2;
        fp.slope = slope.value_or(kNaN);
        fp.stable = slope && std::abs(*slope) < 1.0;
        // A jump shows as a huge slope, or as |g| large at both sides of the "root" (on RK4 the
        // local quadratic smooths the slope of a jump down to hundreds). Iterates on both sides
        // of a jump from g > 0 below to g < 0 above are driven towards it: it attracts (they
        // bounce around it), a jump the other way repels.
        {
            const double d = 1e-3 * x;
            const double gl = gx(x - d), gr = gx(x + d);
            const bool steep = slope && std::abs(*slope) > kJumpSlope;
            const bool apart = std::isfinite(gl) && std::isfinite(gr) && (gl > 0) != (gr > 0) &&
                               std::abs(gl) > 0.05 * x && std::abs(gr) > 0.05 * x;
            fp.jump = steep || apart;
            if (fp.jump) fp.stable = std::isfinite(gl) && std::isfinite(gr) && gl > 0 && gr < 0;
        }
        scan.fixedPoints.push_back(fp);
        double amplitude = x;
        if (!motionIsPaper(p, o.map)) {
            const MapStep s = sectionNext(p, o.map, x, sim, cancel);
            ++evaluations;
            if (s.returned) amplitude = s.stickEntry;
        }
        scan.amplitudes.push_back(amplitude);
    }

    // The ends of the range.
    const MapPoint* bottom = nullptr;
    for (const MapPoint& m : pts) {
        bottom = &m;
        break;
    }
    const MapPoint* top = pts.empty() ? nullptr : &pts.back();
    const double firstRoot = scan.fixedPoints.empty() ? kInf : scan.fixedPoints.front().x;
    const double lastRoot = scan.fixedPoints.empty() ? 0.0 : scan.fixedPoints.back().x;
    // The first returned point below the lowest root tells what happens below it.
    scan.contractsBelow = false;
    for (const MapPoint& m : pts) {
        if (m.x >= firstRoot) break;
        if (m.returned) {
            scan.contractsBelow = g(m) < 0;
            break;
        }
    }
    if (bottom && !bottom->returned && firstRoot == kInf) scan.contractsBelow = false;
    // Growth is read at the top itself: a top that did not return within its time limit says
    // nothing (a fixed point may lie beyond the points that did return).
    scan.growsAbove = top && top->returned && top->x > lastRoot && g(*top) > 0;
    // A top that does not return because the motion leaves: growth.
    if (top && !top->returned) {
        const MapStep s = sectionNext(p, o.map, top->x, sim, cancel);
        if (s.stopReason == StopReason::Diverged || s.stopReason == StopReason::NonFinite) scan.growsAbove = true;
    }

    // Attractors in order: Rest below, the stable cycles, Growth above; unstable points bound them.
    double boundary = 0.0;
    const auto add = [&](Attractor a) {
        a.basinFrom = boundary;
        scan.attractors.push_back(a);
    };
    bool open = false;  // an attractor whose basin has not been closed by an unstable point
    if (scan.contractsBelow) {
        add({AttractorKind::Rest, 0.0, 0.0, 0.0, 0.0, 0.0});
        open = true;
    }
    for (std::size_t i = 0; i < scan.fixedPoints.size(); ++i) {
        const FixedPoint& fp = scan.fixedPoints[i];
        if (fp.stable) {
            add({AttractorKind::Cycle, fp.x, scan.amplitudes[i], fp.slope, 0.0, 0.0});
            open = true;
        } else {
            if (open) scan.attractors.back().basinTo = fp.x;
            open = false;
            boundary = fp.x;
        }
    }
    if (scan.growsAbove) {
        add({AttractorKind::Growth, 0.0, 0.0, 0.0, 0.0, 0.0});
        open = true;
    }
    if (open) scan.attractors.back().basinTo = kInf;
    // Two neighbouring attractors without an unstable point between them (a boundary the scan did
    // not resolve, e.g. no return in between): split at the geometric middle.
    for (std::size_t i = 0; i + 1 < scan.attractors.size(); ++i) {
        Attractor& a = scan.attractors[i];
        Attractor& b = scan.attractors[i + 1];
        if (a.basinTo == 0.0 || a.basinTo > b.basinFrom) {
            const double left = a.kind == AttractorKind::Cycle ? a.x : scan.from;
            const double right = b.kind == AttractorKind::Cycle ? b.x : scan.to;
            a.basinTo = b.basinFrom = std::sqrt(left * right);
        }
    }
    scan.evaluations = evaluations;
    scan.cancelled = cancel.cancelled();
    return scan;
}

}  // namespace stickslip
