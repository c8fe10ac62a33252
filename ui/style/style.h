// One palette and one set of sizes for every view, so that a colour means the same thing
// everywhere (Okabe–Ito colours: distinguishable with colour-vision deficiencies and on projectors).
#pragma once

#include "core/trajectory.h"
#include "ui/style/theme.h"

#include <qwt_color_map.h>
#include <qwt_interval.h>

#include <QColor>
#include <QString>

#include <cmath>

namespace stickslip::ui::style {

// The current theme (ui/style/theme.h): every colour below is the theme's, so that a colour means the
// same in every theme.
inline const Theme& theme() { return currentTheme(); }

inline QColor modeColor(Mode m) {
    switch (m) {
    case Mode::Stick: return theme().modes[0];         // vermillion: stuck
    case Mode::SlipPositive: return theme().modes[1];  // blue: slipping, v > 0
    case Mode::SlipNegative: return theme().modes[2];  // bluish green: slipping, v < 0
    }
    return theme().ink;
}
inline QString modeLabel(Mode m) {
    switch (m) {
    case Mode::Stick: return QStringLiteral("stick");
    case Mode::SlipPositive: return QStringLiteral("slip+ (v > 0)");
    case Mode::SlipNegative: return QStringLiteral("slip\u2212 (v < 0)");
    }
    return {};
}

// The figure: background, text and axes, secondary text, grid, box borders, the fill of boxed
// labels (opaque; callers make it translucent), diagram blocks and 3-D back planes, the ground.
inline QColor background() { return theme().background; }
inline QColor ink() { return theme().ink; }
inline QColor subtleInk() { return theme().subtleInk; }
inline QColor grid() { return theme().grid; }
inline QColor frame() { return theme().frame; }
inline QColor panel(int alpha = 255) {
    QColor c = theme().panel;
    c.setAlpha(alpha);
    return c;
}
inline QColor blockFill() { return theme().blockFill; }
inline QColor ground() { return theme().ground; }
inline QColor warning() { return theme().warning; }
inline bool darkBackground() { return theme().background.lightness() < 128; }

inline QColor stickingBandFill() { return theme().bandFill; }   // yellow, translucent
inline QColor stickingBandBorder() { return theme().bandBorder; }
inline QColor stickingBandInk() { return theme().bandInk; }     // text about the band
inline QColor equilibriumSet() { return theme().equilibrium; }  // E_PD, E_PID: black on white
inline QColor stickMarker() { return theme().modes[0]; }        // same as Stick
inline QColor launchedAccent() { return theme().launched; }     // sky blue
inline QColor fitCurve() { return theme().fit; }                // reddish purple
inline QColor diagonal() { return theme().diagonal; }
inline QColor paperValue() { return theme().paperValue; }
inline QColor controlForce() { return theme().controlForce; }   // orange
inline QColor frictionForce() { return theme().frictionForce; }
inline QColor staticLevel() { return theme().modes[0]; }        // ±F_s: the stick level
// Series compared on one plot (the three slip laws of Fig. 3, the three parameter sets of a
// table in Figs. 7-9): colours none of the mode colours use, told apart by their markers too.
inline QColor seriesColor(int i) { return theme().series[std::size_t(((i % 3) + 3) % 3)]; }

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

// The CIE76 colour difference (Delta E in CIELAB, D65): about 2.3 is just noticeable; lines of
// different meaning want far more.
inline double colourDifference(const QColor& a, const QColor& b) {
    auto lab = [](const QColor& c, double out[3]) {
        auto lin = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
        const double r = lin(c.redF()), g = lin(c.greenF()), bl = lin(c.blueF());
        const double xyz[3] = {(0.4124 * r + 0.3576 * g + 0.1805 * bl) / 0.95047,
                               0.2126 * r + 0.7152 * g + 0.0722 * bl,
                               (0.0193 * r + 0.1192 * g + 0.9505 * bl) / 1.08883};
        double f[3];
        for (int i = 0; i < 3; ++i)
            f[i] = xyz[i] > 0.008856 ? std::cbrt(xyz[i]) : 7.787 * xyz[i] + 16.0 / 116.0;
        out[0] = 116.0 * f[1] - 16.0;
        out[1] = 500.0 * (f[0] - f[1]);
        out[2] = 200.0 * (f[1] - f[2]);
    };
    double la[3], lb[3];
    lab(a, la);
    lab(b, lb);
    return std::sqrt((la[0] - lb[0]) * (la[0] - lb[0]) + (la[1] - lb[1]) * (la[1] - lb[1]) +
                     (la[2] - lb[2]) * (la[2] - lb[2]));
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

// The window's presentation mode: text, pens and markers of the views this many times their size
// (1 elsewhere, and in every export: there the resolution scales them).
inline double textScale() { return currentTextScale(); }
// A point size of the views' text at the current text scale.
inline int points(int pointSize) { return int(std::lround(pointSize * textScale())); }
// The theme's multiplier of trajectory and equilibrium pens (projector: thicker), and of markers.
inline double lineScale() { return theme().lineScale; }
inline double markerScale() { return theme().markerScale; }
// A pen of the Qwt plots (trajectories, equilibrium sets, legend swatches) of `width` at 96 dpi:
// the theme's line scale and the window's text scale applied.
inline double plotPenWidth(double width) { return width * lineScale() * textScale(); }
// A marker of `sizePx` at 96 dpi in the Qwt plots.
inline int plotMarkerSize(int sizePx) { return int(std::lround(sizePx * markerScale() * textScale())); }

// ---- The analysis views: the sweep (bifurcation diagram) and the gain atlas ------------------
namespace analysis {
// The map's fixed points along a sweep: black, as the fixed points of the iteration map (solid
// stable, dashed unstable); the orbit diagram's points are stick positions (stickMarker()).
inline QColor fixedPointBranch() { return theme().equilibrium; }  // black on white, the theme's
// The model's current value: the atlas's cross-hair (drawn on a white halo so it reads over every
// cell colour); the sweep's marker, on the canvas, is the theme's ink.
inline QColor currentValue() { return QColor(0x22, 0x22, 0x22); }
// Atlas cells: the two verdicts without a cycle in muted colours none of the amplitude map uses.
inline QColor settles() { return QColor(0xC6, 0xD0, 0xDA); }    // muted blue-grey
inline QColor unstable() { return QColor(0xE2, 0xA4, 0x96); }   // muted terracotta
inline QColor undecided() { return QColor(0x9A, 0x9A, 0x9A); }
inline QColor pendingCell() { return QColor(0xF2, 0xF2, 0xF2); }
// Drawn over the atlas's cells (their colours the same in every theme): black on a white halo.
inline QColor bandArtefactHatch() { return QColor(0x00, 0x00, 0x00, 170); }
inline QColor routhHurwitz() { return QColor(0x00, 0x00, 0x00); }
// The cycle amplitude's colour map: viridis (perceptually uniform, readable in grey and with
// colour-vision deficiencies), its stops evenly spaced, interpolated in RGB by Qwt.
constexpr int amplitudeStops = 9;
inline const QwtLinearColorMap& amplitudeMap() {
    struct Viridis : QwtLinearColorMap {
        Viridis() : QwtLinearColorMap(stop(0), stop(amplitudeStops - 1)) {
            for (int i = 1; i < amplitudeStops - 1; ++i) addColorStop(double(i) / (amplitudeStops - 1), stop(i));
        }
        static QColor stop(int i) {
            static const QRgb stops[amplitudeStops] = {0x440154, 0x472D7B, 0x3B528B, 0x2C728E, 0x21918C,
                                                       0x28AE80, 0x5EC962, 0xADDC30, 0xFDE725};
            return QColor(stops[i]);
        }
    };
    static const Viridis map;
    return map;
}
// t in [0, 1] from small to large (clamped; not a number: the smallest).
inline QColor amplitude(double t) {
    return QColor::fromRgb(amplitudeMap().rgb(QwtInterval(0.0, 1.0), std::isfinite(t) ? t : 0.0));
}
}  // namespace analysis

}  // namespace stickslip::ui::style
