// stickslip atlas: a plane of two parameters, each cell settles, cycles or is unstable.
#include "analysis_options.h"
#include "arguments.h"
#include "cli_error.h"
#include "commands.h"
#include "json_writer.h"
#include "map_report.h"
#include "model_options.h"
#include "number_format.h"
#include "output_file.h"

#include "core/atlas.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace stickslip::cli {
namespace {

// The command line draws at most this many cells (the core's own limit is larger).
constexpr int kMaxCliCells = 65536;

std::vector<OptionSpec> atlasOptionSpecs() {
    std::vector<OptionSpec> specs = optionSpecsOf(modelOptionSpecs());
    specs.insert(specs.end(), {{"ic"}, {"x"}, {"y"}, {"x-range"}, {"y-range"}, {"nx"}, {"ny"},
                               {"x-log", false}, {"y-log", false}, {"json", false}, {"csv", false}});
    return specs;
}

std::string g(double v, int digits = 5) { return significant(v, digits); }

char glyph(const AtlasCell& c) {
    if (c.kind == CellKind::LimitCycle && c.bandArtefact) return 'b';
    switch (c.kind) {
    case CellKind::Pending: return ' ';
    case CellKind::Settles: return '.';
    case CellKind::LimitCycle: return 'o';
    case CellKind::Unstable: return '#';
    case CellKind::Undecided: return '?';
    case CellKind::Invalid: return 'x';
    case CellKind::Multistable: return 'm';
    }
    return ' ';
}

std::string atlasText(const AtlasResult& r) {
    const AtlasAxis& x = r.options.x;
    const AtlasAxis& y = r.options.y;
    std::string out = "Atlas of " + std::string(x.row->symbol) + " × " + std::string(y.row->symbol) + ": " +
                      modelSummary(r.parameters, r.options.cycle.simulation) + "\n";
    out += "  " + std::string(x.row->symbol) + " " + g(x.from) + " .. " + g(x.to) + " (" + std::to_string(x.cells) +
           (x.logarithmic ? ", logarithmic" : "") + ") across, " + std::string(y.row->symbol) + " " + g(y.from) + " .. " +
           g(y.to) + " (" + std::to_string(y.cells) + (y.logarithmic ? ", logarithmic" : "") + ") up\n";
    const State& z0 = r.options.initialState;
    out += "  each cell: the motion from (y, x, v) = (" + g(z0[0]) + ", " + g(z0[1]) + ", " + g(z0[2]) +
           "), and every attractor of its section map whatever the start\n";
    out += "  . settles   o limit cycle   b the band's cycle (the ideal model has no stable cycle)   # unstable   ? undecided\n"
           "  m multistable (two attractors or more: which one depends on the start)   x invalid\n\n";
    for (int iy = y.cells - 1; iy >= 0; --iy) {
        std::string line = g(y.value(iy), 4);
        line.resize(std::max<std::size_t>(line.size(), 10), ' ');
        line += " ";
        for (int ix = 0; ix < x.cells; ++ix) line += glyph(r.cell(ix, iy));
        out += "  " + line + "\n";
    }
    int counts[7] = {0, 0, 0, 0, 0, 0, 0};
    int band = 0;
    double lo = 0, hi = 0;
    bool any = false;
    for (const AtlasCell& c : r.cells) {
        ++counts[static_cast<int>(c.kind)];
        if (c.kind == CellKind::LimitCycle) {
            band += c.bandArtefact ? 1 : 0;
            lo = any ? std::min(lo, c.amplitude) : c.amplitude;
            hi = any ? std::max(hi, c.amplitude) : c.amplitude;
            any = true;
        }
    }
    out += "\n  " + std::to_string(counts[int(CellKind::Settles)]) + " settle, " +
           std::to_string(counts[int(CellKind::LimitCycle)]) + " cycle (" + std::to_string(band) + " of them the band's), " +
           std::to_string(counts[int(CellKind::Unstable)]) + " unstable, " + std::to_string(counts[int(CellKind::Undecided)]) +
           " undecided, " + std::to_string(counts[int(CellKind::Multistable)]) + " multistable, " +
           std::to_string(counts[int(CellKind::Invalid)]) + " invalid\n";
    if (any) out += "  cycle amplitudes " + g(lo, 4) + " .. " + g(hi, 4) + " m\n";
    out += r.routhHurwitz.empty() ? "  the Routh–Hurwitz boundary K_d K_p = m K_i does not cross the plane\n"
                                  : "  the Routh–Hurwitz boundary K_d K_p = m K_i crosses the plane (see --json)\n";
    if (!r.folds.empty())
        out += "  fold lines (a stable and an unstable cycle are born or meet: hunting appears or ends there): " +
               std::to_string(r.folds.size()) + " cell edges (see --json)\n";
    return out;
}

std::string atlasCsv(const AtlasResult& r) {
    std::string out = "ix,iy," + std::string(r.options.x.row->option) + "," + std::string(r.options.y.row->option) +
                      ",kind,amplitude,period,band,motion,attractors,fixed_points,smallest_cycle,largest_cycle\n";
    for (int iy = 0; iy < r.options.y.cells; ++iy)
        for (int ix = 0; ix < r.options.x.cells; ++ix) {
            const AtlasCell& c = r.cell(ix, iy);
            const bool cycle = c.motion == CellKind::LimitCycle;
            out += std::to_string(ix) + "," + std::to_string(iy) + "," + roundTrip(r.options.x.value(ix)) + "," +
                   roundTrip(r.options.y.value(iy)) + "," + std::string(name(c.kind)) + "," +
                   (cycle ? roundTrip(c.amplitude) : "") + "," + (cycle ? roundTrip(c.period) : "") + "," +
                   (c.bandArtefact ? "1" : "0") + "," + std::string(name(c.motion)) + "," + std::to_string(c.attractors) +
                   "," + std::to_string(c.fixedPoints) + "," + (c.smallestCycle > 0 ? roundTrip(c.smallestCycle) : "") + "," +
                   (c.largestCycle > 0 ? roundTrip(c.largestCycle) : "") + "\n";
        }
    return out;
}

}  // namespace

int runAtlas(const std::vector<std::string>& args, Stage stage) {
    const std::vector<Option> options = splitOptions(args, atlasOptionSpecs(), "atlas");
    const ModelSetup setup = readModelOptions(options);
    const Parameters& p = setup.parameters;
    AtlasOptions ao = defaultAtlasOptions(p);
    setup.applyGivenSimulation(ao.cycle.simulation);
    if (setup.initialState) ao.initialState = *setup.initialState;
    bool json = false, csv = false;
    for (const Option& option : options) {
        if (option.name == "x") ao.x.row = analysisRow(option);
        else if (option.name == "y") ao.y.row = analysisRow(option);
        else if (option.name == "x-range") std::tie(ao.x.from, ao.x.to) = parseRange(option);
        else if (option.name == "y-range") std::tie(ao.y.from, ao.y.to) = parseRange(option);
        else if (option.name == "nx") ao.x.cells = parseCount(option);
        else if (option.name == "ny") ao.y.cells = parseCount(option);
        else if (option.name == "x-log") ao.x.logarithmic = true;
        else if (option.name == "y-log") ao.y.logarithmic = true;
        else if (option.name == "json") json = true;
        else if (option.name == "csv") csv = true;
    }
    if (json && csv) throw UsageError("--json and --csv cannot both be given");
    if (ao.x.row == ao.y.row)
        throw UsageError("--x and --y are both " + std::string(ao.x.row->key) + ": the atlas needs two different parameters");
    for (const auto& [axis, which] : {std::pair{&ao.x, "x"}, std::pair{&ao.y, "y"}}) {
        if (!(axis->from < axis->to))
            throw UsageError("--" + std::string(which) + "-range " + g(axis->from) + "," + g(axis->to) +
                             " is empty: it needs A < B");
        if (axis->logarithmic && !(axis->from > 0))
            throw UsageError("--" + std::string(which) + "-log needs a range above 0, got " + g(axis->from) + "," + g(axis->to));
        if (axis->cells < 1)
            throw UsageError("--n" + std::string(which) + " " + std::to_string(axis->cells) + " is too few: at least 1 cell");
    }
    if (static_cast<long>(ao.x.cells) * ao.y.cells > kMaxCliCells)
        throw UsageError("--nx × --ny = " + std::to_string(static_cast<long>(ao.x.cells) * ao.y.cells) +
                         " cells is too many: at most " + std::to_string(kMaxCliCells));
    requireValid(p, ao.cycle.simulation);
    if (const auto error = validate(p, ao)) throwValidationError(*error);

    if (stage == Stage::ParseOnly) return kExitOk;

    OutputFile out("-");
    const AtlasResult result = gainAtlas(p, ao);
    if (json) {
        JsonWriter w;
        w.beginObject();
        writeParametersJson(w, p, ao.cycle.simulation);
        w.key("initial_state").beginArray();
        for (int k = 0; k < 3; ++k) w.value(ao.initialState[k]);
        w.endArray();
        for (const AtlasAxis* a : {&ao.x, &ao.y}) {
            w.key(a == &ao.x ? "x" : "y").beginObject(true);
            w.field("param", a->row->option).field("from", a->from).field("to", a->to).field("cells", a->cells)
                .field("log", a->logarithmic);
            w.endObject();
        }
        w.key("cells").beginArray();
        for (int iy = 0; iy < ao.y.cells; ++iy)
            for (int ix = 0; ix < ao.x.cells; ++ix) {
                const AtlasCell& c = result.cell(ix, iy);
                w.beginObject(true).field("ix", ix).field("iy", iy).field("x", ao.x.value(ix)).field("y", ao.y.value(iy))
                    .field("kind", name(c.kind)).field("motion", name(c.motion));
                if (c.motion == CellKind::LimitCycle)
                    w.field("amplitude", c.amplitude).field("period", c.period).field("band", c.bandArtefact);
                w.field("attractors", static_cast<int>(c.attractors)).field("fixed_points", static_cast<int>(c.fixedPoints));
                if (c.smallestCycle > 0)
                    w.field("smallest_cycle", static_cast<double>(c.smallestCycle)).field("largest_cycle", static_cast<double>(c.largestCycle));
                w.endObject();
            }
        w.endArray();
        w.key("routh_hurwitz").beginArray();
        for (const auto& line : result.routhHurwitz) {
            w.beginArray();
            for (const PlanePoint& pt : line) {
                w.beginArray();
                w.value(pt.x).value(pt.y);
                w.endArray();
            }
            w.endArray();
        }
        w.endArray();
        w.key("folds").beginArray();
        for (const auto& [a, b] : result.folds) {
            w.beginArray();
            w.value(a.x).value(a.y).value(b.x).value(b.y);
            w.endArray();
        }
        w.endArray();
        w.endObject();
        out.write(w.text());
    } else {
        out.write(csv ? atlasCsv(result) : atlasText(result));
    }
    out.commit();
    return kExitOk;
}

}  // namespace stickslip::cli
