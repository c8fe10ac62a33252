// One palette and one set of sizes for every view, so that a colour means the same thing
// everywhere (Okabe–Ito colours: distinguishable with colour-vision deficiencies and on projectors).
#pragma once

#include "core/trajectory.h"

#include <QColor>

#include <cmath>
#include <QString>

namespace stickslip::ui::style {

inline QColor modeColor(Mode m) {
    switch (m) {
    case Mode::Stick: return QColor(0xD5, 0x5E, 0x00);         // vermillion: stuck
    case Mode::SlipPositive: return QColor(0x00, 0x72, 0xB2);  // blue: slipping, v > 0
    case Mode::SlipNegative: return QColor(0x00, 0x9E, 0x73);  // bluish green: slipping, v < 0
    }
    return Qt::black;
}
inline QString modeLabel(Mode m) {
    switch (m) {
    case Mode::Stick: return QStringLiteral("stick");
    case Mode::SlipPositive: return QStringLiteral("slip+ (v > 0)");
    case Mode::SlipNegative: return QStringLiteral("slip\u2212 (v < 0)");
    }
    return {};
}

inline QColor stickingBandFill() { return QColor(0xF0, 0xE4, 0x42, 90); }   // yellow, translucent
inline QColor stickingBandBorder() { return QColor(0xB8, 0xA8, 0x00); }
inline QColor equilibriumSet() { return QColor(0x00, 0x00, 0x00); }        // E_PD, E_PID: black
inline QColor stickMarker() { return QColor(0xD5, 0x5E, 0x00); }           // same as Stick
inline QColor launchedAccent() { return QColor(0x56, 0xB4, 0xE9); }        // sky blue
inline QColor fitCurve() { return QColor(0xCC, 0x79, 0xA7); }              // reddish purple
inline QColor diagonal() { return QColor(0x80, 0x80, 0x80); }
inline QColor paperValue() { return QColor(0x55, 0x55, 0x55); }
inline QColor controlForce() { return QColor(0xE6, 0x9F, 0x00); }          // orange
inline QColor frictionForce() { return QColor(0x44, 0x44, 0x44); }
inline QColor staticLevel() { return QColor(0xD5, 0x5E, 0x00); }           // ±F_s: the stick level
// Series compared on one plot (the three slip laws of Fig. 3, the three parameter sets of a
// table in Figs. 7-9): colours none of the mode colours use, told apart by their markers too.
inline QColor seriesColor(int i) {
    switch (((i % 3) + 3) % 3) {
    case 0: return QColor(0x00, 0x00, 0x00);   // black
    case 1: return QColor(0xCC, 0x79, 0xA7);   // reddish purple
    default: return QColor(0x56, 0xB4, 0xE9);  // sky blue
    }
}

// Relative luminance (WCAG) and the contrast ratio of two colours (1 to 21).
inline double luminance(const QColor& c) {
    auto channel = [](double v) { return v <= 0.03928 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
    return 0.2126 * channel(c.redF()) + 0.7152 * channel(c.greenF()) + 0.0722 * channel(c.blueF());
}
inline double contrast(const QColor& a, const QColor& b) {
    const double la = luminance(a) + 0.05, lb = luminance(b) + 0.05;
    return la > lb ? la / lb : lb / la;
}
// `preferred` when it reads on `background` (contrast at least 4.5), else black or white.
inline QColor readableOn(const QColor& background, const QColor& preferred) {
    if (contrast(background, preferred) >= 4.5) return preferred;
    return contrast(background, Qt::black) >= contrast(background, Qt::white) ? QColor(Qt::black)
                                                                              : QColor(Qt::white);
}
// `c` lightened (on a dark background) or darkened (on a light one) until it reads on
// `background`, keeping its hue: coloured text and swatches in any desktop theme.
inline QColor legibleOn(const QColor& background, QColor c, double minContrast = 4.5) {
    const bool dark = background.lightness() < 128;
    for (int i = 0; i < 8 && contrast(background, c) < minContrast; ++i) {
        if (dark) c = c.lightness() < 40 ? QColor(0x80, 0x80, 0x80) : c.lighter(125);
        else c = c.darker(125);
    }
    return c;
}

// a + t (b - a), channel by channel.
inline QColor mix(const QColor& a, const QColor& b, double t) {
    return QColor::fromRgbF(float(a.redF() + t * (b.redF() - a.redF())),
                            float(a.greenF() + t * (b.greenF() - a.greenF())),
                            float(a.blueF() + t * (b.blueF() - a.blueF())));
}

// Sizes chosen to be readable on a projector at 1920x1080.
constexpr int axisTitlePointSize = 12;
constexpr int axisLabelPointSize = 11;
constexpr int titlePointSize = 13;
constexpr int legendPointSize = 10;
constexpr double trajectoryPenWidth = 2.0;
constexpr double equilibriumPenWidth = 4.0;
// Presentation (slides, projector): text and lines this many times their normal size at the same
// picture size (export at this multiple of the resolution); above the 1.6 a projector needs, so
// that the rounding of glyphs to pixels keeps it above.
constexpr double presentationScale = 1.75;

// ---- The analysis views: the sweep (bifurcation diagram) and the gain atlas ------------------
namespace analysis {
// The map's fixed points along a sweep: black, as the fixed points of the iteration map (solid
// stable, dashed unstable); the orbit diagram's points are stick positions (stickMarker()).
inline QColor fixedPointBranch() { return QColor(0x00, 0x00, 0x00); }
// The model's current value: the sweep's vertical marker, the atlas's cross-hair (drawn on a
// white halo so it reads over every cell colour).
inline QColor currentValue() { return QColor(0x22, 0x22, 0x22); }
// Atlas cells: the two verdicts without a cycle in muted colours none of the amplitude map uses.
inline QColor settles() { return QColor(0xC6, 0xD0, 0xDA); }    // muted blue-grey
inline QColor unstable() { return QColor(0xE2, 0xA4, 0x96); }   // muted terracotta
inline QColor undecided() { return QColor(0x9A, 0x9A, 0x9A); }
inline QColor pendingCell() { return QColor(0xF2, 0xF2, 0xF2); }
inline QColor bandArtefactHatch() { return QColor(0x00, 0x00, 0x00, 170); }
inline QColor routhHurwitz() { return QColor(0x00, 0x00, 0x00); }
// The cycle amplitude's colour map: viridis (perceptually uniform, readable in grey and with
// colour-vision deficiencies), t in [0, 1] from small to large.
inline QColor amplitude(double t) {
    static const QColor stops[] = {QColor(0x44, 0x01, 0x54), QColor(0x47, 0x2D, 0x7B), QColor(0x3B, 0x52, 0x8B),
                                   QColor(0x2C, 0x72, 0x8E), QColor(0x21, 0x91, 0x8C), QColor(0x28, 0xAE, 0x80),
                                   QColor(0x5E, 0xC9, 0x62), QColor(0xAD, 0xDC, 0x30), QColor(0xFD, 0xE7, 0x25)};
    constexpr int last = int(sizeof stops / sizeof stops[0]) - 1;
    const double c = std::isfinite(t) ? (t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t) : 0.0;
    const double s = c * last;
    const int i = int(s) < last ? int(s) : last - 1;
    return mix(stops[i], stops[i + 1], s - i);
}
constexpr int amplitudeStops = 9;
}  // namespace analysis

}  // namespace stickslip::ui::style
