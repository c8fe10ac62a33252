#include "map_report.h"

#include "json_writer.h"
#include "number_format.h"
#include "text_table.h"

#include "core/parameter_table.h"

#include <cmath>

namespace stickslip::cli {
namespace {

std::string g(double v, int digits = 6) { return significant(v, digits); }

int returnedCount(const MapResult& r) {
    int n = 0;
    for (const MapPoint& point : r.points) n += point.returned ? 1 : 0;
    return n;
}

}  // namespace

void writeParametersJson(JsonWriter& json, const Parameters& p, const SimulationOptions& o) {
    // Every row of the parameter table under its option's name; the integrator as resolved.
    SimulationOptions used = o;
    used.integrator = resolveIntegrator(p, o.integrator);
    json.key("parameters").beginObject();
    for (const ChoiceRow& row : choiceRows())
        if (const Choice* c = row.current(p, used)) json.field(row.option, c->name);
    for (const ParameterRow& row : parameterRows())
        if (row.parameter || row.key == "step") json.field(row.option, row.value(p, o));
    json.endObject();
}

void writeMapResultJson(JsonWriter& json, const MapResult& result) {
    json.key("points").beginArray();
    for (const MapPoint& point : result.points) {
        json.beginObject(true).field("x", point.x);
        if (point.returned) json.field("next", point.next);
        else json.key("next").null().field("returned", false);
        json.endObject();
    }
    json.endArray();

    const QuadraticFit& fit = result.fit;
    const auto ifFit = [&](double v) { return fit.valid ? std::optional<double>(v) : std::nullopt; };
    json.key("fit").beginObject(true);
    json.field("a0", ifFit(fit.a0))
        .field("a1", ifFit(fit.a1))
        .field("a2", ifFit(fit.a2))
        .field("max_residual", ifFit(fit.maxResidual));
    json.endObject();

    const FitFixedPoint& ffp = result.fitFixed;
    const auto ifFound = [&](double v) { return ffp.found ? std::optional<double>(v) : std::nullopt; };
    json.key("fit_fixed_point").beginObject(true);
    json.field("x", ifFound(ffp.x))
        .field("epsilon", ffp.found && std::isfinite(ffp.epsilon) ? std::optional<double>(ffp.epsilon)
                                                                  : std::nullopt);
    json.endObject();

    json.key("fixed_points").beginArray();
    for (const FixedPoint& fp : result.fixedPoints) {
        json.beginObject(true).field("x", fp.x).field("slope", fp.slope).field("stable", fp.stable);
        json.endObject();
    }
    json.endArray();
}

std::string modelSummary(const Parameters& p, const SimulationOptions& o) {
    std::string text = std::string(title(p.law)) + ", " +
                       (p.control == Control::PID ? "PID" : "PD") + " control, " +
                       std::string(title(p.formulation));
    if (p.formulation == Formulation::KarnoppBand) text += " (α = " + g(p.alpha) + " m/s)";
    const Integrator integrator = resolveIntegrator(p, o.integrator);
    text += ", " + std::string(title(integrator));
    text += integrator == Integrator::RK4 ? ", h = " : ", samples every ";
    text += g(o.step) + " s";
    return text;
}

std::string fixedPointsSummary(const std::vector<FixedPoint>& fixedPoints, int digits) {
    if (fixedPoints.empty()) return "none found";
    std::string text;
    for (const FixedPoint& fp : fixedPoints) {
        if (!text.empty()) text += "; ";
        text += g(fp.x, digits) + " (slope " + g(fp.slope, 3) + ", " +
                (fp.stable ? "stable" : "unstable") + ")";
    }
    return text;
}

std::string mapReportText(const MapResult& r) {
    const Parameters& p = r.parameters;
    std::string out = "Iteration map x_i → x_{i+1}: " + modelSummary(p, r.options.simulation) + "\n";
    // The numbers that act in this model, from the parameter table (α is in the line above).
    std::string numbers;
    for (const SummaryItem& item : parameterSummary(p)) {
        if (item.row->key == "alpha") continue;
        numbers += (numbers.empty() ? "" : ", ") + std::string(item.row->symbol) + " = " +
                   g(item.value) + (item.row->unit.empty() ? "" : " " + std::string(item.row->unit));
    }
    out += "  " + numbers + "\n";
    out += "  " + std::to_string(r.points.size()) + " points x_i in [" + g(r.options.from) + ", " +
           g(r.options.to) + "] m, " + std::to_string(returnedCount(r)) + " returned to S1\n\n";

    TextTable points({"x_i (m)", "x_{i+1} (m)", "x_{i+1} − x_i (m)", "fit residual (m)"});
    for (const MapPoint& point : r.points) {
        if (!point.returned) {
            points.addRow({g(point.x), "no return", "", ""});
            continue;
        }
        points.addRow({g(point.x), g(point.next), g(point.next - point.x, 4),
                       r.fit.valid ? g(point.next - r.fit(point.x), 3) : ""});
    }
    out += points.render();

    out += "\nQuadratic fit x_{i+1} = a0 + a1·x_i + a2·x_i²\n";
    if (r.fit.valid) {
        out += "  a0 = " + g(r.fit.a0, 4) + " m, a1 = " + g(r.fit.a1, 4) + ", a2 = " +
               g(r.fit.a2, 4) + " 1/m, largest |residual| = " + g(r.fit.maxResidual, 3) + " m\n";
    } else {
        out += "  not available (fewer than three points returned)\n";
    }
    out += "\nFixed point of the fit (iterated to 1e-9, ε from the residual band)\n";
    if (r.fitFixed.found) {
        if (std::isfinite(r.fitFixed.epsilon))
            out += "  x = " + g(r.fitFixed.x, 4) + " ± " + g(r.fitFixed.epsilon, 3) + " m\n";
        else
            out += "  x = " + g(r.fitFixed.x, 4) + " m (no error estimate: " +
                   (r.fit.hasResidual ? std::string("a shifted fit has no fixed point")
                                      : std::string("3 points leave no residual band")) + ")\n";
    } else {
        out += "  none found\n";
    }

    out += "\nFixed points of the map (roots of map(x) − x; |slope| < 1 is a stable limit cycle)\n";
    if (r.fixedPoints.empty()) {
        out += "  none in the range\n";
    } else {
        TextTable fixed({"x (m)", "slope", "stability"},
                        {TextTable::Align::Right, TextTable::Align::Right, TextTable::Align::Left});
        for (const FixedPoint& fp : r.fixedPoints)
            fixed.addRow({g(fp.x), g(fp.slope, 4), fp.stable ? "stable" : "unstable"});
        out += fixed.render();
    }
    if (r.cancelled) out += "\n(cancelled before the end)\n";
    return out;
}

}  // namespace stickslip::cli
