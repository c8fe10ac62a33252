#include "core/sweep.h"

#include "core/cycle.h"
#include "core/iteration_map.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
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

struct MapRange {
    double from, to;
};

MapRange mapRange(const Parameters& p, const SweepOptions& o) {
    if (o.mapFrom > 0) return {o.mapFrom, o.mapTo};
    return {p.Fs / (40.0 * p.Kp), 1.5 * p.Fs / p.Kp};
}

struct Evaluator {
    const Parameters& p;
    const SimulationOptions& sim;
    const CancelToken& cancel;
    long* count;
    // g(x) = map(x) - x, NaN when the motion does not return to S1.
    double operator()(double x) const {
        ++*count;
        const MapStep s = mapNext(p, x, sim, cancel);
        return s.returned ? s.next - x : kNaN;
    }
};

// Continues one root from the prediction xp: a bracket within a few per cent, then Brent.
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
            if ((g1 > 0) != (g0 > 0) || g1 == 0.0) {
                std::vector<MapPoint> bracket{{std::min(xp, x1), 0.0, true}, {std::max(xp, x1), 0.0, true}};
                const double ga = side > 0 ? g0 : g1, gb = side > 0 ? g1 : g0;
                bracket[0].next = bracket[0].x + ga;
                bracket[1].next = bracket[1].x + gb;
                const std::vector<double> roots = mapRoots(bracket, g, cancel);
                if (roots.empty()) return std::nullopt;
                return roots.front();
            }
        }
    }
    return std::nullopt;
}

OrbitColumn orbitColumn(const Parameters& p, const SweepOptions& o, int index, double value,
                        const CancelToken& cancel, std::atomic<long>& count) {
    OrbitColumn column;
    column.index = index;
    column.value = value;
    const MapRange range = mapRange(p, o);
    double x = o.orbitStart > 0 ? o.orbitStart : 0.5 * (range.from + range.to);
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
        if (older > 0) {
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

}  // namespace

SweepResult continueFixedPoints(const Parameters& base, const SweepOptions& o, const CancelToken& cancel,
                                const SweepProgress& progress) {
    if (auto e = validate(base, o)) throw std::invalid_argument(e->message);
    SweepResult result;
    result.parameters = base;
    result.options = o;
    result.values = sweepValues(o.from, o.to, o.points, o.logarithmic);
    const int n = static_cast<int>(result.values.size());
    SimulationOptions unused;

    // Parameters per value, and which are valid.
    std::vector<Parameters> ps(static_cast<std::size_t>(n), base);
    std::vector<bool> valid(static_cast<std::size_t>(n), true);
    for (int j = 0; j < n; ++j) {
        Parameters& q = ps[static_cast<std::size_t>(j)];
        o.row->set(q, unused, result.values[static_cast<std::size_t>(j)]);
        MapOptions mo;
        mo.simulation = o.simulation;
        const MapRange range = mapRange(q, o);
        mo.from = range.from;
        mo.to = range.to;
        mo.points = o.scanPoints;
        auto error = validate(q);
        if (!error) error = validate(q, mo);
        if (!error && !(q.Kp > 0)) error = ValidationError{"Kp", "the map range needs Kp > 0"};
        if (error) {
            valid[static_cast<std::size_t>(j)] = false;
            result.skipped.push_back(std::string(o.row->key) + " = " + std::to_string(result.values[static_cast<std::size_t>(j)]) +
                                     ": " + error->message);
        }
    }

    // Continuation, value by value.
    struct Live {
        std::size_t branch;
    };
    std::vector<Live> live;
    int sinceScan = o.rescanEvery;  // scan at the first valid value
    for (int j = 0; j < n && !cancel.cancelled(); ++j) {
        if (!valid[static_cast<std::size_t>(j)]) {
            live.clear();  // a gap ends every branch
            sinceScan = o.rescanEvery;
            if (progress) progress(j + 1, n);
            continue;
        }
        const Parameters& q = ps[static_cast<std::size_t>(j)];
        const double value = result.values[static_cast<std::size_t>(j)];
        const MapRange range = mapRange(q, o);
        const double span = range.to - range.from;
        // Two roots closer than this are one (the fixed-step map's noise is about a millimetre).
        const double same = (resolveIntegrator(q, o.simulation.integrator) == Integrator::RK4 ? 1e-2 : 1e-4) * span;
        Evaluator g{q, o.simulation, cancel, &result.mapEvaluations};
        std::vector<double> roots;       // found at this value
        std::vector<Live> next;
        for (const Live& l : live) {
            const Branch& b = result.branches[l.branch];
            const std::size_t m = b.points.size();
            double xp = b.points[m - 1].x;
            const double last = xp;
            if (m >= 2 && b.points[m - 2].index == b.points[m - 1].index - 1) xp = 2 * xp - b.points[m - 2].x;
            xp = std::clamp(xp, 0.5 * last, 2.0 * last);
            const std::optional<double> root = continueRoot(g, xp, std::max(0.02 * std::abs(xp), 1e-4 * span), cancel);
            if (!root) continue;
            const bool merged = std::any_of(roots.begin(), roots.end(),
                                            [&](double r) { return std::abs(r - *root) <= same; });
            if (merged) continue;  // two branches met: a fold
            roots.push_back(*root);
            next.push_back(l);
            BranchPoint bp{j, value, *root, kNaN, false};
            result.branches[l.branch].points.push_back(bp);
        }
        if (++sinceScan >= o.rescanEvery) {
            sinceScan = 0;
            MapOptions mo;
            mo.simulation = o.simulation;
            mo.from = range.from;
            mo.to = range.to;
            mo.points = o.scanPoints;
            mo.threads = o.threads;
            const MapResult scan = iterationMap(q, mo, cancel);
            result.mapEvaluations += static_cast<long>(scan.points.size()) + 40L * static_cast<long>(scan.fixedPoints.size());
            for (const FixedPoint& fp : scan.fixedPoints) {
                const bool known = std::any_of(roots.begin(), roots.end(),
                                               [&](double r) { return std::abs(r - fp.x) <= std::max(same, 1e-3 * span); });
                if (known) continue;
                roots.push_back(fp.x);
                result.branches.push_back(Branch{{BranchPoint{j, value, fp.x, kNaN, false}}});
                next.push_back(Live{result.branches.size() - 1});
            }
        }
        // Stability of every root found at this value.
        for (const Live& l : next) {
            BranchPoint& bp = result.branches[l.branch].points.back();
            const std::optional<double> slope = mapSlope(q, bp.x, o.simulation, cancel);
            result.mapEvaluations += 2;
            bp.slope = slope.value_or(kNaN);
            bp.stable = slope && std::abs(*slope) < 1.0;
        }
        live = next;
        if (progress) progress(j + 1, n);
    }

    // The orbit diagram, values in parallel.
    if (o.orbit && !cancel.cancelled()) {
        result.orbit.resize(static_cast<std::size_t>(n));
        std::atomic<int> nextIndex{0};
        std::atomic<long> count{0};
        auto worker = [&] {
            for (int j = nextIndex++; j < n && !cancel.cancelled(); j = nextIndex++) {
                const std::size_t k = static_cast<std::size_t>(j);
                if (!valid[k]) {
                    result.orbit[k] = OrbitColumn{j, result.values[k], {}, OrbitEnd::Leaves};
                    continue;
                }
                result.orbit[k] = orbitColumn(ps[k], o, j, result.values[k], cancel, count);
            }
        };
        int threads = o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
        threads = std::clamp(threads, 1, n);
        std::vector<std::thread> pool;
        for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
        worker();
        for (auto& t : pool) t.join();
        result.mapEvaluations += count;
        // Invalid values have no column.
        result.orbit.erase(std::remove_if(result.orbit.begin(), result.orbit.end(),
                                          [&](const OrbitColumn& c) { return !valid[static_cast<std::size_t>(c.index)]; }),
                           result.orbit.end());
    }
    result.cancelled = cancel.cancelled();
    return result;
}

}  // namespace stickslip
