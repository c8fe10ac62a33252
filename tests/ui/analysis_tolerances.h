// Tolerances of the window's analysis tests (tst_analysis_window), in one place.
#pragma once

namespace stickslip::ui::test {

// The panel prints the cycle's figures to 4 significant digits: a figure read back from its text
// agrees with core's to half a unit of the 4th digit (relative).
constexpr double panelRelativeDigits = 5e-4;

// The cycle report's amplitude against the paper's Table 4 fixed point (Karnopp band, RK4
// h = 1e-3): within the paper's ε plus the fixed-step section noise of the report (its
// rk4NoiseTolerance is 0.2 α = 2e-4 m; the README's map fixed points are within 1.6e-3 m).
constexpr double table4AmplitudeSlack = 2.5e-3;  // m, added to the paper's ε

// Two renders "differ" when at least this many pixels do: the highlight and the reference cover
// far more, anti-aliasing noise between identical renders none.
constexpr int minimumChangedPixels = 200;

}  // namespace stickslip::ui::test
