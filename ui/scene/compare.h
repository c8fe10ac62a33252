// Compare: a pinned reference run beside the current one. The reference is a Scene kept as it was
// pinned (its trajectories, cycle report and map); the views draw it muted and dashed under the
// current runs (ui/views/items/cycle_overlay.h) and the analysis panel states the differences as
// "now vs reference (Δ)", Δ = now − reference.
//
// One-click pairs pin the current run and load the other half of a classic comparison: the
// Karnopp band against the ideal formulation, this slip law against another, α against α/10.
#pragma once

#include "ui/scene/scene.h"

#include <QString>

#include <optional>
#include <vector>

namespace stickslip::ui {

// A copy of `scene` fit to be a reference: no reference of its own, no origin update marker.
ScenePtr asReference(const ScenePtr& scene);

// The reference's short description for legends: "Stiction + viscous · Karnopp α = 0.001 m/s ·
// b = 0 · K_i = 100" (law, formulation, and the numbers that distinguish the paper's cases).
std::string referenceSummary(const Parameters& p);

// What the reference has that the current run has not, short, for legends: "b = 2 N·s/m",
// "Karnopp band, α = 0.001 m/s"; the full referenceSummary when the parameters are the same.
QString referenceLegendText(const Scene& now);

// One line of the comparison: a quantity, its value now and in the reference, the difference.
struct Difference {
    QString quantity;   // "amplitude (x at stick entry in S₁)"
    QString now;        // "0.1228 m" (or "—" when there is none)
    QString reference;
    QString delta;      // "−0.0127 m (−9.4 %)", empty when not comparable
    double deltaValue = 0.0;  // now − reference, when both exist (tests read the sign)
    bool comparable = false;
};

// The differences the panel states: the parameters that changed, the verdict, the amplitude, the
// period and the map's stable fixed point (when both scenes have them).
std::vector<Difference> differences(const Scene& now, const Scene& reference);

// The other half of a one-click pair, from the current parameters and options. nullopt when the
// pair does not apply (α/10 on the ideal formulation, the same law).
enum class ComparePair { BandAgainstIdeal, OtherLaw, AlphaTenth };
struct PairTarget {
    Parameters parameters;
    SimulationOptions simulation;
};
std::optional<PairTarget> pairTarget(const Parameters& p, const SimulationOptions& o, ComparePair pair,
                                     SlipLaw otherLaw = SlipLaw::Coulomb);

}  // namespace stickslip::ui
