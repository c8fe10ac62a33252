// stickslip map: the iteration map x_i -> x_{i+1}, its quadratic fit and fixed points.
#include "cli_error.h"
#include "commands.h"
#include "json_writer.h"
#include "map_report.h"
#include "arguments.h"
#include "model_options.h"
#include "number_format.h"
#include "output_file.h"

#include "core/iteration_map.h"

#include <cstdio>
#include <string>

namespace stickslip::cli {
namespace {

std::vector<OptionSpec> mapOptionSpecs() {
    std::vector<OptionSpec> specs = optionSpecsOf(modelOptionSpecs());
    specs.insert(specs.end(), {{"from"}, {"to"}, {"points"}, {"json", false}});
    return specs;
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
    if (json) {
        JsonWriter writer;
        writer.beginObject();
        writeParametersJson(writer, result.parameters, result.options.simulation);
        writeMapResultJson(writer, result);
        writer.endObject();
        out.write(writer.text());
    } else {
        out.write(mapReportText(result));
    }
    out.commit();
    return kExitOk;
}

}  // namespace stickslip::cli
