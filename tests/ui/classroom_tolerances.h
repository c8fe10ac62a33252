// Every threshold of the theme, presentation and mechanism-layout tests (tst_themes,
// tst_classroom), in one place.
#pragma once

#include <QSize>

namespace stickslip::ui::testing {

struct UiTolerances {
    // WCAG 2: text and axes against the background (AA for normal text) ...
    static constexpr double minTextContrast = 4.5;
    // ... and the colours of meaning (stick, slip+, slip-) against it (AA for graphics).
    static constexpr double minModeContrast = 3.0;
    // The mode colours told apart from each other: CIE76 Delta E at least this (2.3 is just
    // noticeable; 20 is a different colour at a glance).
    static constexpr double minModeDifference = 20.0;
    // A rendered view shows a mode colour when at least this many pixels are within
    // modeColourMatch (Delta E) of it.
    static constexpr int minModePixels = 30;
    static constexpr double modeColourMatch = 6.0;
    // The dark theme's render: mean relative luminance below this (white is 1, black 0) ...
    static constexpr double maxDarkMeanLuminance = 0.15;
    // ... and the light theme's above this.
    static constexpr double minLightMeanLuminance = 0.6;
    // The projector theme's pens and markers against the light theme's.
    static constexpr double minProjectorLineScale = 1.5;
    static constexpr double maxProjectorLineScale = 2.0;
    // The window's presentation mode: text and pens at least this many times their normal size.
    static constexpr double minPresentationScale = 1.6;
    // Its controls: at least this many pixels on their smaller side.
    static constexpr int minHitTarget = 44;
    // The render size of the theme tests.
    static constexpr QSize renderSize{1000, 700};
    // The mechanism figure: block, arrows and surface fill at least this share of the view's
    // width and height (their bounding box against the view), at 16:9 and 4:3.
    static constexpr double minMechanismWidthShare = 0.55;
    static constexpr double minMechanismHeightShare = 0.4;
    // Its block at least this share of the drawing's height.
    static constexpr double minBlockHeightShare = 0.2;
};

}  // namespace stickslip::ui::testing
