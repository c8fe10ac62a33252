// Thresholds of the figure tests, in one place.
#pragma once

namespace stickslip::test {

// A figure has content beyond its frame when at least this share of its pixels differs from the
// frame-only render (title, axes, grid, legend box): at 1200 x 900 that is 2700 pixels, well above
// what anti-aliasing noise could change and below the smallest figure's data (fig. 3's curves).
constexpr double figureMinContentShare = 0.0025;
// Two pixels differ when a channel differs by more than this (0-255).
constexpr int pixelChannelTolerance = 24;

}  // namespace stickslip::test
