// The gain atlas: a plane of two parameters (K_p × K_i by default), each cell classified by the
// limit-cycle report of core/cycle.h from one initial state (AtlasOptions::initialState, stated
// with every atlas): settles, limit cycle (with its amplitude) or unstable; and, whatever the
// start, by every attractor of the motion's section map (core/attractors.h): a cell with more than
// one attractor (two cycles, or a cycle beside rest or growth) is multistable, a class of its own,
// whose motion from the initial state is kept in AtlasCell::motion. On the Karnopp band a cycling
// cell is the band's when the ideal formulation at the same parameters has no stable cycle at all
// (its section map's fixed points), not merely none reached from the initial state.
//
// Computation: on `threads` std::threads (0: all cores), coarse first: the cells on a grid of
// stride 2^k come before those of stride 2^(k-1), so a view that fills every cell from the
// nearest computed coarser one (coveringCell) refines as cells arrive. progress(cell, done,
// total) is called for every finished cell from the worker that computed it, serialised by a
// mutex; the cancel token is checked between cells and inside every simulation.
#pragma once

#include "core/cancel.h"
#include "core/cycle.h"
#include "core/parameter_table.h"
#include "core/parameters.h"

#include <functional>
#include <optional>
#include <vector>

namespace stickslip {

enum class CellKind : unsigned char { Pending, Settles, LimitCycle, Unstable, Undecided, Invalid, Multistable };
// "pending", "settles", "limit cycle", "unstable", "undecided", "invalid", "multistable"
std::string_view name(CellKind);

struct AtlasAxis {
    const ParameterRow* row = nullptr;  // findSweepRow (core/sweep.h)
    double from = 0.0, to = 1.0;
    int cells = 32;
    bool logarithmic = false;
    // The value of column (row) i: from + i (to - from)/(cells - 1), geometric with
    // logarithmic; both ends are cells. One cell: from.
    double value(int i) const;
};

struct AtlasOptions {
    AtlasAxis x, y;
    State initialState = State(0.0, 0.2, 0.0);
    CycleOptions cycle;             // every cell's report (no period samples, no multiplier)
    bool markBand = true;           // Karnopp band: the ideal map's fixed points on cycling cells
    bool attractors = true;         // every attractor per cell (multistable cells, fold lines)
    int threads = 0;
};
constexpr int kMaxAtlasCells = 250000;
// K_p in [1, 40] × K_i in [10, 400], 32 × 32, Table 2 otherwise; cycle options for the model.
AtlasOptions defaultAtlasOptions(const Parameters& p);
std::optional<ValidationError> validate(const Parameters& p, const AtlasOptions& o);

struct AtlasCell {
    CellKind kind = CellKind::Pending;
    double amplitude = 0.0;   // m, LimitCycle: x at the section
    double period = 0.0;      // s, LimitCycle
    bool bandArtefact = false;  // Karnopp band: the ideal model has no stable cycle here
    int stride = 1;           // the coarse-to-fine level the cell was computed at
    // The verdict of the motion from the initial state (equal to kind unless Multistable).
    CellKind motion = CellKind::Pending;
    unsigned char attractors = 0;    // attractors of the section map (with AtlasOptions::attractors)
    unsigned char fixedPoints = 0;   // fixed points of the section map, stable and unstable
    float smallestCycle = 0.0f, largestCycle = 0.0f;  // m, the stable cycles' amplitudes (0: none)
};

// One point of the Routh–Hurwitz boundary K_d K_p = m K_i in the plane's coordinates.
struct PlanePoint {
    double x = 0.0, y = 0.0;
};

struct AtlasResult {
    Parameters parameters;
    AtlasOptions options;
    std::vector<AtlasCell> cells;  // row-major: index = iy * nx + ix
    // Polylines of K_d K_p = m K_i (frictionless loop, eq. 2) within the plane; empty when
    // neither axis is m, K_p, K_i or K_d, or the boundary misses the plane.
    std::vector<std::vector<PlanePoint>> routhHurwitz;
    bool cancelled = false;
    int computed = 0;
    // Fold lines at the cells' resolution: edges between neighbouring computed cells whose
    // section maps differ by a pair of fixed points (a stable and an unstable cycle are born or
    // meet between them: hunting appears or ends there); a change by one, a cycle leaving the
    // range, is none. Each segment joins the two
    // corners of the shared edge, halfway between the cells' values (foldLines()).
    std::vector<std::pair<PlanePoint, PlanePoint>> folds;

    const AtlasCell& cell(int ix, int iy) const { return cells[static_cast<std::size_t>(iy * options.x.cells + ix)]; }
};

// The computed cell that stands for (ix, iy) while it is pending: itself once computed,
// otherwise the corner cell of the smallest computed coarse block containing it; nullptr when
// none is computed yet.
const AtlasCell* coveringCell(const AtlasResult& atlas, int ix, int iy);

// The order cells are computed in: coarse strides first (each cell index once).
std::vector<int> coarseToFineOrder(int nx, int ny, std::vector<int>* strides = nullptr);

// The Routh–Hurwitz boundary for the plane of two axes, sampled on `samples` points of the x axis.
std::vector<std::vector<PlanePoint>> routhHurwitzBoundary(const Parameters& p, const AtlasAxis& x,
                                                          const AtlasAxis& y, int samples = 256);

// The fold segments of the computed cells (what AtlasResult::folds holds once the atlas is done).
std::vector<std::pair<PlanePoint, PlanePoint>> foldLines(const AtlasResult& atlas);

using AtlasProgress = std::function<void(int cell, const AtlasCell& result, int done, int total)>;

// Preconditions: validate(p, o) (throws std::invalid_argument otherwise).
AtlasResult gainAtlas(const Parameters& p, const AtlasOptions& o, const AtlasProgress& progress = {},
                      const CancelToken& cancel = {});

}  // namespace stickslip
