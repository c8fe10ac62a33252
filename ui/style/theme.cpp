#include "ui/style/theme.h"

#include <QApplication>

namespace stickslip::ui {

namespace {

// Okabe–Ito colours (distinguishable with colour-vision deficiencies) on white.
Theme makeLight() {
    Theme t;
    t.name = ThemeName::Light;
    t.background = QColor(0xFF, 0xFF, 0xFF);
    t.ink = QColor(0x22, 0x22, 0x22);
    t.subtleInk = QColor(0x55, 0x55, 0x55);
    t.grid = QColor(0xDD, 0xDD, 0xDD);
    t.frame = QColor(0xAA, 0xAA, 0xAA);
    t.panel = QColor(0xFF, 0xFF, 0xFF);
    t.blockFill = QColor(0xF3, 0xF4, 0xF6);
    t.ground = QColor(0xE6, 0xE1, 0xD8);
    t.modes = {QColor(0xD5, 0x5E, 0x00),   // vermillion: stuck
               QColor(0x00, 0x72, 0xB2),   // blue: slipping, v > 0
               QColor(0x00, 0x9E, 0x73)};  // bluish green: slipping, v < 0
    t.bandFill = QColor(0xF0, 0xE4, 0x42, 90);  // yellow, translucent
    t.bandBorder = QColor(0xB8, 0xA8, 0x00);
    t.bandInk = QColor(0x6B, 0x60, 0x00);
    t.equilibrium = QColor(0x00, 0x00, 0x00);
    t.controlForce = QColor(0xE6, 0x9F, 0x00);  // orange
    t.frictionForce = QColor(0x44, 0x44, 0x44);
    t.fit = QColor(0xCC, 0x79, 0xA7);  // reddish purple
    t.diagonal = QColor(0x80, 0x80, 0x80);
    t.paperValue = QColor(0x55, 0x55, 0x55);
    t.launched = QColor(0x56, 0xB4, 0xE9);  // sky blue
    t.warning = QColor(0xB0, 0x00, 0x00);
    t.series = {QColor(0x00, 0x00, 0x00), QColor(0xCC, 0x79, 0xA7), QColor(0x56, 0xB4, 0xE9)};
    return t;
}

// The same hues lightened for a near-black background; black things (the equilibrium sets, the
// first series) become near-white.
Theme makeDark() {
    Theme t;
    t.name = ThemeName::Dark;
    t.background = QColor(0x1B, 0x1D, 0x22);
    t.ink = QColor(0xE8, 0xE8, 0xE8);
    t.subtleInk = QColor(0xB4, 0xB8, 0xBE);
    t.grid = QColor(0x3A, 0x3E, 0x46);
    t.frame = QColor(0x6A, 0x70, 0x7A);
    t.panel = QColor(0x26, 0x29, 0x30);
    t.blockFill = QColor(0x2A, 0x2D, 0x34);
    t.ground = QColor(0x4A, 0x44, 0x3A);
    t.modes = {QColor(0xFF, 0x8C, 0x42), QColor(0x4D, 0xA8, 0xF0), QColor(0x2C, 0xCB, 0x9A)};
    t.bandFill = QColor(0xF0, 0xE4, 0x42, 60);
    t.bandBorder = QColor(0xD9, 0xC9, 0x3A);
    t.bandInk = QColor(0xF0, 0xE4, 0x70);
    t.equilibrium = QColor(0xF4, 0xF4, 0xF4);
    t.controlForce = QColor(0xF5, 0xB8, 0x2E);
    t.frictionForce = QColor(0xC4, 0xC4, 0xC4);
    t.fit = QColor(0xEF, 0x8E, 0xC4);
    t.diagonal = QColor(0x9A, 0x9A, 0x9A);
    t.paperValue = QColor(0xB0, 0xB0, 0xB0);
    t.launched = QColor(0x8F, 0xD3, 0xFF);
    t.warning = QColor(0xFF, 0x6B, 0x6B);
    t.series = {QColor(0xF4, 0xF4, 0xF4), QColor(0xEF, 0x8E, 0xC4), QColor(0x8F, 0xD3, 0xFF)};
    return t;
}

// Pure white and black, the hues darkened and saturated (a washed-out projector lightens them),
// lines 1.75x and markers 1.5x.
Theme makeProjector() {
    Theme t = makeLight();
    t.name = ThemeName::Projector;
    t.ink = QColor(0x00, 0x00, 0x00);
    t.subtleInk = QColor(0x30, 0x30, 0x30);
    t.grid = QColor(0xC8, 0xC8, 0xC8);
    t.frame = QColor(0x40, 0x40, 0x40);
    t.blockFill = QColor(0xEE, 0xEE, 0xEE);
    t.ground = QColor(0xD8, 0xD0, 0xC0);
    t.modes = {QColor(0xC0, 0x4A, 0x00), QColor(0x00, 0x5A, 0x9C), QColor(0x00, 0x78, 0x5A)};
    t.bandFill = QColor(0xF0, 0xE4, 0x42, 130);
    t.bandBorder = QColor(0x8A, 0x7E, 0x00);
    t.bandInk = QColor(0x4A, 0x42, 0x00);
    t.controlForce = QColor(0xC7, 0x86, 0x00);
    t.frictionForce = QColor(0x30, 0x30, 0x30);
    t.fit = QColor(0xA8, 0x3C, 0x82);
    t.diagonal = QColor(0x60, 0x60, 0x60);
    t.paperValue = QColor(0x30, 0x30, 0x30);
    t.launched = QColor(0x1E, 0x90, 0xD0);
    t.series = {QColor(0x00, 0x00, 0x00), QColor(0xA8, 0x3C, 0x82), QColor(0x1E, 0x90, 0xD0)};
    t.lineScale = 1.75;
    t.markerScale = 1.5;
    return t;
}

const Theme lightTheme = makeLight();
const Theme darkTheme = makeDark();
const Theme projectorTheme = makeProjector();

ThemeName current = ThemeName::Light;
double textScale = 1.0;

}  // namespace

const Theme& themeFor(ThemeName name) {
    switch (name) {
    case ThemeName::Light: return lightTheme;
    case ThemeName::Dark: return darkTheme;
    case ThemeName::Projector: return projectorTheme;
    }
    return lightTheme;
}

QString themeKey(ThemeName name) {
    switch (name) {
    case ThemeName::Light: return QStringLiteral("light");
    case ThemeName::Dark: return QStringLiteral("dark");
    case ThemeName::Projector: return QStringLiteral("projector");
    }
    return {};
}

QStringList themeKeys() {
    return {themeKey(ThemeName::Light), themeKey(ThemeName::Dark), themeKey(ThemeName::Projector)};
}

std::optional<ThemeName> themeFromKey(const QString& key) {
    for (ThemeName n : {ThemeName::Light, ThemeName::Dark, ThemeName::Projector})
        if (key.compare(themeKey(n), Qt::CaseInsensitive) == 0) return n;
    return std::nullopt;
}

QPalette themePalette(ThemeName name, const QPalette& light) {
    if (name != ThemeName::Dark) return light;
    const Theme& t = themeFor(name);
    QPalette p;
    const QColor window(0x23, 0x25, 0x2B), base(0x1B, 0x1D, 0x22), button(0x30, 0x33, 0x3A);
    for (QPalette::ColorGroup g : {QPalette::Active, QPalette::Inactive}) {
        p.setColor(g, QPalette::Window, window);
        p.setColor(g, QPalette::WindowText, t.ink);
        p.setColor(g, QPalette::Base, base);
        p.setColor(g, QPalette::AlternateBase, window);
        p.setColor(g, QPalette::Text, t.ink);
        p.setColor(g, QPalette::Button, button);
        p.setColor(g, QPalette::ButtonText, t.ink);
        p.setColor(g, QPalette::ToolTipBase, t.panel);
        p.setColor(g, QPalette::ToolTipText, t.ink);
        p.setColor(g, QPalette::PlaceholderText, t.subtleInk);
        p.setColor(g, QPalette::Highlight, QColor(0x2F, 0x6F, 0xB0));
        p.setColor(g, QPalette::HighlightedText, Qt::white);
        p.setColor(g, QPalette::Link, t.launched);
        p.setColor(g, QPalette::BrightText, Qt::white);
        p.setColor(g, QPalette::Light, QColor(0x40, 0x44, 0x4C));
        p.setColor(g, QPalette::Midlight, QColor(0x36, 0x3A, 0x42));
        p.setColor(g, QPalette::Mid, QColor(0x2C, 0x2F, 0x36));
        p.setColor(g, QPalette::Dark, QColor(0x14, 0x15, 0x19));
        p.setColor(g, QPalette::Shadow, Qt::black);
    }
    p.setColor(QPalette::Disabled, QPalette::Window, window);
    p.setColor(QPalette::Disabled, QPalette::Base, base);
    p.setColor(QPalette::Disabled, QPalette::Button, button);
    for (QPalette::ColorRole r : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
        p.setColor(QPalette::Disabled, r, QColor(0x80, 0x84, 0x8C));
    return p;
}

void applyApplicationPalette(ThemeName name) {
    // The light themes leave the desktop's palette as it is (a dark desktop stays dark); the dark
    // theme replaces it and gives it back when left.
    static std::optional<QPalette> desktop;
    if (name == ThemeName::Dark) {
        if (!desktop) desktop = QApplication::palette();
        QApplication::setPalette(themePalette(name, *desktop));
    } else if (desktop) {
        QApplication::setPalette(*desktop);
        desktop.reset();
    }
}

const Theme& currentTheme() { return themeFor(current); }
void setCurrentTheme(ThemeName name) { current = name; }
double currentTextScale() { return textScale; }
void setCurrentTextScale(double scale) { textScale = scale > 0 ? scale : 1.0; }

}  // namespace stickslip::ui
