// The paper's Tables 1, 3, 4 and 5 as data, and their recomputation.
#pragma once

#include "core/cancel.h"
#include "core/friction.h"
#include "core/iteration_map.h"

#include <string>
#include <vector>

namespace stickslip {

// One column of Tables 3-5 with the paper's printed values (Table 2 parameters otherwise).
struct PaperCase {
    std::string id;     // "table3-b2", "table4-b0", "table5-b1-v0.10", ...
    int table = 0;      // 3, 4 or 5
    SlipLaw law = SlipLaw::Stiction;
    double b = 0.0;
    double v0 = 0.1;
    double a0 = 0.0, a1 = 0.0, a2 = 0.0;
    double x = 0.0, epsilon = 0.0;  // fixed point x ± eps, m

    Parameters parameters() const;  // Table 2 with this law, b and v0, Karnopp band
};
const std::vector<PaperCase>& paperCases();
const PaperCase* findPaperCase(const std::string& id);

// Table 1: the set-U classification of each law with Table 2 parameters.
struct Table1Row {
    SlipLaw law;
    bool paperInU;
    SetUVerdict computed;
};
std::vector<Table1Row> table1();

struct RecomputedCase {
    PaperCase paper;
    MapResult karnopp;  // Karnopp band, RK4, h = 1e-3, default range, 36 points
    MapResult ideal;    // ideal formulation, automatic integrator
    // Table 3 only: the maps below the paper's fit range, [kBelowFrom, F_s/(4 K_p)], where the
    // Karnopp-band Coulomb map has a small stable fixed point of its own (Dormand–Prince, the
    // band's crossings located) and the ideal map has none: the paper's "no limit cycle" is its
    // fit extrapolated outside [0.1, 0.45] m, and the ideal model's answer.
    MapResult karnoppBelow;
    MapResult idealBelow;
};
constexpr double kBelowFrom = 0.002;  // m
std::vector<RecomputedCase> recomputeTables(const CancelToken& cancel = {});

}  // namespace stickslip
