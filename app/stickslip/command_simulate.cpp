// stickslip simulate: one trajectory as CSV samples and, optionally, CSV events.
#include "cli_error.h"
#include "commands.h"
#include "csv_export.h"
#include "arguments.h"
#include "model_options.h"
#include "number_format.h"
#include "output_file.h"

#include "core/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace stickslip::cli {
namespace {

// Guards against a typo like --step 1e-9 writing gigabytes (about 60 bytes a row).
constexpr double kMaxSamples = 1e8;

std::vector<OptionSpec> simulateOptionSpecs() {
    std::vector<OptionSpec> specs = optionSpecsOf(modelOptionSpecs());
    for (const OptionSpec& spec : optionSpecsOf(runOptionSpecs())) specs.push_back(spec);
    specs.insert(specs.end(), {{"csv"}, {"events"}});
    return specs;
}

}  // namespace

int runSimulate(const std::vector<std::string>& args, Stage stage) {
    const std::vector<Option> options = splitOptions(args, simulateOptionSpecs(), "simulate");
    const ModelSetup setup = readModelOptions(options);

    SimulationOptions simulation = setup.simulation;
    const State z0 = setup.initialState.value_or(State(0.0, 0.2, 0.0));
    std::string csvPath = "-";
    std::optional<std::string> eventsPath;
    for (const Option& option : options) {
        if (option.name == "csv") csvPath = option.value;
        else if (option.name == "events") eventsPath = option.value;
    }
    simulation.recordSamples = true;

    requireValid(setup.parameters, simulation);
    const double sampleCount = simulation.tEnd / simulation.step;
    if (sampleCount > kMaxSamples) {
        throw UsageError("--t-end / --step = " + significant(sampleCount, 3) +
                         " samples is more than the limit of " + significant(kMaxSamples, 3));
    }
    if (eventsPath && *eventsPath == csvPath) {
        throw UsageError(csvPath == "-" ? "--csv and --events cannot both write to standard output"
                                        : "--csv and --events name the same file '" + csvPath + "'");
    }

    if (stage == Stage::ParseOnly) return kExitOk;

    // Open every output before the run, so that a bad path fails fast and leaves nothing behind.
    OutputFile csv(csvPath);
    std::unique_ptr<OutputFile> events;
    if (eventsPath) events = std::make_unique<OutputFile>(*eventsPath);

    // Samples stream from the integrator into the CSV writer; they are not kept in memory.
    SampleCsvWriter samples(csv);
    const Trajectory trajectory = simulate(
        setup.parameters, z0, simulation, CancelToken(samples.failureFlag()), {},
        [&samples](double t, const State& z, double friction, double, Mode mode) {
            samples.add(t, z, friction, mode);
        });
    samples.finish();  // throws RunError when a write failed (the run was cancelled for it)
    if (events) writeEventsCsv(trajectory, *events);
    csv.commit();
    if (events) events->commit();

    // Divergence and chattering are results of the model, not errors: say so, exit 0.
    if (trajectory.stopReason != StopReason::EndTime && trajectory.stopReason != StopReason::Settled) {
        std::fprintf(stderr, "stickslip: %s\n", describeStop(trajectory).c_str());
    } else {
        for (const std::string& w : trajectory.warnings)
            std::fprintf(stderr, "stickslip: warning: %s\n", w.c_str());
    }
    return kExitOk;
}

}  // namespace stickslip::cli
