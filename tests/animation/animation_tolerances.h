// Tolerances of the animation tests, in one place.
#pragma once

namespace stickslip::test::animation {

// Arrow lengths against value × scale (pixels): the arrows are drawn from doubles, so only
// rounding of the layout.
constexpr double arrowPx = 1e-6;
// Clock times after advance/step (seconds): sums of a few doubles.
constexpr double clockSeconds = 1e-12;
// Interpolated samples against the trajectory's own values at a sample time.
constexpr double sampleValue = 1e-12;

}  // namespace stickslip::test::animation
