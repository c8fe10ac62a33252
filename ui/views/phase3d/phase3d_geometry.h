// The 3-D phase portrait's geometry, apart from painting: the Scene normalised to the unit cube
// (each axis with 1-2-5 ticks in true units), the orbits in cube coordinates, the sticking band S
// of eq. (10) (E_PD under PD) clipped to the box with its borders, where the S1, S2 and E_PID
// labels go, and the projection fitted to a viewport. Testable without a painter.
#pragma once

#include "ui/scene/scene.h"
#include "ui/views/phase3d/camera3d.h"

#include <Eigen/Core>

#include <QRectF>
#include <QString>

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

class QPointF;

namespace stickslip::ui::phase3d {

using Eigen::Vector3d;

constexpr int targetTicks = 5;      // ticks per axis, about
constexpr double fitRadius = 1.60;  // cube half-widths that fill the viewport before fitting

// Axes: a data interval mapped to [-1, 1] with 1-2-5 ticks.
struct AxisScale {
    double lo = -1.0, hi = 1.0, step = 0.5;
    int decimals = 1;
    std::vector<double> ticks;
    double toUnit(double value) const { return -1.0 + 2.0 * (value - lo) / (hi - lo); }
    double fromUnit(double unit) const { return lo + (unit + 1.0) * 0.5 * (hi - lo); }
};
double niceStep(double span, int targetTicks);
AxisScale makeScale(double mn, double mx);

// Sutherland–Hodgman: keeps the part of a convex polygon with n·p <= c.
std::vector<Eigen::Vector2d> clipHalfPlane(const std::vector<Eigen::Vector2d>& poly,
                                           const Eigen::Vector2d& n, double c);

// The scene normalised to the cube.
struct Geometry {
    struct Orbit {
        std::vector<Vector3d> p;    // unit-cube coordinates (X = y, Y = x, Z = v)
        std::vector<double> v;      // data v (sign decides the side of the v = 0 plane)
        std::vector<Mode> mode;
        std::vector<Vector3d> stickEntries;
        Vector3d start = Vector3d::Zero();
        bool hasStart = false;
        bool launched = false;
    };
    std::array<AxisScale, 3> axis;  // y, x, v
    std::vector<Orbit> orbits;
    // The limit cycle's period (highlighted under the orbits) and the reference run (dashed,
    // muted; ui/views/items/cycle_overlay.h), in unit-cube coordinates.
    std::vector<Vector3d> cycle;
    double cyclePeriod = 0.0;
    Orbit reference;
    bool hasReference = false;
    QString referenceLabel;
    std::size_t samples = 0;
    bool pid = true;
    double planeZ = 0.0;                      // unit Z of v = 0
    std::vector<Vector3d> band;               // S (PID) or E_PD (PD), in the v = 0 plane
    std::vector<std::pair<Vector3d, Vector3d>> bandBorders;
    Vector3d s1Centre, s2Centre;
    bool hasS1 = false, hasS2 = false;
    bool hasEquilibrium = false;              // E_PID segment
    Vector3d eLo, eHi;
    QString subtitle, warning;

    // Scratch buffers of the paint routine, kept between paints so that a repaint allocates
    // nothing proportional to the number of samples.
    struct Scratch {
        std::vector<QPointF> screen;
        std::vector<double> depth;
        std::vector<std::size_t> keep;
        std::vector<std::uint8_t> coverage;
    };
    mutable Scratch scratch;

    Vector3d toUnit(double y, double x, double v) const {
        return Vector3d(axis[0].toUnit(y), axis[1].toUnit(x), axis[2].toUnit(v));
    }
};

std::unique_ptr<Geometry> buildGeometry(const Scene& scene);

// The projection for the camera whose box, seen from the default distance, just fills the
// viewport (its eight corners inside it): a wide or a tall dock is filled, not only its inscribed
// square. Moving the camera closer still zooms in.
Projector fittedProjector(const Camera3D& camera, const QRectF& viewport);

}  // namespace stickslip::ui::phase3d
