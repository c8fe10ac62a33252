// An orbit camera and its projection for the 3-D phase portrait, in plain Eigen (no OpenGL), so
// the same QPainter code renders on screen, offscreen, to SVG and to PDF.
//
// World coordinates are the normalised unit cube [-1, 1]^3 of the view: X = y, Y = x, Z = v (up).
// The camera circles a target at `distance`; yaw turns it about the vertical Z axis (yaw = 0 looks
// along +Y, so X runs left to right on screen), pitch raises it above the X-Y plane.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <QPointF>
#include <QRectF>

namespace stickslip::ui {

struct Camera3D {
    double yawDeg = 30.0;     // degrees about the vertical axis
    double pitchDeg = 22.0;   // degrees above the horizontal plane, in [-89, 89]
    double distance = 7.0;    // from the target, in cube half-widths
    bool perspective = true;  // false: orthographic (parallel) projection
    Eigen::Vector3d target = Eigen::Vector3d::Zero();

    static constexpr double minPitchDeg = -89.0;
    static constexpr double maxPitchDeg = 89.0;
    static constexpr double minDistance = 3.0;    // the eye stays well outside the cube
    static constexpr double maxDistance = 40.0;

    // The view that shows the paper's Fig. 6 well: the v = 0 plane seen from above and the front.
    static Camera3D defaultView() { return Camera3D(); }

    // Turns by the given angles (pitch clamped, yaw wrapped to (-180, 180]).
    void rotate(double dYawDeg, double dPitchDeg);
    // Moves towards the target by `factor` (> 1 zooms in), clamped to [minDistance, maxDistance].
    void zoom(double factor);

    Eigen::Vector3d eye() const;
    // World -> camera: camera x to the right, y up, looking down -z.
    Eigen::Affine3d viewTransform() const;

    bool operator==(const Camera3D& o) const {
        return yawDeg == o.yawDeg && pitchDeg == o.pitchDeg && distance == o.distance &&
               perspective == o.perspective && target == o.target;
    }
    bool operator!=(const Camera3D& o) const { return !(*this == o); }
};

// Maps world points to device coordinates of a viewport with one 4x4 matrix
// (viewport x projection x view). The scale is chosen so that a sphere of radius `fitRadius`
// about the target fills the viewport at the default distance; moving the camera closer zooms in.
class Projector {
public:
    Projector(const Camera3D& camera, const QRectF& viewport, double fitRadius);

    // Device position of a world point; *depth receives the distance along the view direction.
    QPointF project(const Eigen::Vector3d& world, double* depth = nullptr) const {
        const Eigen::Vector4d h = matrix_ * world.homogeneous();
        if (depth) *depth = h[2];
        return QPointF(h[0] / h[3], h[1] / h[3]);
    }
    double depth(const Eigen::Vector3d& world) const { return (matrix_.row(2) * world.homogeneous())(0); }

    // The ray through a device point, in world coordinates (origin and unit direction).
    void ray(const QPointF& device, Eigen::Vector3d* origin, Eigen::Vector3d* direction) const;

    // Whether the face of the cube [-1, 1]^3 with outward normal s * e_axis is seen from outside.
    bool faceFront(int axis, int sign) const;

    const Eigen::Matrix4d& matrix() const { return matrix_; }
    const Camera3D& camera() const { return camera_; }

private:
    Camera3D camera_;
    Eigen::Affine3d view_;
    Eigen::Matrix4d matrix_;
    QPointF centre_;
    double focal_ = 1.0;  // device units per camera unit at unit depth (perspective)
};

}  // namespace stickslip::ui
