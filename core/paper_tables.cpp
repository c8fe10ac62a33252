#include "core/paper_tables.h"

namespace stickslip {

Parameters PaperCase::parameters() const {
    Parameters p;  // Table 2
    p.law = law;
    p.b = b;
    p.v0 = v0;
    p.formulation = Formulation::KarnoppBand;
    return p;
}

const std::vector<PaperCase>& paperCases() {
    // Tables 3, 4 and 5 of the paper, column by column.
    static const std::vector<PaperCase> cases = {
        {"table3-b2", 3, SlipLaw::Coulomb, 2.0, 0.1, 1.87e-4, 0.814, 6.37e-3, 1.01e-3, 1.51e-3},
        {"table3-b1", 3, SlipLaw::Coulomb, 1.0, 0.1, 2.05e-4, 0.853, 7.39e-3, 1.40e-3, 2.10e-3},
        {"table3-b0", 3, SlipLaw::Coulomb, 0.0, 0.1, 1.99e-4, 0.906, 7.00e-3, 2.12e-3, 4.65e-3},
        {"table4-b2", 4, SlipLaw::Stiction, 2.0, 0.1, 0.0452, 0.635, 0.236, 0.136, 0.003},
        {"table4-b1", 4, SlipLaw::Stiction, 1.0, 0.1, 0.0489, 0.663, 0.246, 0.165, 0.004},
        {"table4-b0", 4, SlipLaw::Stiction, 0.0, 0.1, 0.0565, 0.669, 0.334, 0.219, 0.006},
        {"table5-b0-v0.05", 5, SlipLaw::Exponential, 0.0, 0.05, 0.0628, 0.732, 0.190, 0.297, 0.008},
        {"table5-b0-v0.10", 5, SlipLaw::Exponential, 0.0, 0.10, 0.0638, 0.767, 0.138, 0.343, 0.004},
        {"table5-b1-v0.10", 5, SlipLaw::Exponential, 1.0, 0.10, 0.0553, 0.735, 0.120, 0.233, 0.002},
    };
    return cases;
}

const PaperCase* findPaperCase(const std::string& id) {
    for (const PaperCase& c : paperCases())
        if (c.id == id) return &c;
    return nullptr;
}

std::vector<Table1Row> table1() {
    std::vector<Table1Row> rows;
    for (SlipLaw law : {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential}) {
        Parameters p;
        p.law = law;
        rows.push_back({law, law != SlipLaw::Coulomb, setUVerdict(p)});
    }
    return rows;
}

std::vector<RecomputedCase> recomputeTables(const CancelToken& cancel) {
    std::vector<RecomputedCase> out;
    for (const PaperCase& c : paperCases()) {
        if (cancel.cancelled()) break;
        RecomputedCase r{c, {}, {}, {}, {}};
        Parameters p = c.parameters();
        MapOptions o = defaultMapOptions(p);
        o.simulation.integrator = Integrator::RK4;
        o.simulation.step = 1e-3;
        r.karnopp = iterationMap(p, o, cancel);
        if (c.table == 3) {
            MapOptions below = o;
            below.from = kBelowFrom;
            below.to = o.from;
            below.points = 50;
            below.simulation.integrator = Integrator::DormandPrince;
            r.karnoppBelow = iterationMap(p, below, cancel);
            Parameters ideal = p;
            ideal.formulation = Formulation::Ideal;
            below.simulation.integrator = Integrator::Automatic;
            r.idealBelow = iterationMap(ideal, below, cancel);
        }
        p.formulation = Formulation::Ideal;
        o.simulation.integrator = Integrator::Automatic;
        r.ideal = iterationMap(p, o, cancel);
        out.push_back(std::move(r));
    }
    return out;
}

}  // namespace stickslip
