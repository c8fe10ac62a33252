#include "model_options.h"

#include "usage_error.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace stickslip::cli {
namespace {

// The iteration map chooses its own run length: --t-end belongs to one run.
bool isRunRow(const ParameterRow& row) { return row.key == "tEnd"; }

std::string upper(std::string_view text) {
    std::string s(text);
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return c == '-' ? '_' : char(std::toupper(c)); });
    return s;
}

std::string g(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
}

ModelOptionSpec numberSpec(const ParameterRow& row) {
    std::string help;
    if (!row.unit.empty()) help = std::string(row.unit) + ", ";
    help += std::string(row.description) + " " + std::string(row.symbol) + " (default " +
            g(row.defaultValue()) + ")";
    return {std::string(row.option), upper(row.option), help};
}

// "coulomb|stiction|exponential"
std::string choiceNames(const ChoiceRow& row) {
    std::string text;
    for (const Choice& c : row.choices) text += (text.empty() ? "" : "|") + std::string(c.name);
    return text;
}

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
    setup.simulation = preset->simulation;
    setup.initialState = preset->initialState;
    // A preset fixes how its case is integrated; its end time is for one run only.
    setup.simulationGiven = {"integrator", "step"};
}

}  // namespace

const std::vector<ModelOptionSpec>& modelOptionSpecs() {
    static const std::vector<ModelOptionSpec> specs = [] {
        std::vector<ModelOptionSpec> v;
        v.push_back({"preset", "NAME",
                     "start from a named preset: its parameters, integrator, step, initial "
                     "state and end time; explicit options override it"});
        for (const ChoiceRow& row : choiceRows())
            v.push_back({std::string(row.option), choiceNames(row), std::string(row.description)});
        for (const ParameterRow& row : parameterRows())
            if (!isRunRow(row)) v.push_back(numberSpec(row));
        return v;
    }();
    return specs;
}

const std::vector<ModelOptionSpec>& runOptionSpecs() {
    static const std::vector<ModelOptionSpec> specs = [] {
        std::vector<ModelOptionSpec> v;
        v.push_back({"ic", "Y,X,V", "initial state y, x, v in m·s, m, m/s (default 0,0.2,0)"});
        for (const ParameterRow& row : parameterRows())
            if (isRunRow(row)) v.push_back(numberSpec(row));
        return v;
    }();
    return specs;
}

bool isModelOption(const std::string& name) {
    const auto& specs = modelOptionSpecs();
    return std::any_of(specs.begin(), specs.end(),
                       [&](const ModelOptionSpec& s) { return s.name == name; });
}

bool isRunOption(const std::string& name) {
    const auto& specs = runOptionSpecs();
    return std::any_of(specs.begin(), specs.end(),
                       [&](const ModelOptionSpec& s) { return s.name == name; });
}

void ModelSetup::applyGivenSimulation(SimulationOptions& o) const {
    Parameters unused;
    for (const ParameterRow& row : parameterRows())
        if (row.simulation && simulationGiven.count(std::string(row.key)))
            row.set(unused, o, row.value(parameters, simulation));
    for (const ChoiceRow& row : choiceRows())
        if (simulationGiven.count(std::string(row.key)))
            row.assign(unused, o, row.get(parameters, simulation));
}

ModelSetup readModelOptions(const std::vector<Option>& options) {
    ModelSetup setup;
    for (const Option& option : options)
        if (option.name == "preset") applyPreset(setup, option);

    for (const Option& option : options) {
        if (const ChoiceRow* row = findChoiceRowByOption(option.name)) {
            const Choice* choice = row->find(option.value);
            if (!choice) {
                throw UsageError("unknown --" + option.name + " '" + option.value +
                                 "' (expected " + row->choiceList() + ")");
            }
            row->assign(setup.parameters, setup.simulation, choice->value);
            if (row->ofSimulation) setup.simulationGiven.insert(std::string(row->key));
        } else if (const ParameterRow* row = findParameterRowByOption(option.name)) {
            row->set(setup.parameters, setup.simulation, parseNumber(option));
            if (row->simulation) setup.simulationGiven.insert(std::string(row->key));
        } else if (option.name == "ic") {
            setup.initialState = parseState(option);
        }
    }
    return setup;
}

void throwValidationError(const ValidationError& error) {
    // The core names parameters as in the paper (Fk, Kp); say which option sets them.
    const std::string option = optionForParameter(error.parameter);
    if (!option.empty() && option != error.parameter)
        throw UsageError("--" + option + ": " + error.message);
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
