// The model options of both command lines (stickslip simulate/map and stickslip-explorer), read by
// one parser driven by the parameter table (core/parameter_table.h): --preset, one option per
// choice row (--model --control --formulation --integrator) and one per number row (--step --m
// --fs --fk --b --v0 --kp --ki --kd --alpha, and --t-end where a run length applies), plus --ic.
// The same bad value gives the same one-line message in both programs.
#pragma once

#include "option_values.h"

#include "core/parameter_table.h"
#include "core/presets.h"

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace stickslip::cli {

struct ModelOptionSpec {
    std::string name;       // without "--"
    std::string valueName;  // "FS", "LAW"
    std::string help;       // one line: "N, static friction F_s (default 4)"
};

// --preset, the choice rows and the number rows except --t-end.
const std::vector<ModelOptionSpec>& modelOptionSpecs();
// The options of one run: --ic and --t-end (simulate and the explorer, not map).
const std::vector<ModelOptionSpec>& runOptionSpecs();
bool isModelOption(const std::string& name);
bool isRunOption(const std::string& name);

struct ModelSetup {
    Parameters parameters;           // Table 2 unless a preset or an option says otherwise
    SimulationOptions simulation;    // the preset's (or the defaults) with the options applied
    const Preset* preset = nullptr;  // --preset, applied before the explicit options
    std::optional<State> initialState;  // the preset's, or --ic
    // Keys of the simulation rows (and "integrator") the preset or an option set: a command with
    // its own defaults (map) takes only these.
    std::set<std::string> simulationGiven;

    // Copies the given simulation settings onto `o`.
    void applyGivenSimulation(SimulationOptions& o) const;
};

// Applies --preset (wherever it appears), then every other model and run option in order;
// options of neither kind are skipped. Throws UsageError for an unknown preset or choice or a
// bad number.
ModelSetup readModelOptions(const std::vector<Option>& options);

// Throws UsageError with the core's message, prefixed by the option where the parameter's name
// differs from the option's ("--fk: Fk = 5 is out of range: ...").
[[noreturn]] void throwValidationError(const ValidationError& error);
// Throws UsageError when core validate() rejects the parameters (then the options).
void requireValid(const Parameters& p);
void requireValid(const Parameters& p, const SimulationOptions& o);

}  // namespace stickslip::cli
