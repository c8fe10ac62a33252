#include "core/atlas.h"

#include "core/attractors.h"
#include "core/parallel.h"
#include "core/sweep.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace stickslip {

std::string_view name(CellKind k) {
    switch (k) {
    case CellKind::Pending: return "pending";
    case CellKind::Settles: return "settles";
    case CellKind::LimitCycle: return "limit cycle";
    case CellKind::Unstable: return "unstable";
    case CellKind::Undecided: return "undecided";
    case CellKind::Invalid: return "invalid";
    case CellKind::Multistable: return "multistable";
    }
    return "";
}

double AtlasAxis::value(int i) const {
    if (cells <= 1) return from;
    const double f = static_cast<double>(i) / (cells - 1);
    if (i == cells - 1) return to;
    return logarithmic ? from * std::pow(to / from, f) : from + f * (to - from);
}

AtlasOptions defaultAtlasOptions(const Parameters& p) {
    AtlasOptions o;
    o.x = {findSweepRow("Kp"), 1.0, 40.0, 32, false};
    o.y = {findSweepRow("Ki"), 10.0, 400.0, 32, false};
    o.cycle = defaultCycleOptions(p);
    o.cycle.recordPeriod = false;
    o.cycle.multiplier = false;
    o.cycle.maxTime = std::max(200.0, 200.0 / 60.0 * returnTimeLimit(p));
    o.cycle.maxCycles = 120;
    // Every cell's attractors on a coarser scan: 4 points a decade, down to 1e-4 F_s/K_p.
    o.cycle.attractorPointsPerDecade = 4;
    o.cycle.attractorLowestFactor = 1e-4;
    // An atlas colours amplitudes: a micrometre is plenty.
    o.cycle.absTolerance = 1e-7;
    o.cycle.relTolerance = 1e-5;
    return o;
}

std::optional<ValidationError> validate(const Parameters& p, const AtlasOptions& o) {
    if (auto e = validate(p, o.cycle.simulation)) return e;
    for (const AtlasAxis* a : {&o.x, &o.y}) {
        const char* which = a == &o.x ? "x" : "y";
        if (!a->row || !a->row->parameter)
            return ValidationError{which, std::string("the atlas's ") + which + " axis needs a parameter among " + sweepRowList()};
        if (!std::isfinite(a->from) || !std::isfinite(a->to))
            return ValidationError{which, std::string("the ") + which + " range must be finite"};
        if (!(a->from < a->to))
            return ValidationError{which, std::string("the ") + which + " range is empty: it needs from < to"};
        if (a->logarithmic && !(a->from > 0))
            return ValidationError{which, std::string("a logarithmic ") + which + " axis needs from > 0"};
        if (a->cells < 1) return ValidationError{which, std::string("the ") + which + " axis needs at least 1 cell"};
    }
    if (o.x.row == o.y.row) return ValidationError{"y", "the atlas's two axes must be different parameters"};
    if (static_cast<long>(o.x.cells) * o.y.cells > kMaxAtlasCells)
        return ValidationError{"cells", "the atlas takes at most " + std::to_string(kMaxAtlasCells) + " cells (nx × ny)"};
    return std::nullopt;
}

std::vector<int> coarseToFineOrder(int nx, int ny, std::vector<int>* strides) {
    std::vector<int> order;
    std::vector<char> done(static_cast<std::size_t>(nx * ny), 0);
    int s = 1;
    while (2 * s < std::max(nx, ny)) s *= 2;
    if (strides) strides->assign(static_cast<std::size_t>(nx * ny), 1);
    for (; s >= 1; s /= 2) {
        for (int iy = 0; iy < ny; iy += s)
            for (int ix = 0; ix < nx; ix += s) {
                const int k = iy * nx + ix;
                if (done[static_cast<std::size_t>(k)]) continue;
                done[static_cast<std::size_t>(k)] = 1;
                order.push_back(k);
                if (strides) (*strides)[static_cast<std::size_t>(k)] = s;
            }
    }
    return order;
}

const AtlasCell* coveringCell(const AtlasResult& atlas, int ix, int iy) {
    const int nx = atlas.options.x.cells, ny = atlas.options.y.cells;
    for (int s = 1; s < 2 * std::max(nx, ny); s *= 2) {
        const AtlasCell& c = atlas.cell(ix - ix % s, iy - iy % s);
        if (c.kind != CellKind::Pending) return &c;
    }
    return nullptr;
}

namespace {

bool inRouthHurwitz(const ParameterRow* row) {
    return row && (row->key == "m" || row->key == "Kp" || row->key == "Ki" || row->key == "Kd");
}

// K_d K_p - m K_i: positive on the stable side (eq. 2 without friction).
double margin(const Parameters& p) { return p.Kd * p.Kp - p.m * p.Ki; }

}  // namespace

std::vector<std::vector<PlanePoint>> routhHurwitzBoundary(const Parameters& p, const AtlasAxis& x,
                                                          const AtlasAxis& y, int samples) {
    std::vector<std::vector<PlanePoint>> lines;
    SimulationOptions unused;
    const bool onX = inRouthHurwitz(x.row), onY = inRouthHurwitz(y.row);
    if (!onY && !onX) return lines;
    // The margin is linear in each of m, K_p, K_i, K_d: solve for one axis along the other.
    const AtlasAxis& along = onY ? x : y;
    const AtlasAxis& solved = onY ? y : x;
    std::vector<PlanePoint> line;
    for (int i = 0; i < samples; ++i) {
        const double f = static_cast<double>(i) / (samples - 1);
        const double a = along.logarithmic ? along.from * std::pow(along.to / along.from, f)
                                           : along.from + f * (along.to - along.from);
        Parameters q = p;
        along.row->set(q, unused, a);
        solved.row->set(q, unused, 0.0);
        const double d = margin(q);
        solved.row->set(q, unused, 1.0);
        const double c = margin(q) - d;
        const double b = c != 0.0 ? -d / c : std::nan("");
        if (std::isfinite(b) && b >= solved.from && b <= solved.to) {
            line.push_back(onY ? PlanePoint{a, b} : PlanePoint{b, a});
        } else if (!line.empty()) {
            lines.push_back(line);
            line.clear();
        }
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

AtlasResult gainAtlas(const Parameters& p, const AtlasOptions& o, const AtlasProgress& progress,
                      const CancelToken& cancel) {
    if (auto e = validate(p, o)) throw std::invalid_argument(e->message);
    AtlasResult result;
    result.parameters = p;
    result.options = o;
    const int nx = o.x.cells, ny = o.y.cells, total = nx * ny;
    result.cells.assign(static_cast<std::size_t>(total), AtlasCell{});
    result.routhHurwitz = routhHurwitzBoundary(p, o.x, o.y);
    std::vector<int> strides;
    const std::vector<int> order = coarseToFineOrder(nx, ny, &strides);

    CycleOptions co = o.cycle;
    co.recordPeriod = false;
    co.multiplier = false;
    co.attractors = o.attractors && p.control == Control::PID;
    std::mutex reporting;
    int done = 0;
    // The cells in coarse-to-fine order, on every core unless o.threads says otherwise.
    parallelFor(static_cast<std::size_t>(total), o.threads, [&](std::size_t k) {
        SimulationOptions unused;
        const int index = order[k];
        const int ix = index % nx, iy = index / nx;
        Parameters q = p;
        o.x.row->set(q, unused, o.x.value(ix));
        o.y.row->set(q, unused, o.y.value(iy));
        AtlasCell cell;
        cell.stride = strides[static_cast<std::size_t>(index)];
        if (validate(q) || validate(q, co.simulation)) {
            cell.kind = CellKind::Invalid;
        } else {
            CycleReport r;
            try {
                r = limitCycle(q, o.initialState, co, cancel);
            } catch (const std::exception&) {
                // A cell the engines refuse (a run past a limit) is invalid, not the atlas's end.
                r = CycleReport{};
                r.verdict = CycleVerdict::Undecided;
                r.reason = "refused";
            }
            if (r.cancelled) return;  // the cell is left pending; no new one starts
            switch (r.verdict) {
            case CycleVerdict::Settles: cell.kind = CellKind::Settles; break;
            case CycleVerdict::LimitCycle: cell.kind = CellKind::LimitCycle; break;
            case CycleVerdict::Unstable: cell.kind = CellKind::Unstable; break;
            case CycleVerdict::Undecided: cell.kind = CellKind::Undecided; break;
            }
            cell.motion = cell.kind;
            cell.amplitude = r.amplitude;
            cell.period = r.period;
            if (r.attractors) {
                const AttractorScan& a = *r.attractors;
                cell.attractors = static_cast<unsigned char>(std::min<std::size_t>(a.attractors.size(), 255));
                cell.fixedPoints = static_cast<unsigned char>(std::min<std::size_t>(a.fixedPoints.size(), 255));
                for (const Attractor& at : a.attractors) {
                    if (at.kind != AttractorKind::Cycle) continue;
                    const float amp = static_cast<float>(at.amplitude);
                    if (cell.smallestCycle == 0.0f || amp < cell.smallestCycle) cell.smallestCycle = amp;
                    cell.largestCycle = std::max(cell.largestCycle, amp);
                }
                if (a.multistable()) cell.kind = CellKind::Multistable;
            }
            if (cell.motion == CellKind::LimitCycle && o.markBand && q.formulation == Formulation::KarnoppBand &&
                q.control == Control::PID && q.integralGain() > 0 && q.Kp > 0 && q.Fs > 0) {
                // The band's cycle when the ideal model has no stable cycle whatever the start.
                Parameters ideal = q;
                ideal.formulation = Formulation::Ideal;
                AttractorScanOptions ao = defaultAttractorScanOptions(ideal);
                ao.simulation = co.simulation;
                ao.simulation.integrator = Integrator::Automatic;
                ao.simulation.tEnd = returnTimeLimit(ideal);
                ao.simulation.recordSamples = false;
                ao.threads = 1;
                ao.pointsPerDecade = co.attractorPointsPerDecade;
                ao.lowestFactor = co.attractorLowestFactor;
                ao.highestFactor = co.attractorHighestFactor;
                AttractorScan is;
                try {
                    is = scanAttractors(ideal, ao, cancel);
                } catch (const std::exception&) {
                    is = AttractorScan{};
                }
                if (is.cancelled) return;
                cell.bandArtefact = is.stableCycles() == 0;
            }
        }
        std::lock_guard<std::mutex> lock(reporting);
        result.cells[static_cast<std::size_t>(index)] = cell;
        ++done;
        if (progress) progress(index, cell, done, total);
    }, cancel);
    result.computed = done;
    result.cancelled = cancel.cancelled() && done < total;
    if (o.attractors) result.folds = foldLines(result);
    return result;
}

std::vector<std::pair<PlanePoint, PlanePoint>> foldLines(const AtlasResult& atlas) {
    std::vector<std::pair<PlanePoint, PlanePoint>> segments;
    const AtlasAxis& ax = atlas.options.x;
    const AtlasAxis& ay = atlas.options.y;
    const int nx = ax.cells, ny = ay.cells;
    // The value halfway between cells i and i + 1 (geometric on a logarithmic axis); the ends
    // of the plane beyond the first and last cells.
    const auto edge = [](const AtlasAxis& a, int i) {
        if (i < 0) return a.value(0);
        if (i >= a.cells - 1) return a.value(a.cells - 1);
        return a.logarithmic ? std::sqrt(a.value(i) * a.value(i + 1)) : 0.5 * (a.value(i) + a.value(i + 1));
    };
    // A fold makes or takes a pair (a stable and an unstable cycle): the count changes by an even
    // number. A change by one is a cycle leaving the range (to infinity where the loop turns
    // unstable, to 0 where it settles), not a fold.
    const auto pairChange = [](const AtlasCell& a, const AtlasCell& b) {
        const int d = std::abs(int(a.fixedPoints) - int(b.fixedPoints));
        return d >= 2 && d % 2 == 0;
    };
    const auto known = [](const AtlasCell& c) {
        return c.kind != CellKind::Pending && c.kind != CellKind::Invalid;
    };
    for (int iy = 0; iy < ny; ++iy)
        for (int ix = 0; ix < nx; ++ix) {
            const AtlasCell& c = atlas.cell(ix, iy);
            if (!known(c)) continue;
            if (ix + 1 < nx) {
                const AtlasCell& r = atlas.cell(ix + 1, iy);
                if (known(r) && pairChange(c, r))
                    segments.push_back({{edge(ax, ix), edge(ay, iy - 1)}, {edge(ax, ix), edge(ay, iy)}});
            }
            if (iy + 1 < ny) {
                const AtlasCell& u = atlas.cell(ix, iy + 1);
                if (known(u) && pairChange(c, u))
                    segments.push_back({{edge(ax, ix - 1), edge(ay, iy)}, {edge(ax, ix), edge(ay, iy)}});
            }
        }
    return segments;
}

}  // namespace stickslip
