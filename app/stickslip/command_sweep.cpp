// stickslip sweep: the map's fixed points continued along one parameter, and the orbit diagram.
#include "analysis_options.h"
#include "arguments.h"
#include "cli_error.h"
#include "commands.h"
#include "json_writer.h"
#include "map_report.h"
#include "model_options.h"
#include "number_format.h"
#include "output_file.h"
#include "text_table.h"

#include "core/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace stickslip::cli {
namespace {

std::vector<OptionSpec> sweepOptionSpecs() {
    std::vector<OptionSpec> specs = optionSpecsOf(modelOptionSpecs());
    specs.insert(specs.end(), {{"param"}, {"from"}, {"to"}, {"points"}, {"log", false}, {"json", false}});
    return specs;
}

std::string g(double v, int digits = 5) { return significant(v, digits); }

std::string_view endName(OrbitEnd e) {
    switch (e) {
    case OrbitEnd::Returns: return "returns";
    case OrbitEnd::Settles: return "settles";
    case OrbitEnd::Leaves: return "leaves";
    case OrbitEnd::NoReturn: return "no return";
    }
    return "";
}

// The orbit's iterates in words: up to four distinct values, else their span.
std::string orbitText(const OrbitColumn& c) {
    if (c.xs.empty()) {
        switch (c.end) {
        case OrbitEnd::Settles: return "settles";
        case OrbitEnd::Leaves: return "no return (diverges)";
        default: return "no return within the time limit";
        }
    }
    std::vector<double> distinct;
    for (const double x : c.xs) {
        const bool seen = std::any_of(distinct.begin(), distinct.end(),
                                      [&](double d) { return std::abs(d - x) <= 1e-4 * std::max(1e-3, std::abs(x)) + 1e-6; });
        if (!seen) distinct.push_back(x);
    }
    std::sort(distinct.begin(), distinct.end());
    if (distinct.size() <= 4) {
        std::string text;
        for (const double d : distinct) text += (text.empty() ? "" : ", ") + g(d, 4);
        return text;
    }
    return g(distinct.front(), 4) + " .. " + g(distinct.back(), 4) + " (" + std::to_string(distinct.size()) + " values)";
}

// "fold at K_p = 12.345: a stable and an unstable cycle meet at x = 0.123 m; below it ..."
std::string foldText(const Fold& f, const ParameterRow& row) {
    const std::string sym(row.symbol);
    const std::string unit = row.unit.empty() ? "" : " " + std::string(row.unit);
    const std::string pair = f.stable[0] != f.stable[1] ? "a stable and an unstable cycle"
                             : f.stable[0]              ? "two stable cycles"
                                                        : "two unstable cycles";
    std::string text = f.located ? "fold at " + sym + " = " + g(f.value, 6) + unit
                                 : "fold between " + sym + " = " + g(f.value - f.valueError) + " and " +
                                       g(f.value + f.valueError) + unit +
                                       " (not located closer: the fixed-step map's step noise; dopri5 locates it)";
    text += ": " + pair + " (branches " + std::to_string(f.branches[0] + 1) + " and " + std::to_string(f.branches[1] + 1) +
            ") meet at x = " + g(f.x, 4) + " m; ";
    const bool hunting = f.stable[0] != f.stable[1];
    const std::string what = hunting ? "the stable one (hunting)" : "they";
    text += f.cyclesAbove ? "below it neither exists, above it both: " + what + " appears as " + sym +
                                " rises through it, ends as it falls"
                          : "below it both exist, above it neither: " + what + " ends as " + sym +
                                " rises through it, appears as it falls";
    return text;
}

std::string sweepText(const SweepResult& r) {
    const ParameterRow& row = *r.options.row;
    const std::string unit = row.unit.empty() ? "" : " " + std::string(row.unit);
    std::string out = "Sweep of " + std::string(row.symbol) + " from " + g(r.options.from) + " to " + g(r.options.to) + unit +
                      " (" + std::to_string(r.values.size()) + " values, " + (r.options.logarithmic ? "logarithmic" : "linear") +
                      "): " + modelSummary(r.parameters, r.options.simulation) + "\n\n";
    out += "Branches of fixed points of the map (scanned at every value, continued both ways; |slope| < 1 is a stable limit cycle)\n";
    if (r.branches.empty()) out += "  none found\n";
    for (std::size_t b = 0; b < r.branches.size(); ++b) {
        const Branch& br = r.branches[b];
        const BranchPoint& f = br.points.front();
        const BranchPoint& l = br.points.back();
        const int stable = static_cast<int>(std::count_if(br.points.begin(), br.points.end(), [](const BranchPoint& p) { return p.stable; }));
        out += "  " + std::to_string(b + 1) + ": " + std::string(row.symbol) + " " + g(f.value) + " .. " + g(l.value) + ", x " +
               g(f.x, 4) + " .. " + g(l.x, 4) + " m, " + std::to_string(br.points.size()) + " values, " +
               (stable == static_cast<int>(br.points.size()) ? std::string("stable")
                : stable == 0 ? std::string("unstable") : std::to_string(stable) + " stable") + "\n";
    }
    if (!r.folds.empty()) {
        out += "\nFolds (two cycles meet and vanish; the parameter located to 1e-4 relative where said)\n";
        for (const Fold& f : r.folds) out += "  " + foldText(f, row) + "\n";
    }
    out += "\n";
    const std::string heading = std::string(row.symbol) + (unit.empty() ? "" : " (" + std::string(row.unit) + ")");
    TextTable t({heading, "fixed points x (m), slope", "orbit after transients, x (m)"});
    for (std::size_t j = 0; j < r.values.size(); ++j) {
        std::string fps;
        for (std::size_t b = 0; b < r.branches.size(); ++b)
            for (const BranchPoint& bp : r.branches[b].points)
                if (bp.index == static_cast<int>(j))
                    fps += (fps.empty() ? "" : "; ") + g(bp.x, 4) + " (" + g(bp.slope, 3) + (bp.stable ? ", stable" : ", unstable") + ")";
        std::string orbit;
        for (const OrbitColumn& c : r.orbit)
            if (c.index == static_cast<int>(j)) orbit = orbitText(c);
        t.addRow({g(r.values[j]), fps.empty() ? "none" : fps, orbit});
    }
    out += t.render();
    for (const std::string& s : r.skipped) out += "  skipped: " + s + "\n";
    return out;
}

}  // namespace

int runSweep(const std::vector<std::string>& args, Stage stage) {
    const std::vector<Option> options = splitOptions(args, sweepOptionSpecs(), "sweep");
    const ModelSetup setup = readModelOptions(options);
    SweepOptions so = defaultSweepOptions();
    setup.applyGivenSimulation(so.simulation);
    bool json = false, haveFrom = false, haveTo = false;
    for (const Option& option : options) {
        if (option.name == "param") so.row = analysisRow(option);
        else if (option.name == "from") { so.from = parseNumber(option); haveFrom = true; }
        else if (option.name == "to") { so.to = parseNumber(option); haveTo = true; }
        else if (option.name == "points") so.points = parseCount(option);
        else if (option.name == "log") so.logarithmic = true;
        else if (option.name == "json") json = true;
    }
    if (!so.row) throw UsageError("sweep needs --param NAME (one of " + sweepRowList() + ")");
    if (!haveFrom || !haveTo) throw UsageError("sweep needs --from A and --to B");
    if (so.from == so.to) throw UsageError("--from and --to are both " + g(so.from) + ": the sweep range is empty");
    if (so.logarithmic && !(so.from > 0 && so.to > 0))
        throw UsageError("--log needs --from and --to above 0, got " + g(so.from) + " and " + g(so.to));
    if (so.points < 2 || so.points > kMaxSweepPoints)
        throw UsageError("--points " + std::to_string(so.points) + " is out of range: a sweep takes 2 to " +
                         std::to_string(kMaxSweepPoints) + " values");
    requireValid(setup.parameters, so.simulation);
    if (const auto error = validate(setup.parameters, so)) throwValidationError(*error);

    if (stage == Stage::ParseOnly) return kExitOk;

    OutputFile out("-");
    const SweepResult result = continueFixedPoints(setup.parameters, so);
    if (json) {
        JsonWriter w;
        w.beginObject();
        writeParametersJson(w, result.parameters, so.simulation);
        w.key("sweep").beginObject(true);
        w.field("param", so.row->option).field("from", so.from).field("to", so.to)
            .field("points", so.points).field("log", so.logarithmic);
        w.endObject();
        w.key("values").beginArray();
        for (const double v : result.values) w.value(v);
        w.endArray();
        w.key("branches").beginArray();
        for (const Branch& b : result.branches) {
            w.beginArray();
            for (const BranchPoint& bp : b.points) {
                w.beginObject(true).field("value", bp.value).field("x", bp.x).field("slope", bp.slope)
                    .field("stable", bp.stable);
                w.endObject();
            }
            w.endArray();
        }
        w.endArray();
        w.key("orbit").beginArray();
        for (const OrbitColumn& c : result.orbit) {
            w.beginObject(true).field("value", c.value).field("end", endName(c.end)).key("x").beginArray();
            for (const double x : c.xs) w.value(x);
            w.endArray();
            w.endObject();
        }
        w.endArray();
        w.key("folds").beginArray();
        for (const Fold& f : result.folds) {
            w.beginObject(true).field("value", f.value).field("valueError", f.valueError).field("located", f.located)
                .field("x", f.x).field("cyclesAbove", f.cyclesAbove);
            w.key("branches").beginArray().value(f.branches[0]).value(f.branches[1]).endArray();
            w.key("stable").beginArray().value(f.stable[0]).value(f.stable[1]).endArray();
            w.endObject();
        }
        w.endArray();
        w.key("skipped").beginArray();
        for (const std::string& s : result.skipped) w.value(s);
        w.endArray();
        w.endObject();
        out.write(w.text());
    } else {
        out.write(sweepText(result));
    }
    out.commit();
    return kExitOk;
}

}  // namespace stickslip::cli
