#include "core/presets.h"

#include "core/paper_tables.h"

#include <cstdio>

namespace stickslip {

const std::vector<Preset>& presets() {
    static const std::vector<Preset> all = [] {
        std::vector<Preset> v;
        Preset table2;
        table2.name = "table2";
        table2.description = "Table 2 defaults: stiction law, b = 0, PID, Karnopp band";
        v.push_back(table2);
        for (const PaperCase& c : paperCases()) {
            Preset p;
            p.name = c.id;
            p.parameters = c.parameters();
            p.paperCase = c.id;
            char line[160];
            if (c.table == 5)
                std::snprintf(line, sizeof line, "Table 5: %s, b = %g N s/m, v0 = %g m/s",
                              std::string(title(c.law)).c_str(), c.b, c.v0);
            else
                std::snprintf(line, sizeof line, "Table %d: %s, b = %g N s/m", c.table,
                              std::string(title(c.law)).c_str(), c.b);
            p.description = line;
            v.push_back(p);
        }
        Preset fig4;
        fig4.name = "fig4-pd";
        fig4.description = "Fig. 4: PD control (Kd = 0.5), the trajectory spirals clockwise into E_PD";
        fig4.parameters.control = Control::PD;
        fig4.parameters.Kd = 0.5;
        fig4.initialState = State(0.0, 3.0, 0.0);
        fig4.simulation.tEnd = 15.0;
        v.push_back(fig4);
        Preset fig6;
        fig6.name = "fig6-pid";
        fig6.description = "Fig. 6: PID with stiction, sticking on both sides of the origin";
        fig6.initialState = State(0.0, 0.05, 0.0);
        fig6.simulation.tEnd = 20.0;
        v.push_back(fig6);
        return v;
    }();
    return all;
}

const Preset* findPreset(const std::string& name) {
    for (const Preset& p : presets())
        if (p.name == name) return &p;
    return nullptr;
}

}  // namespace stickslip
