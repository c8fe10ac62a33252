// stickslip cycle: does the motion settle, hunt in a limit cycle, or diverge? For a cycle on the
// Karnopp band, also whether it is physical or the band's (core/cycle.h).
#include "arguments.h"
#include "cli_error.h"
#include "commands.h"
#include "json_writer.h"
#include "map_report.h"
#include "model_options.h"
#include "number_format.h"
#include "output_file.h"
#include "text_table.h"

#include "core/cycle.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace stickslip::cli {
namespace {

std::vector<OptionSpec> cycleOptionSpecs() {
    std::vector<OptionSpec> specs = optionSpecsOf(modelOptionSpecs());
    specs.insert(specs.end(), {{"ic"}, {"json", false}});
    return specs;
}

std::string g(double v, int digits = 6) { return significant(v, digits); }

void writeAttractorsJson(JsonWriter& json, const std::optional<AttractorScan>& scan) {
    json.key("attractors");
    if (!scan) {
        json.null();
        return;
    }
    json.beginObject();
    json.field("map", scan->map == SectionMap::Motion ? "motion" : "paper")
        .field("from", scan->from)
        .field("to", scan->to)
        .field("multistable", scan->multistable())
        .field("summary", scan->summary());
    json.key("fixed_points").beginArray();
    for (std::size_t i = 0; i < scan->fixedPoints.size(); ++i) {
        const FixedPoint& fp = scan->fixedPoints[i];
        json.beginObject(true).field("x", fp.x).field("amplitude", scan->amplitudes[i]).field("slope", fp.slope)
            .field("stable", fp.stable).field("jump", fp.jump);
        json.endObject();
    }
    json.endArray();
    json.key("attractors").beginArray();
    for (const Attractor& a : scan->attractors) {
        json.beginObject(true).field("kind", name(a.kind));
        if (a.kind == AttractorKind::Cycle) json.field("amplitude", a.amplitude).field("x", a.x).field("slope", a.slope);
        json.field("basin_from", a.basinFrom).field("basin_to", a.basinTo);
        json.endObject();
    }
    json.endArray();
    json.endObject();
}

void writeCycleJson(JsonWriter& json, const CycleReport& r) {
    json.field("verdict", name(r.verdict)).field("reason", r.reason);
    json.field("step_noise", r.stepNoise);
    writeAttractorsJson(json, r.attractors);
    json.key("sections").beginArray();
    for (const double x : r.sections) json.value(x);
    json.endArray();
    if (r.verdict != CycleVerdict::LimitCycle) {
        json.key("cycle").null();
        json.field("growth_ratio", r.growthRatio);
        return;
    }
    json.key("cycle").beginObject();
    json.field("amplitude", r.amplitude)
        .field("section_period", r.sectionPeriod)
        .field("period", r.period)
        .field("stick_x_positive", r.sticksPositive ? std::optional<double>(r.stickXPositive) : std::nullopt)
        .field("stick_x_negative", r.sticksNegative ? std::optional<double>(r.stickXNegative) : std::nullopt)
        .field("dwell_positive", r.dwellPositive)
        .field("dwell_negative", r.dwellNegative)
        .field("slip_negative", r.slipNegative)
        .field("slip_positive", r.slipPositive)
        .field("peak_x", r.peakX)
        .field("peak_v", r.peakV)
        .field("multiplier", r.multiplier)
        .field("cycles_to_converge", r.cyclesToConverge)
        .field("sticks", r.sticks);
    json.key("section_state").beginArray();
    for (int k = 0; k < 3; ++k) json.value(r.sectionState[k]);
    json.endArray();
    json.endObject();
}

void writeOriginJson(JsonWriter& json, const BandOrigin& o) {
    json.key("origin").beginObject();
    json.field("verdict", name(o.origin)).field("summary", o.summary);
    auto point = [&](const AlphaPoint& a) {
        json.beginObject(true).field("alpha", a.alpha).field("verdict", name(a.verdict));
        if (a.verdict == CycleVerdict::LimitCycle) json.field("amplitude", a.amplitude).field("period", a.period);
        json.endObject();
    };
    json.key("sweep").beginArray();
    for (const AlphaPoint& a : o.sweep) point(a);
    json.endArray();
    json.key("ideal");
    point(o.ideal);
    json.endObject();
}

std::string cycleText(const Parameters& p, const SimulationOptions& s, const State& z0,
                      const CycleReport& r, const std::optional<BandOrigin>& origin) {
    std::string out = "Limit cycle: " + modelSummary(p, s) + "\n";
    out += "  from (y, x, v) = (" + g(z0[0]) + ", " + g(z0[1]) + ", " + g(z0[2]) + ")\n\n";
    out += "Verdict: " + std::string(name(r.verdict)) + " — " + r.reason + "\n";
    if (r.verdict == CycleVerdict::LimitCycle) {
        TextTable t({"quantity", "value"}, {TextTable::Align::Left, TextTable::Align::Right});
        t.addRow({"amplitude: x at the section (m)", g(r.amplitude)});
        if (r.sticksPositive) t.addRow({"x at stick entry, x > 0 (m)", g(r.stickXPositive)});
        if (r.sticksNegative) t.addRow({"x at stick entry, x < 0 (m)", g(r.stickXNegative)});
        t.addRow({"period (s)", g(r.period, 5)});
        if (r.sectionPeriod > 1) t.addRow({"section points per period", std::to_string(r.sectionPeriod)});
        t.addRow({"stuck with x > 0 / x < 0 (s)", g(r.dwellPositive, 4) + " / " + g(r.dwellNegative, 4)});
        t.addRow({"slipping after S1 / after S2 (s)", g(r.slipNegative, 4) + " / " + g(r.slipPositive, 4)});
        t.addRow({"peak |x| (m), |v| (m/s)", g(r.peakX, 5) + ", " + g(r.peakV, 5)});
        t.addRow({"multiplier: map slope at x*", r.multiplier ? g(*r.multiplier, 4) : "not measured"});
        t.addRow({"turns to converge", std::to_string(r.cyclesToConverge)});
        out += t.render();
    }
    if (r.attractors) {
        const AttractorScan& a = *r.attractors;
        out += "\nEvery attractor, whatever the start (fixed points of the motion's section map over " + g(a.from, 3) +
               " .. " + g(a.to, 3) + " m):\n  " + a.summary() + "\n";
        if (!a.fixedPoints.empty()) {
            TextTable t({"fixed point x (m)", "cycle amplitude (m)", "slope", "kind"});
            for (std::size_t i = 0; i < a.fixedPoints.size(); ++i) {
                const FixedPoint& fp = a.fixedPoints[i];
                t.addRow({g(fp.x, 5), g(a.amplitudes[i], 5), std::isfinite(fp.slope) ? g(fp.slope, 4) : "not measured",
                          fp.jump ? (fp.stable ? "a jump of the map that attracts" : "a jump of the map (a basin boundary)")
                          : fp.stable ? "stable cycle" : "unstable cycle (a basin boundary)"});
            }
            out += t.render();
        }
    }
    if (origin) {
        out += "\nReal or the band's? (α swept on the event-located engine, the motion followed at each α)\n  " + origin->summary + "\n";
        TextTable t({"α (m/s)", "verdict", "amplitude (m)", "period (s)"});
        auto row = [&](const std::string& a, const AlphaPoint& pt) {
            const bool cycle = pt.verdict == CycleVerdict::LimitCycle;
            t.addRow({a, std::string(name(pt.verdict)), cycle ? g(pt.amplitude, 5) : "", cycle ? g(pt.period, 5) : ""});
        };
        for (const AlphaPoint& pt : origin->sweep) row(g(pt.alpha, 3), pt);
        row("0 (ideal)", origin->ideal);
        out += t.render();
    }
    return out;
}

}  // namespace

int runCycle(const std::vector<std::string>& args, Stage stage) {
    const std::vector<Option> options = splitOptions(args, cycleOptionSpecs(), "cycle");
    const ModelSetup setup = readModelOptions(options);
    bool json = false;
    for (const Option& option : options)
        if (option.name == "json") json = true;
    const State z0 = setup.initialState.value_or(State(0.0, 0.2, 0.0));
    const Parameters& p = setup.parameters;
    CycleOptions co = defaultCycleOptions(p);
    setup.applyGivenSimulation(co.simulation);
    requireValid(p, co.simulation);

    if (stage == Stage::ParseOnly) return kExitOk;

    OutputFile out("-");
    const CycleReport report = limitCycle(p, z0, co);
    for (const std::string& w : report.warnings) std::fprintf(stderr, "stickslip: warning: %s\n", w.c_str());
    std::optional<BandOrigin> origin;
    if (report.verdict == CycleVerdict::LimitCycle && p.formulation == Formulation::KarnoppBand)
        origin = bandOrigin(p, z0, defaultBandOriginOptions(p));

    if (json) {
        JsonWriter writer;
        writer.beginObject();
        writeParametersJson(writer, p, co.simulation);
        writer.key("initial_state").beginArray();
        for (int k = 0; k < 3; ++k) writer.value(z0[k]);
        writer.endArray();
        writeCycleJson(writer, report);
        if (origin) writeOriginJson(writer, *origin);
        else writer.key("origin").null();
        writer.endObject();
        out.write(writer.text());
    } else {
        out.write(cycleText(p, co.simulation, z0, report, origin));
    }
    out.commit();
    return kExitOk;
}

}  // namespace stickslip::cli
