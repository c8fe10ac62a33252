// Named starting points for the explorer and the command line.
#pragma once

#include "core/parameters.h"

#include <string>
#include <vector>

namespace stickslip {

struct Preset {
    std::string name;         // "table2", "table4-b2", "fig4-pd", ...
    std::string description;  // one line for menus and --list-presets
    Parameters parameters;
    SimulationOptions simulation;
    State initialState = State(0.0, 0.2, 0.0);
    std::string paperCase;    // id of the PaperCase it reproduces, empty when none
};
const std::vector<Preset>& presets();
const Preset* findPreset(const std::string& name);

}  // namespace stickslip
