#include "model_options.h"

#include "cli_error.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <initializer_list>

namespace stickslip::cli {
namespace {

// "coulomb, stiction or exponential" from the core's own names.
template <typename Enum>
std::string choices(std::initializer_list<Enum> values) {
    std::string text;
    std::size_t i = 0;
    for (Enum e : values) {
        if (i > 0) text += (i + 1 == values.size()) ? " or " : ", ";
        text += name(e);
        ++i;
    }
    return text;
}

template <typename Enum, typename Parse>
Enum parseChoice(const Option& option, Parse parse, std::initializer_list<Enum> values) {
    if (const std::optional<Enum> e = parse(option.value)) return *e;
    throw UsageError("unknown --" + option.name + " '" + option.value + "' (expected " +
                     choices(values) + ")");
}

// The numeric model options and the Parameters field each sets.
struct NumericParameter {
    std::string_view option;
    double Parameters::*field;
};
constexpr NumericParameter kNumericParameters[] = {
    {"m", &Parameters::m},   {"fs", &Parameters::Fs}, {"fk", &Parameters::Fk},
    {"b", &Parameters::b},   {"v0", &Parameters::v0}, {"kp", &Parameters::Kp},
    {"ki", &Parameters::Ki}, {"kd", &Parameters::Kd}, {"alpha", &Parameters::alpha},
};

std::string presetNames() {
    std::string text;
    for (const Preset& preset : presets()) text += (text.empty() ? "" : ", ") + preset.name;
    return text;
}

void applyPreset(ModelSetup& setup, const Option& option) {
    const Preset* preset = findPreset(option.value);
    if (!preset) {
        throw UsageError("unknown --preset '" + option.value + "' (expected one of " +
                         presetNames() + ")");
    }
    setup.preset = preset;
    setup.parameters = preset->parameters;
    setup.integrator = preset->simulation.integrator;
    setup.step = preset->simulation.step;
    setup.initialState = preset->initialState;
}

}  // namespace

const std::vector<OptionSpec>& modelOptionSpecs() {
    static const std::vector<OptionSpec> specs = {
        {"preset"}, {"model"}, {"control"}, {"formulation"}, {"integrator"}, {"step"},
        {"m"},      {"fs"},    {"fk"},      {"b"},           {"v0"},         {"kp"},
        {"ki"},     {"kd"},    {"alpha"},
    };
    return specs;
}

bool isModelOption(const Option& option) {
    const auto& specs = modelOptionSpecs();
    return std::any_of(specs.begin(), specs.end(),
                       [&](const OptionSpec& s) { return s.name == option.name; });
}

ModelSetup readModelOptions(const std::vector<Option>& options) {
    ModelSetup setup;
    for (const Option& option : options)
        if (option.name == "preset") applyPreset(setup, option);

    for (const Option& option : options) {
        const std::string& n = option.name;
        if (n == "model") {
            setup.parameters.law = parseChoice(
                option, parseSlipLaw, {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential});
        } else if (n == "control") {
            setup.parameters.control = parseChoice(option, parseControl, {Control::PID, Control::PD});
        } else if (n == "formulation") {
            setup.parameters.formulation = parseChoice(
                option, parseFormulation, {Formulation::KarnoppBand, Formulation::Ideal});
        } else if (n == "integrator") {
            setup.integrator = parseChoice(option, parseIntegrator,
                                           {Integrator::RK4, Integrator::DormandPrince,
                                            Integrator::Exact, Integrator::Automatic});
        } else if (n == "step") {
            setup.step = parseNumber(option);
        } else {
            for (const NumericParameter& p : kNumericParameters)
                if (n == p.option) setup.parameters.*(p.field) = parseNumber(option);
        }
    }
    return setup;
}

void throwValidationError(const ValidationError& error) {
    // The core names parameters as in the paper (Fk, Kp); say which option sets them.
    std::string option = error.parameter;
    std::transform(option.begin(), option.end(), option.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const bool isOption = std::any_of(
        kNumericParameters, std::end(kNumericParameters),
        [&](const NumericParameter& n) { return n.option == option; });
    if (isOption && option != error.parameter) throw UsageError("--" + option + ": " + error.message);
    throw UsageError(error.message);
}

void requireValid(const Parameters& p) {
    if (const auto error = validate(p)) throwValidationError(*error);
}

void requireValid(const Parameters& p, const SimulationOptions& o) {
    requireValid(p);
    if (const auto error = validate(p, o)) throwValidationError(*error);
}

}  // namespace stickslip::cli
