// Tolerances and sizes of tst_sweep_atlas_views, in one place.
#pragma once

#include <QSize>

namespace stickslip::ui::sweepatlas {

struct Tolerances {
    // A job's wait (QTRY_* timeouts): a small sweep or atlas takes well under a second on an
    // idle machine; a loaded one shared with builds takes many times that.
    static constexpr int jobTimeoutMs = 60000;
    // Branch points and cell amplitudes of the view's job against core called directly: the
    // same computation, so equal up to rounding.
    static constexpr double sameNumber = 1e-12;
    // The painted cells: the share of the cells whose centre pixel is the colour of their kind
    // (the cross-hair, the Routh–Hurwitz line and the legend box cover some).
    static constexpr double minCellsPaintedTheirColour = 0.6;
    // A picture with a result against the same view without one: the share of pixels that differ.
    static constexpr double minContentFraction = 0.05;
    static constexpr QSize renderSize{800, 600};
    static constexpr QSize dockSize{550, 400};
    // At the dock size the controls leave the canvas at least this share of the view's height.
    static constexpr double minCanvasHeightShare = 0.5;
};

}  // namespace stickslip::ui::sweepatlas
