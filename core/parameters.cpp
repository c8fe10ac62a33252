#include "core/parameters.h"

#include "core/parameter_table.h"
#include "core/step_limits.h"

#include <cmath>
#include <cstdio>
#include <tuple>

namespace stickslip {
namespace {

std::string formatNumber(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

std::optional<ValidationError> require(bool ok, const char* parameter, double value,
                                       const std::string& range) {
    if (ok) return std::nullopt;
    return ValidationError{parameter, std::string(parameter) + " = " + formatNumber(value) +
                                          " is out of range: " + range};
}

std::optional<ValidationError> finite(const char* parameter, double value) {
    if (std::isfinite(value)) return std::nullopt;
    return ValidationError{parameter, std::string(parameter) + " = " + formatNumber(value) +
                                          " is not a finite number"};
}

// Every field by reference, in declaration order. The structured binding names each field once:
// adding a field to the struct without adding it here fails to compile.
auto fields(const Parameters& p) {
    const auto& [m, Fs, Fk, b, v0, alpha, Kp, Ki, Kd, control, law, formulation] = p;
    return std::tie(m, Fs, Fk, b, v0, alpha, Kp, Ki, Kd, control, law, formulation);
}

auto fields(const SimulationOptions& o) {
    const auto& [integrator, step, tEnd, relTol, absTol, divergenceBound, maxEvents,
                 recordSamples] = o;
    return std::tie(integrator, step, tEnd, relTol, absTol, divergenceBound, maxEvents,
                    recordSamples);
}

}  // namespace

bool operator==(const Parameters& a, const Parameters& b) { return fields(a) == fields(b); }

bool operator==(const SimulationOptions& a, const SimulationOptions& b) {
    return fields(a) == fields(b);
}

std::optional<ValidationError> validate(const Parameters& p) {
    // Every number of the parameter table, a new row included.
    for (const ParameterRow& row : parameterRows())
        if (row.parameter)
            if (auto e = finite(std::string(row.key).c_str(), p.*row.parameter)) return e;
    if (auto e = require(p.m > 0, "m", p.m, "the mass must be > 0 kg")) return e;
    if (auto e = require(p.Fs >= 0, "Fs", p.Fs, "the static friction must be >= 0 N")) return e;
    if (p.law != SlipLaw::Coulomb) {
        if (auto e = require(p.Fk >= 0 && p.Fk <= p.Fs, "Fk", p.Fk,
                             "the kinetic friction must satisfy 0 <= Fk <= Fs = " +
                                 formatNumber(p.Fs) + " N"))
            return e;
    }
    if (auto e = require(p.b >= 0, "b", p.b, "the viscous damping must be >= 0 N s/m")) return e;
    if (p.law == SlipLaw::Exponential)
        if (auto e = require(p.v0 > 0, "v0", p.v0, "the velocity constant must be > 0 m/s"))
            return e;
    if (p.formulation == Formulation::KarnoppBand)
        if (auto e = require(p.alpha > 0, "alpha", p.alpha, "the Karnopp band must be > 0 m/s"))
            return e;
    if (auto e = require(p.Kp >= 0, "Kp", p.Kp, "gains must be >= 0")) return e;
    if (auto e = require(p.Ki >= 0, "Ki", p.Ki, "gains must be >= 0")) return e;
    if (auto e = require(p.Kd >= 0, "Kd", p.Kd, "gains must be >= 0")) return e;
    return std::nullopt;
}

std::optional<ValidationError> validate(const Parameters& p, const SimulationOptions& o) {
    if (auto e = validate(p)) return e;
    if (auto e = finite("step", o.step)) return e;
    if (auto e = finite("t-end", o.tEnd)) return e;
    if (auto e = require(o.step > 0, "step", o.step, "the step must be > 0 s")) return e;
    if (auto e = require(o.tEnd > 0, "t-end", o.tEnd, "the end time must be > 0 s")) return e;
    if (auto e = require(o.tEnd / o.step <= 2e7, "step", o.step,
                         "t-end / step must be at most 2e7 samples"))
        return e;
    if (auto e = require(o.relTol >= 1e-14 && o.relTol < 1, "rtol", o.relTol,
                         "1e-14 <= rtol < 1 (below 1e-14 double precision cannot meet it)"))
        return e;
    if (auto e = require(o.absTol > 0, "atol", o.absTol, "atol > 0")) return e;
    const Integrator integrator = resolveIntegrator(p, o.integrator);
    if (integrator == Integrator::RK4 && p.formulation == Formulation::Ideal)
        return ValidationError{"integrator",
                               "integrator = rk4 is the fixed-step Karnopp-band integrator; the "
                               "ideal formulation needs dopri5 or exact"};
    if (integrator == Integrator::Exact && p.law == SlipLaw::Exponential)
        return ValidationError{"integrator",
                               "integrator = exact needs a piecewise-linear law (coulomb or "
                               "stiction); use dopri5 for the exponential law"};
    if (integrator == Integrator::RK4) {
        // A step beyond RK4's stability region turns a decaying mode into a growing one: refuse
        // it here rather than report "diverged" at t = 0.
        const double hStable = rk4StableStep(p);
        if (o.step > hStable)
            return ValidationError{
                "step", "step = " + formatNumber(o.step) +
                            " s is beyond the stability limit of rk4 at these parameters: the "
                            "largest usable step is " + formatNumber(hStable) +
                            " s; use a smaller step or integrator dopri5"};
    }
    return std::nullopt;
}

Integrator resolveIntegrator(const Parameters& p, Integrator requested) {
    if (requested != Integrator::Automatic) return requested;
    if (p.formulation == Formulation::KarnoppBand) return Integrator::RK4;
    return p.law == SlipLaw::Exponential ? Integrator::DormandPrince : Integrator::Exact;
}

std::string_view name(SlipLaw law) {
    switch (law) {
    case SlipLaw::Coulomb: return "coulomb";
    case SlipLaw::Stiction: return "stiction";
    case SlipLaw::Exponential: return "exponential";
    }
    return "";
}
std::string_view name(Control c) { return c == Control::PD ? "pd" : "pid"; }
std::string_view name(Formulation f) { return f == Formulation::Ideal ? "ideal" : "karnopp"; }
std::string_view name(Integrator i) {
    switch (i) {
    case Integrator::Automatic: return "auto";
    case Integrator::RK4: return "rk4";
    case Integrator::DormandPrince: return "dopri5";
    case Integrator::Exact: return "exact";
    }
    return "";
}
std::string_view title(SlipLaw law) {
    switch (law) {
    case SlipLaw::Coulomb: return "Coulomb + viscous";
    case SlipLaw::Stiction: return "Stiction + viscous";
    case SlipLaw::Exponential: return "Exponential + viscous";
    }
    return "";
}
std::string_view title(Formulation f) {
    return f == Formulation::Ideal ? "Ideal stick-slip" : "Karnopp band";
}
std::string_view title(Integrator i) {
    switch (i) {
    case Integrator::Automatic: return "Automatic";
    case Integrator::RK4: return "Runge–Kutta 4 (fixed step)";
    case Integrator::DormandPrince: return "Dormand–Prince 5(4)";
    case Integrator::Exact: return "Exact (matrix exponential)";
    }
    return "";
}

std::optional<SlipLaw> parseSlipLaw(std::string_view s) {
    for (SlipLaw l : {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential})
        if (s == name(l)) return l;
    return std::nullopt;
}
std::optional<Control> parseControl(std::string_view s) {
    if (s == "pd") return Control::PD;
    if (s == "pid") return Control::PID;
    return std::nullopt;
}
std::optional<Formulation> parseFormulation(std::string_view s) {
    if (s == "karnopp") return Formulation::KarnoppBand;
    if (s == "ideal") return Formulation::Ideal;
    return std::nullopt;
}
std::optional<Integrator> parseIntegrator(std::string_view s) {
    for (Integrator i : {Integrator::Automatic, Integrator::RK4, Integrator::DormandPrince,
                         Integrator::Exact})
        if (s == name(i)) return i;
    return std::nullopt;
}

}  // namespace stickslip
