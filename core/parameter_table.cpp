#include "core/parameter_table.h"

namespace stickslip {
namespace {

constexpr unsigned bit(SlipLaw l) { return 1u << int(l); }
constexpr unsigned bit(Control c) { return 1u << int(c); }
constexpr unsigned bit(Formulation f) { return 1u << int(f); }

AppliesTo lawsExcept(SlipLaw l) { return AppliesTo{0b111u & ~bit(l), 0b11u, 0b11u}; }
AppliesTo onlyLaw(SlipLaw l) { return AppliesTo{bit(l), 0b11u, 0b11u}; }
AppliesTo onlyControl(Control c) { return AppliesTo{0b111u, bit(c), 0b11u}; }
AppliesTo onlyFormulation(Formulation f) { return AppliesTo{0b111u, 0b11u, bit(f)}; }

ParameterRow plant(std::string_view key, std::string_view option, double Parameters::*field) {
    ParameterRow r;
    r.key = key;
    r.option = option;
    r.parameter = field;
    return r;
}

ParameterRow simulation(std::string_view key, std::string_view option,
                        double SimulationOptions::*field) {
    ParameterRow r;
    r.key = key;
    r.option = option;
    r.simulation = field;
    return r;
}

std::vector<ParameterRow> makeParameterRows() {
    std::vector<ParameterRow> rows;
    auto add = [&rows](ParameterRow r, std::string_view symbol, std::string_view rich,
                       std::string_view label, std::string_view description, std::string_view unit, double min, double max,
                       int decimals, double singleStep, Scale scale, AppliesTo applies,
                       std::string_view group, std::string_view tooltip) {
        r.symbol = symbol;
        r.richSymbol = rich;
        r.label = label;
        r.description = description;
        r.unit = unit;
        r.min = min;
        r.max = max;
        r.decimals = decimals;
        r.singleStep = singleStep;
        r.scale = scale;
        r.appliesTo = applies;
        r.group = group;
        r.tooltip = tooltip;
        rows.push_back(r);
    };
    // Friction (eqs. 3, 4 and 7 with the slip laws of the model notes).
    add(plant("Fs", "fs", &Parameters::Fs), "F_s", "F<sub>s</sub>", "static", "static friction level", "N", 0.1, 20.0, 2,
        0.1, Scale::Linear, {}, "friction",
        "Static friction level F_s: the largest force a stuck mass resists, the clamp of eq. (4); "
        "it sets the sticking band of eq. (10).");
    add(plant("Fk", "fk", &Parameters::Fk), "F_k", "F<sub>k</sub>", "kinetic", "kinetic friction level", "N", 0.0, 20.0, 2,
        0.1, Scale::Linear, lawsExcept(SlipLaw::Coulomb), "friction",
        "Kinetic friction level F_k of the stiction and exponential slip laws, eq. (7) "
        "(0 <= F_k <= F_s); F_k < F_s puts the law in the set U of eq. (11).");
    add(plant("b", "b", &Parameters::b), "b", "b", "viscous", "viscous damping", "N\u00B7s/m", 0.0, 20.0, 2, 0.1,
        Scale::Linear, {}, "friction",
        "Viscous damping coefficient b: the slip laws of eq. (7) grow by b v while slipping.");
    add(plant("v0", "v0", &Parameters::v0), "v_0", "v<sub>0</sub>", "decay", "velocity constant of the exponential law", "m/s", 1e-3, 1.0, 3,
        0.01, Scale::Logarithmic, onlyLaw(SlipLaw::Exponential), "friction",
        "Velocity constant v_0 of the exponential slip law of eq. (7), "
        "F_k + (F_s - F_k) exp(-|v|/v_0) + b v.");
    add(plant("alpha", "alpha", &Parameters::alpha), "\u03B1", "\u03B1", "band", "half-width of the Karnopp band", "m/s", 1e-6,
        1e-1, 6, 1e-4, Scale::Logarithmic, onlyFormulation(Formulation::KarnoppBand), "friction",
        "Karnopp's artificial-zero band half-width \u03B1 of eq. (3): |v| <= \u03B1 counts as "
        "stuck (Karnopp band only).");
    // Mass and controller (eqs. 1, 2 and 5).
    add(plant("m", "m", &Parameters::m), "m", "m", "mass", "mass", "kg", 0.1, 10.0, 2, 0.1,
        Scale::Linear, {}, "controller", "Mass m of the block, m v' = u - F_d (eq. 2).");
    add(plant("Kp", "kp", &Parameters::Kp), "K_p", "K<sub>p</sub>", "proportional", "proportional gain", "N/m", 0.1,
        100.0, 2, 0.5, Scale::Linear, {}, "controller",
        "Proportional gain K_p of u = -K_i y - K_p x - K_d v (eqs. 1, 5).");
    add(plant("Ki", "ki", &Parameters::Ki), "K_i", "K<sub>i</sub>", "integral", "integral gain", "N/(m\u00B7s)",
        0.0, 300.0, 1, 1.0, Scale::Linear, onlyControl(Control::PID), "controller",
        "Integral gain K_i of eq. (1), PID only. Drag it to watch the orbit go from settling to "
        "hunting; the frictionless loop of eq. (2) is stable while K_d K_p > m K_i.");
    add(plant("Kd", "kd", &Parameters::Kd), "K_d", "K<sub>d</sub>", "derivative", "derivative gain", "N\u00B7s/m",
        0.0, 100.0, 2, 0.5, Scale::Linear, {}, "controller",
        "Derivative gain K_d of u = -K_i y - K_p x - K_d v (eqs. 1, 5).");
    // Simulation.
    add(simulation("step", "step", &SimulationOptions::step), "h", "h", "step", "RK4 step or output sample spacing", "s", 1e-5, 2e-2,
        5, 1e-4, Scale::Logarithmic, {}, "simulation",
        "RK4: the fixed step h of the Karnopp-band integration of eqs. (2), (3). "
        "Dormand\u2013Prince and exact: only the spacing of the output samples (they choose their "
        "own steps and locate every event).");
    add(simulation("tEnd", "t-end", &SimulationOptions::tEnd), "t_end", "t<sub>end</sub>",
        "duration", "end time", "s", 0.5, 200.0, 1, 1.0, Scale::Linear, {}, "simulation",
        "Length of every simulation of eqs. (2)-(7).");
    return rows;
}

std::vector<ChoiceRow> makeChoiceRows() {
    std::vector<ChoiceRow> rows;
    {
        ChoiceRow r;
        r.key = "law";
        r.option = "model";
        r.label = "slip law";
        r.description = "slip law, each + viscous b\u00B7v";
        r.group = "friction";
        r.tooltip =
            "Slipping-friction law F_slip(v) of eq. (7) (paper Fig. 3), each with viscous damping "
            "b v. Coulomb is not in the set U of eq. (11); stiction and exponential are, and they "
            "give limit cycles under PID control.";
        for (SlipLaw l : {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential})
            r.choices.push_back({int(l), name(l), title(l), {}});
        r.get = [](const Parameters& p, const SimulationOptions&) { return int(p.law); };
        r.assign = [](Parameters& p, SimulationOptions&, int v) { p.law = SlipLaw(v); };
        rows.push_back(r);
    }
    {
        ChoiceRow r;
        r.key = "formulation";
        r.option = "formulation";
        r.label = "zero velocity";
        r.description = "Karnopp band |v| <= alpha, or ideal stick/slip modes";
        r.group = "friction";
        r.tooltip = "Karnopp band: eqs. (3)-(7), the mass counts as stuck while |v| <= alpha.\n"
                    "Ideal: the alpha -> 0 limit with explicit stick and slip modes.";
        for (Formulation f : {Formulation::KarnoppBand, Formulation::Ideal})
            r.choices.push_back({int(f), name(f), title(f), {}});
        r.get = [](const Parameters& p, const SimulationOptions&) { return int(p.formulation); };
        r.assign = [](Parameters& p, SimulationOptions&, int v) { p.formulation = Formulation(v); };
        rows.push_back(r);
    }
    {
        ChoiceRow r;
        r.key = "control";
        r.option = "control";
        r.label = "control";
        r.description = "controller (PD ignores K_i)";
        r.group = "controller";
        r.tooltip = "PID: u = -K_i y - K_p x - K_d v (eq. 1). PD drops the integral term: the "
                    "phase space is the plane (x, v) and every trajectory ends on E_PD (eq. 8).";
        r.choices.push_back({int(Control::PID), name(Control::PID), "PID", {}});
        r.choices.push_back({int(Control::PD), name(Control::PD), "PD (no integral)", {}});
        r.get = [](const Parameters& p, const SimulationOptions&) { return int(p.control); };
        r.assign = [](Parameters& p, SimulationOptions&, int v) { p.control = Control(v); };
        rows.push_back(r);
    }
    {
        ChoiceRow r;
        r.key = "integrator";
        r.option = "integrator";
        r.ofSimulation = true;
        r.label = "integrator";
        r.description = "auto (default): rk4 for the Karnopp band, exact for ideal Coulomb and "
                        "stiction, dopri5 for ideal exponential";
        r.group = "simulation";
        r.tooltip = "Automatic: RK4 for the Karnopp band, exact for the ideal Coulomb/stiction "
                    "laws, Dormand\u2013Prince for the ideal exponential law. Exact needs a "
                    "piecewise-linear law (Coulomb or stiction).";
        r.choices.push_back({int(Integrator::Automatic), name(Integrator::Automatic), "Automatic",
                             title(Integrator::Automatic)});
        r.choices.push_back({int(Integrator::RK4), name(Integrator::RK4), "RK4",
                             title(Integrator::RK4)});
        r.choices.push_back({int(Integrator::DormandPrince), name(Integrator::DormandPrince),
                             "Dormand\u2013Prince", title(Integrator::DormandPrince)});
        r.choices.push_back({int(Integrator::Exact), name(Integrator::Exact), "Exact",
                             title(Integrator::Exact)});
        r.get = [](const Parameters&, const SimulationOptions& o) { return int(o.integrator); };
        r.assign = [](Parameters&, SimulationOptions& o, int v) { o.integrator = Integrator(v); };
        rows.push_back(r);
    }
    return rows;
}

}  // namespace

const Choice* ChoiceRow::find(std::string_view name) const {
    for (const Choice& c : choices)
        if (c.name == name) return &c;
    return nullptr;
}

const Choice* ChoiceRow::current(const Parameters& p, const SimulationOptions& o) const {
    const int v = get(p, o);
    for (const Choice& c : choices)
        if (c.value == v) return &c;
    return nullptr;
}

std::string ChoiceRow::choiceList() const {
    std::string text;
    for (std::size_t i = 0; i < choices.size(); ++i) {
        if (i > 0) text += (i + 1 == choices.size()) ? " or " : ", ";
        text += choices[i].name;
    }
    return text;
}

const std::vector<ParameterRow>& parameterRows() {
    static const std::vector<ParameterRow> rows = makeParameterRows();
    return rows;
}

const std::vector<ChoiceRow>& choiceRows() {
    static const std::vector<ChoiceRow> rows = makeChoiceRows();
    return rows;
}

const ParameterRow* findParameterRow(std::string_view key) {
    for (const ParameterRow& r : parameterRows())
        if (r.key == key) return &r;
    return nullptr;
}

const ParameterRow* findParameterRowByOption(std::string_view option) {
    for (const ParameterRow& r : parameterRows())
        if (r.option == option) return &r;
    return nullptr;
}

const ChoiceRow* findChoiceRow(std::string_view key) {
    for (const ChoiceRow& r : choiceRows())
        if (r.key == key) return &r;
    return nullptr;
}

const ChoiceRow* findChoiceRowByOption(std::string_view option) {
    for (const ChoiceRow& r : choiceRows())
        if (r.option == option) return &r;
    return nullptr;
}

std::string optionForParameter(std::string_view parameter) {
    for (const ParameterRow& r : parameterRows())
        if (r.key == parameter || r.option == parameter) return std::string(r.option);
    for (const ChoiceRow& r : choiceRows())
        if (r.key == parameter || r.option == parameter) return std::string(r.option);
    return {};
}

std::vector<SummaryItem> parameterSummary(const Parameters& p) {
    std::vector<SummaryItem> items;
    const SimulationOptions o;
    for (const ParameterRow& r : parameterRows())
        if (r.parameter && r.applies(p)) items.push_back({&r, r.value(p, o)});
    return items;
}

}  // namespace stickslip
