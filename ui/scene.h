// Scene: one immutable snapshot of everything the views draw, produced off the GUI thread by the
// compute worker from the ExplorerModel's parameters. Views only read it.
#pragma once

#include "core/iteration_map.h"
#include "core/linear_analysis.h"
#include "core/paper_tables.h"
#include "core/parameters.h"
#include "core/trajectory.h"

#include <QMetaType>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace stickslip::ui {

struct Scene {
    Parameters parameters;
    SimulationOptions simulation;
    State initialState = State(0.0, 0.2, 0.0);

    Trajectory main;                     // from initialState
    std::vector<State> launchedStarts;   // click-launched initial states, in launch order
    std::vector<Trajectory> launched;    // their trajectories (same order)

    std::optional<MapResult> map;        // present when an iteration-map view wants it
    double cobwebStart = 0.3;            // m, x_0 of the cobweb drawn on the map

    LinearAnalysis linear;               // frictionless loop (eq. 2)
    LinearAnalysis linearViscous;        // with b added to K_d
    std::optional<PaperCase> paperCase;  // values to show beside the computed ones
    unsigned long generation = 0;        // increases with every request
};

using ScenePtr = std::shared_ptr<const Scene>;

}  // namespace stickslip::ui

Q_DECLARE_METATYPE(stickslip::ui::ScenePtr)
