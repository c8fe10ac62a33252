// stickslip map: the iteration map x_i -> x_{i+1}, its quadratic fit and fixed points.
#include "cli_error.h"
#include "commands.h"
#include "json_writer.h"
#include "map_report.h"
#include "arguments.h"
#include "model_options.h"
#include "number_format.h"
#include "output_file.h"

#include "core/attractors.h"
#include "core/iteration_map.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace stickslip::cli {
namespace {

std::vector<OptionSpec> mapOptionSpecs() {
    std::vector<OptionSpec> specs = optionSpecsOf(modelOptionSpecs());
    specs.insert(specs.end(), {{"from"}, {"to"}, {"points"}, {"json", false}});
    return specs;
}

std::string g(double v, int digits = 5) { return significant(v, digits); }

// The fixed points of a wide scan, as text rows.
std::string scanText(const AttractorScan& scan) {
    std::string out;
    if (scan.fixedPoints.empty()) return "  none\n";
    for (std::size_t i = 0; i < scan.fixedPoints.size(); ++i) {
        const FixedPoint& fp = scan.fixedPoints[i];
        out += "  x = " + g(fp.x) + " m, slope " + (std::isfinite(fp.slope) ? g(fp.slope, 4) : std::string("not measured")) +
               (fp.jump ? (fp.stable ? ", a jump of the map across the diagonal that attracts (iterates bounce around it)"
                                     : ", a jump of the map across the diagonal (a basin boundary, no cycle)")
                        : fp.stable ? ", stable" : ", unstable");
        if (scan.map == SectionMap::Motion && scan.amplitudes[i] != fp.x)
            out += " (break-free at x; stick entry at " + g(scan.amplitudes[i]) + " m)";
        out += "\n";
    }
    return out;
}

void writeScanJson(JsonWriter& json, std::string_view key, const AttractorScan& scan) {
    json.key(key).beginObject();
    json.field("from", scan.from).field("to", scan.to).field("summary", scan.summary());
    json.key("fixed_points").beginArray();
    for (std::size_t i = 0; i < scan.fixedPoints.size(); ++i) {
        const FixedPoint& fp = scan.fixedPoints[i];
        json.beginObject(true).field("x", fp.x).field("amplitude", scan.amplitudes[i]).field("slope", fp.slope)
            .field("stable", fp.stable).field("jump", fp.jump);
        json.endObject();
    }
    json.endArray();
    json.endObject();
}

}  // namespace

int runMap(const std::vector<std::string>& args, Stage stage) {
    const std::vector<Option> options = splitOptions(args, mapOptionSpecs(), "map");
    const ModelSetup setup = readModelOptions(options);
    requireValid(setup.parameters);

    MapOptions map = defaultMapOptions(setup.parameters);
    setup.applyGivenSimulation(map.simulation);  // the preset's or --integrator, --step
    bool json = false;
    for (const Option& option : options) {
        if (option.name == "from") map.from = parseNumber(option);
        else if (option.name == "to") map.to = parseNumber(option);
        else if (option.name == "points") map.points = parseCount(option);
        else if (option.name == "json") json = true;
    }
    if (!(map.from > 0.0)) {
        throw UsageError("--from = " + significant(map.from, 6) +
                         " m is out of range: the map range must start at x > 0 m (inside S1)");
    }
    if (!(map.from < map.to)) {
        throw UsageError("--from " + significant(map.from, 6) + " m must be less than --to " +
                         significant(map.to, 6) + " m");
    }
    if (map.points < 3)
        throw UsageError("--points " + std::to_string(map.points) + " is too few: the fit needs at least 3");
    requireValid(setup.parameters, map.simulation);
    if (const auto error = validate(setup.parameters, map)) throwValidationError(*error);

    if (stage == Stage::ParseOnly) return kExitOk;

    OutputFile out("-");
    const MapResult result = iterationMap(setup.parameters, map);
    for (const std::string& w : result.warnings)
        std::fprintf(stderr, "stickslip: warning: %s\n", w.c_str());
    // Beyond the paper's window: the map's fixed points over a range wide enough to hold them all,
    // and on the Karnopp band those of the motion's own section map (the mass leaves each stick
    // creeping at alpha, where the paper's map restarts at v = 0).
    const Parameters& p = setup.parameters;
    AttractorScanOptions wide = defaultAttractorScanOptions(p);
    wide.simulation = map.simulation;
    wide.simulation.recordSamples = false;
    wide.threads = map.threads;
    wide.map = SectionMap::Paper;
    const AttractorScan paperScan = scanAttractors(p, wide);
    std::optional<AttractorScan> motionScan;
    if (p.formulation == Formulation::KarnoppBand) {
        wide.map = SectionMap::Motion;
        motionScan = scanAttractors(p, wide);
    }
    if (json) {
        JsonWriter writer;
        writer.beginObject();
        writeParametersJson(writer, result.parameters, result.options.simulation);
        writeMapResultJson(writer, result);
        writeScanJson(writer, "wide_fixed_points", paperScan);
        if (motionScan) writeScanJson(writer, "motion_fixed_points", *motionScan);
        else writer.key("motion_fixed_points").null();
        writer.endObject();
        out.write(writer.text());
    } else {
        std::string text = mapReportText(result);
        text += "\nFixed points of the map over " + g(paperScan.from, 3) + " .. " + g(paperScan.to, 3) +
                " m (a scan wide enough to hold them all, beyond the paper's window)\n" + scanText(paperScan);
        text += "  " + paperScan.summary() + "\n";
        if (motionScan) {
            text += "\nThe motion's own cycles on the Karnopp band (section: break-free from the creep in S1 at v = α;"
                    "\nthe paper's map restarts each turn at v = 0, so its fixed points are not the motion's)\n" +
                    scanText(*motionScan) + "  " + motionScan->summary() + "\n";
        }
        out.write(text);
    }
    out.commit();
    return kExitOk;
}

}  // namespace stickslip::cli
