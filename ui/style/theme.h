// Themes: light (the paper's look: white figures, dark ink), dark (a dark room, a dark desktop) and
// projector (pure white and black, saturated colours, thick lines and large markers for the back
// row). A colour keeps its meaning in every theme: the same hue family for stick, slip+, slip−,
// the sticking band, the equilibrium sets, the control force and the friction force, adjusted for
// contrast on the theme's background (mode colours >= 3:1, text >= 4.5:1, WCAG; tests/ui
// tst_themes checks every view).
//
// One theme is current for the process (the window, or a headless export): ui/style/style.h reads it.
// Views take their colours when they are built and when they paint, so a window rebuilds its
// views when the theme changes (MainWindow::setTheme).
#pragma once

#include <QColor>
#include <QPalette>
#include <QString>
#include <QStringList>

#include <array>
#include <optional>

namespace stickslip::ui {

enum class ThemeName { Light, Dark, Projector };

struct Theme {
    ThemeName name = ThemeName::Light;
    // The figure: background (plot, canvas, painted views), ink (text, axes, frames), subtle ink
    // (secondary text, dimension lines), grid lines, the border of boxes, the fill of a boxed
    // label (used translucent), the fill of a diagram's blocks and of the 3-D back planes, the
    // mechanism's ground.
    QColor background, ink, subtleInk, grid, frame, panel, blockFill, ground;
    // The meanings (style.h): stick, slip+, slip−; the band (fill translucent, border);
    // equilibrium sets; control and friction force; the map's fit, the diagonal, the paper's
    // values, launched trajectories; the three series of a comparison plot; warnings.
    std::array<QColor, 3> modes;
    QColor bandFill, bandBorder, bandInk, equilibrium, controlForce, frictionForce, fit, diagonal, paperValue,
        launched, warning;
    std::array<QColor, 3> series;
    // Multipliers of the trajectory and equilibrium pens and of the markers.
    double lineScale = 1.0;
    double markerScale = 1.0;
};

const Theme& themeFor(ThemeName name);
// "light", "dark", "projector".
QString themeKey(ThemeName name);
QStringList themeKeys();
// The theme of that key (case-insensitive), nullopt for anything else.
std::optional<ThemeName> themeFromKey(const QString& key);
// A widget palette in the theme's colours (the window's panels and menus): the system's for light.
QPalette themePalette(ThemeName name, const QPalette& light);
// Gives the application the dark palette for the dark theme, and back the desktop's it had before
// for the others. Needs a QApplication.
void applyApplicationPalette(ThemeName name);

// The process's current theme (light until set) and the window's text scale (1, or
// style::presentationScale in the window's presentation mode: fonts, pens and markers of the views
// built while it is set).
const Theme& currentTheme();
void setCurrentTheme(ThemeName name);
double currentTextScale();
void setCurrentTextScale(double scale);

}  // namespace stickslip::ui
