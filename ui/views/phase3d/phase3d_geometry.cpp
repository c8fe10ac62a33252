#include "ui/views/phase3d/phase3d_geometry.h"

#include "ui/scene/compare.h"

#include <QPointF>
#include <QString>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

namespace stickslip::ui::phase3d {

namespace {
QString fromView(std::string_view sv) { return QString::fromUtf8(sv.data(), static_cast<int>(sv.size())); }
}  // namespace

double niceStep(double span, int targetTicks) {
    const double raw = span / std::max(1, targetTicks);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double n = raw / magnitude;
    const double nice = n < 1.5 ? 1.0 : n < 3.0 ? 2.0 : n < 7.0 ? 5.0 : 10.0;
    return nice * magnitude;
}

AxisScale makeScale(double mn, double mx) {
    AxisScale s;
    if (!std::isfinite(mn) || !std::isfinite(mx)) mn = -1.0, mx = 1.0;
    if (mx - mn < 1e-12 * std::max({1.0, std::abs(mn), std::abs(mx)})) {
        const double pad = std::max(1e-3, 0.1 * std::abs(mx));
        mn -= pad;
        mx += pad;
    }
    s.step = niceStep(mx - mn, targetTicks);
    s.lo = std::floor(mn / s.step + 1e-9) * s.step;
    s.hi = std::ceil(mx / s.step - 1e-9) * s.step;
    if (s.hi <= s.lo) s.hi = s.lo + s.step;
    s.decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(s.step) - 1e-9)));
    const int n = static_cast<int>(std::lround((s.hi - s.lo) / s.step));
    for (int i = 0; i <= n; ++i) s.ticks.push_back(s.lo + i * s.step);
    return s;
}

// Sutherland–Hodgman: keeps the part of a convex polygon with n·p <= c.
std::vector<Eigen::Vector2d> clipHalfPlane(const std::vector<Eigen::Vector2d>& poly,
                                           const Eigen::Vector2d& n, double c) {
    std::vector<Eigen::Vector2d> out;
    if (poly.empty()) return out;
    if (n.squaredNorm() == 0.0) return c >= 0.0 ? poly : out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Eigen::Vector2d& a = poly[i];
        const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
        const double da = n.dot(a) - c, db = n.dot(b) - c;
        if (da <= 0) out.push_back(a);
        if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

std::unique_ptr<Geometry> buildGeometry(const Scene& scene) {
    auto g = std::make_unique<Geometry>();
    const Parameters& p = scene.parameters;
    const SceneGeometry& sg = scene.geometry;
    g->pid = sg.pid;

    // Bounds: the scene's bounds of the planes (all orbits, the starts, E_PID) and the origin.
    std::array<double, 3> mn{0.0, 0.0, 0.0}, mx{0.0, 0.0, 0.0};
    auto include = [&](double y, double x, double v) {
        const double c[3] = {y, x, v};
        if (!std::isfinite(y) || !std::isfinite(x) || !std::isfinite(v)) return;
        for (int k = 0; k < 3; ++k) mn[k] = std::min(mn[k], c[k]), mx[k] = std::max(mx[k], c[k]);
    };
    const std::vector<const Trajectory*> trajectories = scene.trajectories();
    if (scene.boundsYV.valid && scene.boundsXV.valid) {
        include(scene.boundsYV.xLo, scene.boundsXV.xLo, scene.boundsXV.yLo);
        include(scene.boundsYV.xHi, scene.boundsXV.xHi, scene.boundsXV.yHi);
    }
    const Scene* reference = scene.reference.get();
    if (reference && reference->boundsYV.valid && reference->boundsXV.valid) {
        include(reference->boundsYV.xLo, reference->boundsXV.xLo, reference->boundsXV.yLo);
        include(reference->boundsYV.xHi, reference->boundsXV.xHi, reference->boundsXV.yHi);
    }
    const double yH = sg.stickingBand ? sg.ePID.hi : std::numeric_limits<double>::infinity();
    if (sg.stickingBand) {
        include(sg.ePID.lo, 0.0, 0.0);
        include(sg.ePID.hi, 0.0, 0.0);
    }
    for (int k = 0; k < 3; ++k) g->axis[k] = makeScale(mn[k], mx[k]);
    g->planeZ = g->axis[2].toUnit(0.0);

    // Orbits.
    for (std::size_t o = 0; o < trajectories.size(); ++o) {
        const Trajectory& t = *trajectories[o];
        Geometry::Orbit orbit;
        orbit.launched = o > 0;
        orbit.p.reserve(t.size());
        orbit.v.reserve(t.size());
        orbit.mode.reserve(t.size());
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (!std::isfinite(t.y[i]) || !std::isfinite(t.x[i]) || !std::isfinite(t.v[i])) continue;
            orbit.p.push_back(g->toUnit(t.y[i], t.x[i], t.v[i]));
            orbit.v.push_back(t.v[i]);
            orbit.mode.push_back(i < t.mode.size() ? t.mode[i] : Mode::SlipPositive);
        }
        for (const Event& e : t.events)
            if (e.kind == EventKind::Stick && e.z.allFinite())
                orbit.stickEntries.push_back(g->toUnit(e.z[0], e.z[1], e.z[2]));
        if (!orbit.p.empty()) {
            orbit.start = orbit.p.front();
            orbit.hasStart = true;
        } else if (o > 0 && o - 1 < scene.launchedStarts.size()) {
            const State& z = scene.launchedStarts[o - 1];
            orbit.start = g->toUnit(z[0], z[1], z[2]);
            orbit.hasStart = z.allFinite();
        }
        g->samples += orbit.p.size();
        g->orbits.push_back(std::move(orbit));
    }

    if (const CycleReport* c = scene.highlightedCycle()) {
        const Trajectory& t = c->periodSamples;
        g->cycle.reserve(t.size());
        for (std::size_t i = 0; i < t.size(); ++i)
            if (std::isfinite(t.y[i]) && std::isfinite(t.x[i]) && std::isfinite(t.v[i]))
                g->cycle.push_back(g->toUnit(t.y[i], t.x[i], t.v[i]));
        g->cyclePeriod = c->period;
    }
    if (reference) {
        const Trajectory& t = *reference->main;
        Geometry::Orbit& o = g->reference;
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (!std::isfinite(t.y[i]) || !std::isfinite(t.x[i]) || !std::isfinite(t.v[i])) continue;
            o.p.push_back(g->toUnit(t.y[i], t.x[i], t.v[i]));
            o.v.push_back(t.v[i]);
            o.mode.push_back(i < t.mode.size() ? t.mode[i] : Mode::SlipPositive);
        }
        g->hasReference = o.p.size() > 1;
        g->referenceLabel = QStringLiteral("reference: ") + referenceLegendText(scene);
    }

    // The strip |K_i y + K_p x| <= F_s of the v = 0 plane (eq. 10; E_PD under PD), in data (y, x).
    const AxisScale& ay = g->axis[0];
    const AxisScale& ax = g->axis[1];
    std::vector<Eigen::Vector2d> box{{ay.lo, ax.lo}, {ay.hi, ax.lo}, {ay.hi, ax.hi}, {ay.lo, ax.hi}};
    // |n·(y, x)| <= bound: under PID n = (1, K_p/K_i), bound y_H; under PD n = (0, 1), bound x_H.
    const Eigen::Vector2d n = sg.stickingBand ? Eigen::Vector2d(1.0, sg.bandRatio) : Eigen::Vector2d(0.0, 1.0);
    const double bound = sg.stickingBand ? sg.ePID.hi : sg.ePD.hi;
    std::vector<Eigen::Vector2d> band = clipHalfPlane(clipHalfPlane(box, n, bound), -n, bound);
    auto unit2 = [&](const Eigen::Vector2d& q) { return g->toUnit(q[0], q[1], 0.0); };
    for (const auto& q : band) g->band.push_back(unit2(q));
    const double tol = 1e-9 * std::max(1.0, std::isfinite(bound) ? bound : 1.0);
    for (std::size_t i = 0; i < band.size() && band.size() > 2; ++i) {
        const auto& a = band[i];
        const auto& b = band[(i + 1) % band.size()];
        const double fa = std::abs(n.dot(a)), fb = std::abs(n.dot(b));
        if (std::abs(fa - bound) < tol && std::abs(fb - bound) < tol && n.dot(a) * n.dot(b) > 0)
            g->bandBorders.emplace_back(unit2(a), unit2(b));
    }
    auto centreOf = [&](const std::vector<Eigen::Vector2d>& poly, Vector3d* c) {
        if (poly.size() < 3) return false;
        double area = 0.0;
        Eigen::Vector2d m = Eigen::Vector2d::Zero();
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const auto& a = poly[i];
            const auto& b = poly[(i + 1) % poly.size()];
            const double cr = a[0] * b[1] - b[0] * a[1];
            area += cr;
            m += (a + b) * cr;
        }
        // Normalised area (fraction of the box) must be visible to deserve a label.
        const double boxArea = (ay.hi - ay.lo) * (ax.hi - ax.lo);
        if (std::abs(area) * 0.5 < 0.01 * boxArea) return false;
        m /= 3.0 * area;
        *c = unit2(m);
        return true;
    };
    if (sg.stickingBand) {
        g->hasS1 = centreOf(clipHalfPlane(band, Eigen::Vector2d(0, -1), 0.0), &g->s1Centre);
        g->hasS2 = centreOf(clipHalfPlane(band, Eigen::Vector2d(0, 1), 0.0), &g->s2Centre);
        // Prefer the outer ends of the strip (near the largest |x| of the box), where orbits seldom
        // pass, over the centroids, which lie where the stick segments run.
        auto outer = [&](double xs, Vector3d* c) {
            const double ys = -sg.bandRatio * xs;  // the strip's centre line, u = 0
            if (ys < ay.lo + 0.05 * (ay.hi - ay.lo) || ys > ay.hi - 0.05 * (ay.hi - ay.lo)) return;
            *c = unit2(Eigen::Vector2d(ys, xs));
        };
        if (g->hasS1 && ax.hi > 0) outer(ax.hi - 0.06 * (ax.hi - ax.lo), &g->s1Centre);
        if (g->hasS2 && ax.lo < 0) outer(ax.lo + 0.06 * (ax.hi - ax.lo), &g->s2Centre);
        if (std::isfinite(yH)) {
            g->hasEquilibrium = true;
            g->eLo = g->toUnit(std::max(-yH, ay.lo), 0.0, 0.0);
            g->eHi = g->toUnit(std::min(yH, ay.hi), 0.0, 0.0);
        }
    } else {
        g->hasS1 = centreOf(band, &g->s1Centre);  // one label, E_PD
    }

    // Subtitle: the model in one line; a warning when the run did not end normally.
    QString sub = fromView(title(p.law));
    sub += QStringLiteral(", b = %1 N\u00b7s/m").arg(p.b, 0, 'g', 4);
    if (p.law == SlipLaw::Exponential) sub += QStringLiteral(", v\u2080 = %1 m/s").arg(p.v0, 0, 'g', 4);
    sub += g->pid ? QStringLiteral(" \u00b7 PID") : QStringLiteral(" \u00b7 PD");
    sub += QStringLiteral(" \u00b7 ") + fromView(title(p.formulation));
    if (p.formulation == Formulation::KarnoppBand)
        sub += QStringLiteral(" (\u03b1 = %1 m/s)").arg(p.alpha, 0, 'g', 3);
    if (!scene.launched.empty()) sub += QStringLiteral(" \u00b7 %1 launched").arg(scene.launched.size());
    g->subtitle = sub;
    const StopReason r = scene.main->stopReason;
    if (isFailure(r) || r == StopReason::Cancelled || !scene.main->warnings.empty())
        g->warning = QString::fromStdString(describeStop(*scene.main));
    return g;
}

Projector fittedProjector(const Camera3D& camera, const QRectF& viewport) {
    Camera3D probe = camera;
    probe.distance = Camera3D::defaultView().distance;
    double radius = fitRadius;
    QRectF frame = viewport;  // the projection's frame, moved so that the box is centred
    for (int pass = 0; pass < 6; ++pass) {  // perspective: the scale is not linear in the radius
        const Projector pr(probe, frame, radius);
        double left = 1e300, right = -1e300, top = 1e300, bottom = -1e300;
        for (int k = 0; k < 8; ++k) {
            const Vector3d corner(k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0);
            const QPointF q = pr.project(corner);
            left = std::min(left, q.x());
            right = std::max(right, q.x());
            top = std::min(top, q.y());
            bottom = std::max(bottom, q.y());
        }
        if (!(right > left) || !(bottom > top)) break;
        const double s = std::min(viewport.width() / (right - left), viewport.height() / (bottom - top));
        radius = std::clamp(radius / s, 0.3, 4.0);
        frame.translate(viewport.center() - QPointF(0.5 * (left + right), 0.5 * (top + bottom)));
    }
    return Projector(camera, frame, radius);
}

}  // namespace stickslip::ui::phase3d
