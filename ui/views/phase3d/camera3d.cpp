#include "ui/views/phase3d/camera3d.h"

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

namespace {
constexpr double kPi = 3.14159265358979323846;
double radians(double deg) { return deg * kPi / 180.0; }
}  // namespace

void Camera3D::rotate(double dYawDeg, double dPitchDeg) {
    yawDeg = std::remainder(yawDeg + dYawDeg, 360.0);
    if (yawDeg <= -180.0) yawDeg += 360.0;
    pitchDeg = std::clamp(pitchDeg + dPitchDeg, minPitchDeg, maxPitchDeg);
}

void Camera3D::zoom(double factor) {
    if (!(factor > 0.0) || !std::isfinite(factor)) return;
    distance = std::clamp(distance / factor, minDistance, maxDistance);
}

Eigen::Vector3d Camera3D::eye() const {
    const double yaw = radians(yawDeg), pitch = radians(pitchDeg);
    const Eigen::Vector3d offset(0.0, -distance * std::cos(pitch), distance * std::sin(pitch));
    return target + Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * offset;
}

Eigen::Affine3d Camera3D::viewTransform() const {
    const Eigen::Vector3d e = eye();
    const Eigen::Vector3d forward = (target - e).normalized();
    Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ());
    if (right.squaredNorm() < 1e-24) right = Eigen::Vector3d::UnitX();  // pitch is clamped; safety
    right.normalize();
    const Eigen::Vector3d up = right.cross(forward);
    Eigen::Matrix3d r;
    r.row(0) = right.transpose();
    r.row(1) = up.transpose();
    r.row(2) = -forward.transpose();
    Eigen::Affine3d v = Eigen::Affine3d::Identity();
    v.linear() = r;
    v.translation() = -r * e;
    return v;
}

Projector::Projector(const Camera3D& camera, const QRectF& viewport, double fitRadius)
    : camera_(camera), view_(camera.viewTransform()), centre_(viewport.center()) {
    const double half = 0.5 * std::min(viewport.width(), viewport.height());
    const double d0 = Camera3D::defaultView().distance;
    const double r = std::max(fitRadius, 1e-9);
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    const double cx = centre_.x(), cy = centre_.y();
    if (camera.perspective) {
        // A sphere of radius r seen from d0 subtends a half-angle with tangent r / sqrt(d0^2 - r^2).
        focal_ = half * std::sqrt(std::max(d0 * d0 - r * r, 1e-9)) / r;
        p << focal_, 0, -cx, 0,
             0, -focal_, -cy, 0,
             0, 0, -1, 0,
             0, 0, -1, 0;
    } else {
        focal_ = half * d0 / r;
        const double s = focal_ / camera.distance;
        p << s, 0, 0, cx,
             0, -s, 0, cy,
             0, 0, -1, 0,
             0, 0, 0, 1;
    }
    matrix_ = p * view_.matrix();
}

void Projector::ray(const QPointF& device, Eigen::Vector3d* origin, Eigen::Vector3d* direction) const {
    const Eigen::Matrix3d rt = view_.linear().transpose();
    const Eigen::Vector3d t = view_.translation();
    const double dx = device.x() - centre_.x(), dy = device.y() - centre_.y();
    if (camera_.perspective) {
        const Eigen::Vector3d dc = Eigen::Vector3d(dx / focal_, -dy / focal_, -1.0).normalized();
        *origin = camera_.eye();
        *direction = rt * dc;
    } else {
        const double s = focal_ / camera_.distance;
        const Eigen::Vector3d oc(dx / s, -dy / s, 0.0);
        *origin = rt * (oc - t);
        *direction = rt * Eigen::Vector3d(0.0, 0.0, -1.0);
    }
}

bool Projector::faceFront(int axis, int sign) const {
    if (camera_.perspective) return camera_.eye()[axis] * sign > 1.0;
    const Eigen::Vector3d forward = view_.linear().transpose() * Eigen::Vector3d(0.0, 0.0, -1.0);
    return -forward[axis] * sign > 0.0;
}

}  // namespace stickslip::ui
