// The model options shared by `simulate` and `map`: --preset first, then explicit options.
#pragma once

#include "arguments.h"
#include "core/parameters.h"
#include "core/presets.h"

#include <optional>
#include <vector>

namespace stickslip::cli {

// --model --control --formulation --integrator --step --m --fs --fk --b --v0 --kp --ki --kd
// --alpha --preset
const std::vector<OptionSpec>& modelOptionSpecs();

struct ModelSetup {
    Parameters parameters;               // Table 2 unless a preset or an option says otherwise
    const Preset* preset = nullptr;      // --preset, applied before the explicit options
    std::optional<Integrator> integrator;  // set by the preset or --integrator
    std::optional<double> step;            // s, set by the preset or --step
    std::optional<State> initialState;     // set by the preset (simulate's --ic overrides it)
};

// Applies --preset (wherever it appears) and then every other model option in order; options
// that are not model options are skipped. Throws UsageError for an unknown name or a bad value.
ModelSetup readModelOptions(const std::vector<Option>& options);
bool isModelOption(const Option& option);

// Throws UsageError with the core's message, prefixed by the option ("--fk: Fk = 5 is out of
// range: ...") where the parameter's name differs from the option's.
[[noreturn]] void throwValidationError(const ValidationError& error);
// Throws UsageError with core validate()'s message when it rejects the parameters or options.
void requireValid(const Parameters& p);
void requireValid(const Parameters& p, const SimulationOptions& o);

}  // namespace stickslip::cli
