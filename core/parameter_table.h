// The parameter table: one row per quantity a user sets (the plant and controller of Table 2, the
// simulation's step and end time) and one row per discrete choice (slip law, control,
// formulation, integrator). Everything that lists parameters reads it: the explorer's panel,
// model keys, session files, summaries and captions, and the model options of both command
// lines. Adding a parameter means one row here and its physics in core.
//
// The defaults are not repeated here: a row reads them from Parameters{} and SimulationOptions{},
// which hold Table 2. SimulationOptions' numerical settings (relTol, absTol, divergenceBound,
// maxEvents, recordSamples) are not set by users and have no row.
#pragma once

#include "core/parameters.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stickslip {

enum class Scale { Linear, Logarithmic };

// Which models a quantity acts in (bit sets over the enums' values). A row that does not apply
// is kept but has no effect (the panel greys it out, summaries leave it out).
struct AppliesTo {
    unsigned laws = 0b111;          // bit int(SlipLaw)
    unsigned controls = 0b11;       // bit int(Control)
    unsigned formulations = 0b11;   // bit int(Formulation)

    bool operator()(const Parameters& p) const {
        return (laws >> int(p.law) & 1u) && (controls >> int(p.control) & 1u) &&
               (formulations >> int(p.formulation) & 1u);
    }
};

// A number of the model: a field of Parameters or of SimulationOptions.
struct ParameterRow {
    std::string_view key;         // model and session key, core's name in ValidationError: "Fk"
    std::string_view option;      // command-line option without "--": "fk"
    double Parameters::*parameter = nullptr;           // exactly one of the two is set
    double SimulationOptions::*simulation = nullptr;
    std::string_view symbol;      // plain text: "F_k"
    std::string_view richSymbol;  // Qt rich text: "F<sub>k</sub>"
    std::string_view label;       // a word for the panel: "kinetic"
    std::string_view description; // for help texts: "kinetic friction level"
    std::string_view unit;        // "N·s/m"; empty when dimensionless
    double min = 0.0, max = 1.0;  // the range the explorer's controls offer
    int decimals = 2;             // shown by the panel (linear rows)
    double singleStep = 0.1;      // the panel's spin-box step (linear rows)
    Scale scale = Scale::Linear;
    AppliesTo appliesTo;
    std::string_view group;       // panel section: "friction", "controller", "simulation"
    std::string_view tooltip;     // what it is, naming the paper's equation

    double value(const Parameters& p, const SimulationOptions& o) const {
        return parameter ? p.*parameter : o.*simulation;
    }
    void set(Parameters& p, SimulationOptions& o, double v) const {
        if (parameter) p.*parameter = v;
        else o.*simulation = v;
    }
    // Table 2 (Parameters{}, SimulationOptions{}).
    double defaultValue() const { return value(Parameters{}, SimulationOptions{}); }
    bool applies(const Parameters& p) const { return appliesTo(p); }
};

// One value of a choice: its enum value, the name used on the command line and in files, and
// titles for menus.
struct Choice {
    int value;
    std::string_view name;    // "stiction"
    std::string_view title;   // short, for a combo box: "Stiction + viscous"
    std::string_view detail;  // longer, for a tooltip; may be empty
};

// A discrete setting: slip law, control, formulation, integrator.
struct ChoiceRow {
    std::string_view key;     // session key: "law"
    std::string_view option;  // command-line option: "model"
    std::string_view label;   // panel label: "slip law"
    std::string_view description;  // for help texts: "slip law, each + viscous b·v"
    std::string_view group;   // panel section
    std::string_view tooltip;
    bool ofSimulation = false;    // a SimulationOptions setting (else one of Parameters)
    std::vector<Choice> choices;  // in the order menus and messages list them
    int (*get)(const Parameters&, const SimulationOptions&) = nullptr;
    void (*assign)(Parameters&, SimulationOptions&, int value) = nullptr;

    const Choice* find(std::string_view name) const;
    const Choice* current(const Parameters& p, const SimulationOptions& o) const;
    // "coulomb, stiction or exponential"
    std::string choiceList() const;
};

const std::vector<ParameterRow>& parameterRows();
const std::vector<ChoiceRow>& choiceRows();
// nullptr for unknown keys.
const ParameterRow* findParameterRow(std::string_view key);
const ParameterRow* findParameterRowByOption(std::string_view option);
const ChoiceRow* findChoiceRow(std::string_view key);
const ChoiceRow* findChoiceRowByOption(std::string_view option);

// The option that sets what core's ValidationError names ("Fk" -> "fk", "t-end" -> "t-end");
// empty when no option does.
std::string optionForParameter(std::string_view parameter);

// "F_s = 4 N" items for the rows that act in this model, in table order, with %g numbers; the
// command line's reports and tests use them, the explorer formats its own from the same rows.
struct SummaryItem {
    const ParameterRow* row;
    double value;
};
std::vector<SummaryItem> parameterSummary(const Parameters& p);

}  // namespace stickslip
