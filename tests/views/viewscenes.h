// The scenes the view tests and the gallery draw, built by computeScene as the compute worker
// builds them (so every derived part, geometry, verdicts, field, cobweb and bounds, is there).
#pragma once

#include "ui/compute/compute_worker.h"
#include "ui/scene/scene.h"

#include "core/paper_tables.h"

#include <memory>

namespace stickslip::ui::testscenes {

// Fig. 4-like PD portrait: stiction law of Table 2, PD control with K_d = 1 (as the fig4-pd
// preset: the trajectories spiral), from (y, x, v) = (0, 0.5, 0) and two launched starts. No map
// (PD has none).
inline ScenePtr pdScene() {
    ComputeRequest r;
    r.parameters.control = Control::PD;
    r.parameters.law = SlipLaw::Stiction;
    r.parameters.Kd = 1.0;
    r.simulation.tEnd = 10.0;
    r.initialState = State(0.0, 0.5, 0.0);
    r.launchedStarts = {State(0.0, -2.0, 0.0), State(0.0, 0.1, 1.5)};
    r.wantMap = true;
    r.generation = 1;
    return computeScene(r);
}

// A column of the paper's Tables 3-5 under PID (Table 2 otherwise), with its iteration map and the
// paper's values. Default: Table 4, b = 2 (stiction): a limit cycle.
inline ScenePtr pidScene(const char* paperCase = "table4-b2") {
    ComputeRequest r;
    const PaperCase* paper = findPaperCase(paperCase);
    r.parameters = paper ? paper->parameters() : Parameters{};
    r.simulation.tEnd = 20.0;
    r.initialState = State(0.0, 0.3, 0.0);
    r.launchedStarts = {State(0.02, -0.1, 0.0)};
    r.cobwebStart = 0.3;
    r.wantMap = true;
    r.mapThreads = 2;
    if (paper) r.paperCase = *paper;
    r.generation = 2;
    return computeScene(r);
}

// The PID scene while its map is still being computed (no previous map).
inline ScenePtr pidSceneWithoutMap(const ScenePtr& pid) {
    auto s = std::make_shared<Scene>(*pid);
    markMapPending(nullptr, *s);
    return s;
}

// The scene `next` as its partial delivery shows it while its map is computed: `previous`'s map,
// marked stale.
inline ScenePtr partialScene(const ScenePtr& next, const ScenePtr& previous) {
    auto s = std::make_shared<Scene>(*next);
    markMapPending(previous.get(), *s);
    return s;
}

// A scene with no motion and no map: what a view draws of its frame alone (axes, legend, title).
// The "not blank" tests compare against it.
inline ScenePtr emptyScene(const ScenePtr& like) {
    auto s = std::make_shared<Scene>(*like);
    s->main = std::make_shared<const Trajectory>();
    s->launched.clear();
    s->launchedStarts.clear();
    s->map.reset();
    s->mapStatus = MapStatus::NotWanted;
    s->cobweb = {};
    s->directionField = {};
    s->friction.v.clear();
    s->friction.force.clear();
    return s;
}

}  // namespace stickslip::ui::testscenes
