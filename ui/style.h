// One palette and one set of sizes for every view, so that a colour means the same thing
// everywhere (Okabe–Ito colours: distinguishable with colour-vision deficiencies and on projectors).
#pragma once

#include "core/trajectory.h"

#include <QColor>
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

// Sizes chosen to be readable on a projector at 1920x1080.
constexpr int axisTitlePointSize = 12;
constexpr int axisLabelPointSize = 11;
constexpr int titlePointSize = 13;
constexpr int legendPointSize = 10;
constexpr double trajectoryPenWidth = 2.0;
constexpr double equilibriumPenWidth = 4.0;

}  // namespace stickslip::ui::style
