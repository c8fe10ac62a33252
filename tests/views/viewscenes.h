// The scenes the view tests and the gallery draw, built by calling core as the compute worker does.
#pragma once

#include "ui/scene.h"

#include "core/iteration_map.h"
#include "core/linear_analysis.h"
#include "core/paper_tables.h"
#include "core/simulation.h"

#include <memory>

namespace stickslip::ui::testscenes {

// Fig. 4-like PD portrait: stiction law of Table 2, PD control with K_d = 1 (as the fig4-pd
// preset: the trajectories spiral), from (y, x, v) = (0, 0.5, 0) and two launched starts. No map
// (PD has none).
inline ScenePtr pdScene() {
    auto s = std::make_shared<Scene>();
    s->parameters.control = Control::PD;
    s->parameters.law = SlipLaw::Stiction;
    s->parameters.Kd = 1.0;
    s->simulation.tEnd = 10.0;
    s->initialState = State(0.0, 0.5, 0.0);
    s->main = simulate(s->parameters, s->initialState, s->simulation);
    for (const State& z : {State(0.0, -2.0, 0.0), State(0.0, 0.1, 1.5)}) {
        s->launchedStarts.push_back(z);
        s->launched.push_back(simulate(s->parameters, z, s->simulation));
    }
    s->linear = analyseLinear(s->parameters);
    s->linearViscous = analyseLinear(s->parameters, true);
    s->generation = 1;
    return s;
}

// A column of the paper's Tables 3-5 under PID (Table 2 otherwise), with its iteration map and the
// paper's values. Default: Table 4, b = 2 (stiction): a limit cycle.
inline ScenePtr pidScene(const char* paperCase = "table4-b2") {
    auto s = std::make_shared<Scene>();
    const PaperCase* paper = findPaperCase(paperCase);
    s->parameters = paper ? paper->parameters() : Parameters{};
    s->simulation.tEnd = 20.0;
    s->initialState = State(0.0, 0.3, 0.0);
    s->main = simulate(s->parameters, s->initialState, s->simulation);
    const State z(0.02, -0.1, 0.0);
    s->launchedStarts.push_back(z);
    s->launched.push_back(simulate(s->parameters, z, s->simulation));
    MapOptions o = defaultMapOptions(s->parameters);
    s->map = iterationMap(s->parameters, o);
    s->cobwebStart = 0.3;
    s->linear = analyseLinear(s->parameters);
    s->linearViscous = analyseLinear(s->parameters, true);
    if (paper) s->paperCase = *paper;
    s->generation = 2;
    return s;
}

// The PID scene while its map is still being computed.
inline ScenePtr pidSceneWithoutMap(const ScenePtr& pid) {
    auto s = std::make_shared<Scene>(*pid);
    s->map.reset();
    return s;
}

}  // namespace stickslip::ui::testscenes
