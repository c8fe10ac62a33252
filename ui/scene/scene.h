// Scene: one immutable snapshot of everything the views draw, built off the GUI thread by
// buildScene() (ui/compute/compute_worker.h) from the ExplorerModel's state. Views only read it: every
// number a view shows (geometry, verdicts, the direction field, the cobweb, the bounds to show)
// and the reason when something is not available are here; no view calls the physics.
//
// Trajectories are shared (TrajectoryPtr): a scene that launches one more trajectory shares the
// others with the previous scene, and the partial delivery of a request (trajectories first, the
// map later) shares them with the complete one.
#pragma once

#include "core/attractors.h"
#include "core/cobweb.h"
#include "core/cycle.h"
#include "core/direction_field.h"
#include "core/friction_curve.h"
#include "core/geometry.h"
#include "core/iteration_map.h"
#include "core/linear_analysis.h"
#include "core/paper_tables.h"
#include "core/parameters.h"
#include "core/trajectory.h"

#include <QMetaType>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace stickslip::ui {

using TrajectoryPtr = std::shared_ptr<const Trajectory>;

// A region of a plane to show: [xLo, xHi] × [yLo, yHi] in the plane's units, before any margin.
struct PlaneBounds {
    double xLo = 0.0, xHi = 0.0, yLo = 0.0, yHi = 0.0;
    bool valid = false;
    void include(double x, double y);
    void include(const PlaneBounds& other);
};

// The paper's sets for these parameters (eqs. 8-10) and the break-free time of the initial state.
struct SceneGeometry {
    bool pid = true;             // PID control (the phase space is (y, x, v))
    // PID with K_i > 0: the sticking band S, its halves S1 (x > 0) and S2 (x < 0) and E_PID exist.
    bool stickingBand = true;
    Interval ePD;                // E_PD = {v = 0, |x| <= F_s/K_p} (eq. 8); both ends finite when K_p > 0
    Interval ePID;               // E_PID = {x = v = 0, |y| <= F_s/K_i} (eq. 9), when stickingBand
    double bandRatio = 0.0;      // r = K_p/K_i: S = {y_L <= y + r x <= y_H} (eq. 10), when stickingBand
    // Where the S1 and S2 labels go in the (y, x) plane: on the band's centre line y = -r x beyond
    // the largest |x| of the motion (so not on the orbits).
    double labelX = 0.0;
    Region initialRegion = Region::P;  // where the initial state lies (eq. 10 and the regions P, N)
    // t_sf - t_po: how long the initial state stays stuck before the integral term breaks it free
    // (s); +inf when it is not stuck in S1/S2 or never breaks free.
    double breakFreeTime = std::numeric_limits<double>::infinity();
    // Why there is no sticking band (empty when there is one), e.g. "PD control: no integral term".
    std::string noBandReason;
};

// What the iteration-map view and the analysis panel show about the map.
enum class MapStatus {
    Ready,        // `map` is this scene's map
    Stale,        // `map` is the previous parameters' map, drawn marked "updating…"
    Computing,    // no map yet; it is being computed
    NotWanted,    // no view that shows the map is visible, so none is computed
    Unavailable,  // these parameters have no map: `mapReason` says why
};

// The limit-cycle report (core/cycle.h) of the main trajectory's initial state, and "real or
// the band's?" (bandOrigin) beside it.
enum class CycleStatus {
    Computing,    // not yet delivered (the panel says "analysing the motion…")
    Ready,        // `cycle` is this scene's report
};
enum class OriginStatus {
    NotWanted,    // the analysis panel is hidden: not computed
    NotApplicable,// no cycle, or the ideal formulation (its cycle is the ideal model's own)
    Computing,    // being computed (a later delivery of the same request brings it)
    Ready,        // `origin` is this scene's
};

struct Scene;
using ScenePtr = std::shared_ptr<const Scene>;

struct Scene {
    Parameters parameters;
    SimulationOptions simulation;
    State initialState = State(0.0, 0.2, 0.0);

    TrajectoryPtr main = std::make_shared<const Trajectory>();  // from initialState, never null
    std::vector<State> launchedStarts;   // click-launched initial states, in launch order
    std::vector<TrajectoryPtr> launched; // their trajectories (same order), never null
    // Samples the recorded trajectories dropped for display (core/display_trajectory.h); 0 when
    // every sample is kept.
    std::size_t decimatedSamples = 0;

    SceneGeometry geometry;
    LinearAnalysis linear;               // frictionless loop (eq. 2)
    LinearAnalysis linearViscous;        // with b added to K_d

    FrictionCurve friction;              // F_slip(v), set U (eq. 11), v*, dissipativity (eq. 6)
    DirectionField directionField;       // (x', v') over the (x, v) bounds, at y = initial y

    std::optional<MapResult> map;        // see mapStatus
    // Every fixed point of the paper's map (SectionMap::Paper, restart at v = 0) over the wide
    // adaptive range of core/attractors.h, stable and unstable, with the attractors it implies;
    // computed beside `map` (and kept with it when it is Stale), null without a map.
    std::shared_ptr<const AttractorScan> mapScan;
    MapStatus mapStatus = MapStatus::NotWanted;
    std::string mapReason;               // when Unavailable: why (names the parameter)
    double cobwebStart = 0.3;            // m, x_0 of the cobweb drawn on the map
    Cobweb cobweb;                       // from cobwebStart on `map`
    std::optional<PaperCase> paperCase;  // values to show beside the computed ones

    // Suggested regions to show (before margins): the motion and the paper's sets of each plane.
    PlaneBounds boundsXV, boundsYX, boundsYV;
    PlaneBounds boundsMap;               // x_i, x_{i+1}: the same range on both axes
    double largestSpeed = 0.0;           // max |v| over all trajectories (m/s)

    std::optional<CycleReport> cycle;    // see cycleStatus
    CycleStatus cycleStatus = CycleStatus::Computing;
    // The period of the cycle on the main trajectory's time axis: [t0, t0 + period] from the last
    // section point of the run that still has a whole period after it (time series). Invalid
    // (t0 > t1) when the run shows no whole period.
    double cycleSpanT0 = 1.0, cycleSpanT1 = 0.0;
    std::optional<BandOrigin> origin;    // see originStatus
    OriginStatus originStatus = OriginStatus::NotWanted;
    // This scene is the complete one of its request with `origin` added, nothing else changed: a
    // view that showed the complete scene need not redraw.
    bool originUpdate = false;
    // With originUpdate: the map's wide scan (mapScan) was added too, so the views that show the
    // map (and the panel) redraw; the others need not.
    bool mapScanUpdate = false;

    // Compare (ui/scene/compare.h): the pinned reference run, drawn muted and dashed under the current
    // one in every view; null when none is pinned. Its own `reference` is always null.
    ScenePtr reference;
    std::string referenceSummary;        // "stiction · Karnopp α = 0.001 · b = 0" (legends)
    // The limit cycle's period highlighted in every view (View ▸ Highlight the limit cycle).
    bool showCycle = true;

    unsigned long generation = 0;        // increases with every request

    // All trajectories, the main one first.
    std::vector<const Trajectory*> trajectories() const;
    // Whether `map` is drawn (Ready or Stale).
    bool mapShown() const { return map && (mapStatus == MapStatus::Ready || mapStatus == MapStatus::Stale); }
    // The limit cycle to highlight: the report when it found one and the highlight is on.
    const CycleReport* highlightedCycle() const {
        return showCycle && cycle && cycle->verdict == CycleVerdict::LimitCycle &&
                       cycle->periodSamples.size() > 1
                   ? &*cycle
                   : nullptr;
    }
};

}  // namespace stickslip::ui

Q_DECLARE_METATYPE(stickslip::ui::ScenePtr)
