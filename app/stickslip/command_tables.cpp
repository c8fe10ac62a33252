// stickslip tables: the paper's Tables 1, 3, 4 and 5 recomputed, beside the printed values.
#include "arguments.h"
#include "cli_error.h"
#include "commands.h"
#include "json_writer.h"
#include "map_report.h"
#include "number_format.h"
#include "output_file.h"
#include "text_table.h"

#include "core/paper_tables.h"

#include <cmath>

namespace stickslip::cli {
namespace {

using Align = TextTable::Align;

std::string g(double v, int digits) { return significant(v, digits); }

std::string inU(bool in) { return in ? "in U" : "not in U"; }

std::string table1Text(const std::vector<Table1Row>& rows) {
    TextTable table({"slip law", "paper", "computed", "v* (m/s)"},
                    {Align::Left, Align::Left, Align::Left, Align::Right});
    for (const Table1Row& row : rows) {
        const double vStar = row.computed.vStar;
        table.addRow({std::string(title(row.law)), inU(row.paperInU), inU(row.computed.inU),
                      !row.computed.inU ? "–" : std::isinf(vStar) ? "∞" : g(vStar, 4)});
    }
    return "Table 1. Is F_slip in the set U of eq. (11)? (Table 2 parameters; v* is where F_slip\n"
           "         climbs back to F_s, ∞ when it never does)\n\n" +
           table.render();
}

std::string listFixedPoints(const std::vector<FixedPoint>& fixedPoints) {
    constexpr std::size_t kShown = 3;
    if (fixedPoints.size() <= kShown) return fixedPointsSummary(fixedPoints, 4);
    const std::vector<FixedPoint> first(fixedPoints.begin(), fixedPoints.begin() + kShown);
    return fixedPointsSummary(first, 4) + "; … (" + std::to_string(fixedPoints.size()) + " in all)";
}

std::vector<std::string> computedRow(const char* source, const MapResult& r, const PaperCase& paper,
                                     bool withV0) {
    std::vector<std::string> row = {"", "", source};
    if (withV0) row.insert(row.begin() + 2, "");
    const auto orDash = [](bool ok, const std::string& s) { return ok ? s : std::string("–"); };
    row.push_back(orDash(r.fit.valid, g(r.fit.a0, 4)));
    row.push_back(orDash(r.fit.valid, g(r.fit.a1, 4)));
    row.push_back(orDash(r.fit.valid, g(r.fit.a2, 4)));
    row.push_back(orDash(r.fitFixed.found, g(r.fitFixed.x, 4)));
    row.push_back(orDash(r.fitFixed.found, g(r.fitFixed.epsilon, 3)));
    row.push_back(orDash(r.fitFixed.found, g(r.fitFixed.x - paper.x, 3)));
    row.push_back(listFixedPoints(r.fixedPoints));
    return row;
}

std::string caseTableText(int tableNumber, const std::vector<RecomputedCase>& cases) {
    std::vector<const RecomputedCase*> mine;
    for (const RecomputedCase& c : cases)
        if (c.paper.table == tableNumber) mine.push_back(&c);
    if (mine.empty()) return {};
    const bool withV0 = mine.front()->paper.law == SlipLaw::Exponential;

    std::vector<std::string> headings = {"case", "b (N·s/m)", "source", "a0 (m)", "a1", "a2 (1/m)",
                                         "x (m)", "± ε (m)", "x − paper (m)",
                                         "map fixed points x (m)"};
    std::vector<Align> align = {Align::Left,  Align::Right, Align::Left,  Align::Right,
                                Align::Right, Align::Right, Align::Right, Align::Right,
                                Align::Right, Align::Left};
    if (withV0) {
        headings.insert(headings.begin() + 2, "v_0 (m/s)");
        align.insert(align.begin() + 2, Align::Right);
    }
    TextTable table(headings, align);
    for (const RecomputedCase* c : mine) {
        const PaperCase& p = c->paper;
        if (c != mine.front()) table.addSeparator();
        std::vector<std::string> paperRow = {p.id, g(p.b, 3), "paper", g(p.a0, 3), g(p.a1, 3),
                                             g(p.a2, 3), g(p.x, 3), g(p.epsilon, 3), "", ""};
        if (withV0) paperRow.insert(paperRow.begin() + 2, g(p.v0, 3));
        table.addRow(paperRow);
        table.addRow(computedRow("Karnopp band", c->karnopp, p, withV0));
        table.addRow(computedRow("ideal", c->ideal, p, withV0));
    }

    const MapResult& k = mine.front()->karnopp;
    const MapResult& i = mine.front()->ideal;
    std::string text = "Table " + std::to_string(tableNumber) + ". " +
                       std::string(title(mine.front()->paper.law)) +
                       ": fit x_{i+1} = a0 + a1·x_i + a2·x_i² and its fixed point x ± ε\n";
    text += "  Karnopp band: " + modelSummary(k.parameters, k.options.simulation) + "\n";
    text += "  ideal:        " + modelSummary(i.parameters, i.options.simulation) + "\n";
    text += "  x_i in [" + g(k.options.from, 4) + ", " + g(k.options.to, 4) + "] m, " +
            std::to_string(k.options.points) + " points; other parameters from Table 2\n\n";
    text += table.render();
    if (tableNumber == 3) {
        text += "\n  Below the fit range, x_i in [" + g(kBelowFrom, 3) + ", " + g(k.options.from, 3) +
                "] m (Dormand–Prince, crossings located):\n";
        for (const RecomputedCase* c : mine)
            text += "    " + c->paper.id + ": Karnopp band map fixed points " +
                    listFixedPoints(c->karnoppBelow.fixedPoints) + "; ideal " +
                    listFixedPoints(c->idealBelow.fixedPoints) + "\n";
        text += "  The Karnopp band's own small cycle is the band's creep, not friction physics: the\n"
                "  ideal model has no limit cycle (its map is linear through 0, slope a1 < 1). The\n"
                "  paper's \"no limit cycle\" is its fit extrapolated outside the fit range, and the\n"
                "  ideal model's answer.\n";
    }
    return text;
}

std::string tablesText(const std::vector<Table1Row>& table1Rows,
                       const std::vector<RecomputedCase>& cases) {
    std::string text = table1Text(table1Rows);
    for (int t : {3, 4, 5}) text += "\n\n" + caseTableText(t, cases);
    return text;
}

void writeCaseJson(JsonWriter& json, const char* key, const MapResult& r) {
    json.key(key).beginObject();
    writeParametersJson(json, r.parameters, r.options.simulation);
    json.field("from", r.options.from).field("to", r.options.to).field("count", r.options.points);
    writeMapResultJson(json, r);
    json.endObject();
}

std::string tablesJson(const std::vector<Table1Row>& table1Rows,
                       const std::vector<RecomputedCase>& cases) {
    JsonWriter json;
    json.beginObject();
    json.key("table1").beginArray();
    for (const Table1Row& row : table1Rows) {
        json.beginObject(true)
            .field("model", name(row.law))
            .field("paper_in_u", row.paperInU)
            .field("computed_in_u", row.computed.inU)
            // null when not in U, or when F_slip never climbs back to F_s
            .field("v_star", row.computed.inU ? row.computed.vStar : std::nan(""))
            .endObject();
    }
    json.endArray();
    json.key("cases").beginArray();
    for (const RecomputedCase& c : cases) {
        const PaperCase& p = c.paper;
        json.beginObject();
        json.field("id", p.id).field("table", p.table).field("model", name(p.law));
        json.field("b", p.b).field("v0", p.v0);
        json.key("paper").beginObject(true);
        json.field("a0", p.a0).field("a1", p.a1).field("a2", p.a2);
        json.field("x", p.x).field("epsilon", p.epsilon);
        json.endObject();
        writeCaseJson(json, "karnopp", c.karnopp);
        writeCaseJson(json, "ideal", c.ideal);
        if (p.table == 3) {
            writeCaseJson(json, "karnopp_below_range", c.karnoppBelow);
            writeCaseJson(json, "ideal_below_range", c.idealBelow);
        }
        json.endObject();
    }
    json.endArray();
    json.endObject();
    return json.text();
}

}  // namespace

int runTables(const std::vector<std::string>& args, Stage stage) {
    bool json = false;
    for (const Option& option : splitOptions(args, {{"json", false}}, "tables"))
        if (option.name == "json") json = true;

    if (stage == Stage::ParseOnly) return kExitOk;

    OutputFile out("-");
    const std::vector<Table1Row> table1Rows = table1();
    const std::vector<RecomputedCase> cases = recomputeTables();
    out.write(json ? tablesJson(table1Rows, cases) : tablesText(table1Rows, cases));
    out.commit();
    return kExitOk;
}

}  // namespace stickslip::cli
