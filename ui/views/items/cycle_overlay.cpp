#include "ui/views/items/cycle_overlay.h"

#include "ui/scene/compare.h"
#include "ui/style/style.h"
#include "ui/views/items/trajectory_items.h"

#include <qwt_graphic.h>
#include <qwt_plot.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <QLocale>
#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>
#include <optional>

namespace stickslip::ui {

namespace {

quint64 nextSerial() {
    static quint64 serial = 0;
    return ++serial;
}

}  // namespace

namespace overlay {

QColor cycleHighlightColor() { return QColor(0x6A, 0x3D, 0x9A, 80); }

QColor referenceColor(Mode mode) {
    // Halfway to a mid grey, then lighter: the hue stays recognisable, the weight drops.
    return style::mix(style::modeColor(mode), QColor(0x9A, 0x9A, 0x9A), 0.5).lighter(108);
}

QColor referenceGrey() { return QColor(0x80, 0x80, 0x80); }

QPen referencePen(const QColor& colour, double width) {
    QPen pen(colour, width, Qt::CustomDashLine);
    pen.setDashPattern({3.0, 2.2});  // in pen widths
    pen.setCapStyle(Qt::FlatCap);
    pen.setJoinStyle(Qt::BevelJoin);
    return pen;
}

QString cycleLegend(const CycleReport& cycle) {
    return QStringLiteral("limit cycle (period %1 s)").arg(QLocale::c().toString(cycle.period, 'g', 3));
}

QString referenceLegend(const Scene& scene) {
    return QStringLiteral("reference: %1").arg(referenceLegendText(scene));
}

QRectF referenceBounds(const Scene& scene, Quantity h, Quantity v) {
    if (!scene.reference) return QRectF();
    const Scene& r = *scene.reference;
    const PlaneBounds* b = nullptr;
    if (h == Quantity::X && v == Quantity::V) b = &r.boundsXV;
    else if (h == Quantity::Y && v == Quantity::X) b = &r.boundsYX;
    else if (h == Quantity::Y && v == Quantity::V) b = &r.boundsYV;
    if (!b || !b->valid) return QRectF();
    return QRectF(QPointF(b->xLo, b->yLo), QPointF(b->xHi, b->yHi));
}

}  // namespace overlay

// ---- CycleHighlightItem ----------------------------------------------------------------------

namespace {

// One period as one polyline in device pixels (toDevice): where the period crosses itself the
// band is not darker. A band 13 px wide shows no step of 2 px: a few hundred vertices, not a
// period's samples.
template <class ToDevice>
QPolygonF bandPolyline(const std::vector<QPointF>& points, ToDevice&& toDevice) {
    QPolygonF line;
    line.reserve(int(points.size()));
    QPointF last(1e300, 1e300);
    for (const QPointF& p : points) {
        const QPointF q = toDevice(p);
        if (std::abs(q.x() - last.x()) + std::abs(q.y() - last.y()) < 2.0) continue;
        line << q;
        last = q;
    }
    const QPointF end = toDevice(points.back());
    if (line.back() != end) line << end;  // the period closes
    return line;
}

void strokeBand(PolylineRaster& raster, const std::vector<QPointF>& points, const QwtScaleMap& xMap,
                const QwtScaleMap& yMap, const QColor& color) {
    const QTransform& t = raster.transform();  // scale and translation only (usable())
    const QPolygonF line = bandPolyline(points, [&](const QPointF& p) {
        return QPointF(t.m11() * xMap.transform(p.x()) + t.dx(), t.m22() * yMap.transform(p.y()) + t.dy());
    });
    raster.stroke(line, color, raster.deviceWidth(QPen(Qt::black, overlay::cycleHighlightWidth)));
}

}  // namespace

CycleHighlightItem::CycleHighlightItem()
    : QwtPlotItem(QwtText(QString())), points_(std::make_shared<const std::vector<QPointF>>()) {
    setItemAttribute(QwtPlotItem::Legend, false);
    setItemAttribute(QwtPlotItem::AutoScale, false);
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
    setLegendIconSize(legendIconSize());
    setZ(16);  // under the orbits (19, 20), over the paper's sets
}

void CycleHighlightItem::setPoints(std::vector<QPointF> points) {
    points_ = std::make_shared<const std::vector<QPointF>>(std::move(points));
    serial_ = nextSerial();
    layer_.invalidate();
    ahead_.reset();
    itemChanged();
}

int CycleHighlightItem::paintAhead(const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                                   const QRectF& canvasRect) {
    ahead_.reset();
    if (points_->size() < 2 || !isVisible() || !testRenderHint(QwtPlotItem::RenderAntialiased)) return 0;
    ahead_ = LayerAhead::start(canvasRect, RasterLayer::keyFor(xMap, yMap, canvasRect, QTransform(), serial_),
                               [points = points_, xMap, yMap,
                                color = overlay::cycleHighlightColor()](PolylineRaster& raster) {
                                   strokeBand(raster, *points, xMap, yMap, color);
                               });
    return int(points_->size());
}

void CycleHighlightItem::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                              const QRectF& canvasRect) const {
    const std::vector<QPointF>& points = *points_;
    if (points.size() < 2) return;
    if (PolylineRaster::usable(painter)) {
        const RasterLayer::Key key =
            RasterLayer::keyFor(xMap, yMap, canvasRect, painter->deviceTransform(), serial_);
        const std::shared_ptr<LayerAhead> ahead = std::move(ahead_);
        if (ahead && ahead->adoptInto(&layer_, painter, key)) {
            PolylineRaster::blit(painter, layer_);
            return;
        }
        if (layer_.blitIfValid(painter, key)) return;
        PolylineRaster raster(painter, canvasRect, &layer_);
        strokeBand(raster, points, xMap, yMap, overlay::cycleHighlightColor());
        raster.finish(key);
        return;
    }
    const QPolygonF line = bandPolyline(
        points, [&](const QPointF& p) { return QPointF(xMap.transform(p.x()), yMap.transform(p.y())); });
    if (line.size() < 2) return;
    QPen pen(overlay::cycleHighlightColor(), overlay::cycleHighlightWidth);
    pen.setCapStyle(Qt::RoundCap);
    pen.setJoinStyle(Qt::RoundJoin);
    painter->setPen(pen);
    painter->setBrush(Qt::NoBrush);
    painter->drawPolyline(line);
}

QwtGraphic CycleHighlightItem::legendIcon(int, const QSizeF& size) const {
    QwtGraphic icon;
    icon.setDefaultSize(size);
    icon.setRenderHint(QwtGraphic::RenderPensUnscaled, true);
    QPainter p(&icon);
    p.setRenderHint(QPainter::Antialiasing, true);
    QPen pen(overlay::cycleHighlightColor(), std::min(size.height(), 11.0));
    pen.setCapStyle(Qt::FlatCap);
    p.setPen(pen);
    const double y = size.height() / 2;
    p.drawLine(QPointF(0, y), QPointF(size.width(), y));
    p.setPen(QPen(style::modeColor(Mode::SlipPositive), 2.0));
    p.drawLine(QPointF(0, y), QPointF(size.width(), y));
    return icon;
}

// ---- ReferenceTrajectoryItem -----------------------------------------------------------------

ReferenceTrajectoryItem::ReferenceTrajectoryItem() : QwtPlotItem(QwtText(QString())) {
    setItemAttribute(QwtPlotItem::Legend, false);
    setItemAttribute(QwtPlotItem::AutoScale, false);
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
    setLegendIconSize(legendIconSize());
    setZ(18);  // under the current runs, over the highlight
}

void ReferenceTrajectoryItem::setTrajectory(ScenePtr keepAlive, const Trajectory* trajectory,
                                            Quantity horizontal, Quantity vertical) {
    keepAlive_ = trajectory ? std::move(keepAlive) : nullptr;
    trajectory_ = trajectory;
    horizontal_ = horizontal;
    vertical_ = vertical;
    serial_ = nextSerial();
    layer_.invalidate();
    itemChanged();
}

void ReferenceTrajectoryItem::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                                   const QRectF& canvasRect) const {
    if (!trajectory_ || trajectory_->size() < 2) return;
    const Trajectory& t = *trajectory_;
    const std::vector<double>& a = column(t, horizontal_);
    const std::vector<double>& b = column(t, vertical_);
    const std::size_t n = std::min({a.size(), b.size(), t.mode.size()});
    if (n < 2) return;
    painter->setBrush(Qt::NoBrush);
    // On a raster device: PolylineRaster's dashes (QPainter's dashed wide lines cost a stroke
    // outline per dash), the layer kept for repaints.
    std::optional<PolylineRaster> raster;
    QTransform toDevice;
    RasterLayer::Key key;
    if (PolylineRaster::usable(painter)) {
        key = RasterLayer::keyFor(xMap, yMap, canvasRect, painter->deviceTransform(), serial_);
        if (layer_.blitIfValid(painter, key)) return;
        raster.emplace(painter, canvasRect, &layer_);
        toDevice = raster->transform();
    }
    const double deviceWidth = raster ? raster->deviceWidth(QPen(Qt::black, width_)) : width_;
    const QList<qreal> dashes = overlay::referencePen(Qt::black, 1.0).dashPattern();
    const QRectF visible = canvasRect.adjusted(-20, -20, 20, 20);
    // Runs of one mode, each ending on the first sample of the next (an unbroken line); vertices
    // closer than 0.7 px to the last kept one are dropped (a converged cycle retraces itself).
    std::size_t start = 0;
    QPolygonF line;
    while (start + 1 < n) {
        const Mode m = t.mode[start];
        std::size_t end = start + 1;
        while (end + 1 < n && t.mode[end] == m) ++end;
        line.clear();
        QPointF last(1e300, 1e300);
        bool inside = false;
        for (std::size_t i = start; i <= end; ++i) {
            if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
            const QPointF q(xMap.transform(a[i]), yMap.transform(b[i]));
            if (i != end && std::abs(q.x() - last.x()) + std::abs(q.y() - last.y()) < 0.7) continue;
            inside = inside || visible.contains(q);
            line << q;
            last = q;
        }
        if (inside && line.size() >= 2) {
            if (raster) {
                QPolygonF device(line.size());
                for (int k = 0; k < line.size(); ++k) device[k] = toDevice.map(line[k]);
                raster->strokeDashed(device, overlay::referenceColor(m), deviceWidth, dashes);
            } else {
                painter->setPen(overlay::referencePen(overlay::referenceColor(m), width_));
                painter->drawPolyline(line);
            }
        }
        start = end;
    }
    if (raster) raster->finish(key);
}

QwtGraphic ReferenceTrajectoryItem::legendIcon(int, const QSizeF& size) const {
    QwtGraphic icon;
    icon.setDefaultSize(size);
    icon.setRenderHint(QwtGraphic::RenderPensUnscaled, true);
    QPainter p(&icon);
    p.setRenderHint(QPainter::Antialiasing, true);
    const double y = size.height() / 2, w = size.width() / 3;
    const Mode modes[3] = {Mode::SlipPositive, Mode::Stick, Mode::SlipNegative};
    for (int k = 0; k < 3; ++k) {
        p.setPen(overlay::referencePen(overlay::referenceColor(modes[k]), 2.5));
        p.drawLine(QPointF(k * w, y), QPointF((k + 1) * w, y));
    }
    return icon;
}

// ---- PhaseOverlay ----------------------------------------------------------------------------

PhaseOverlay::PhaseOverlay(QwtPlot* plot, Quantity horizontal, Quantity vertical)
    : horizontal_(horizontal), vertical_(vertical) {
    highlight_ = new CycleHighlightItem();
    highlight_->attach(plot);
    highlight_->setVisible(false);
    reference_ = new ReferenceTrajectoryItem();
    reference_->setPenWidth(style::trajectoryPenWidth);
    reference_->attach(plot);
    reference_->setVisible(false);
}

void PhaseOverlay::update(const ScenePtr& keepAlive, const Scene& scene) {
    const int h = stateIndex(horizontal_), v = stateIndex(vertical_);
    if (const CycleReport* c = scene.highlightedCycle(); c && h >= 0 && v >= 0) {
        const Trajectory& p = c->periodSamples;
        const std::vector<double>& a = column(p, horizontal_);
        const std::vector<double>& b = column(p, vertical_);
        std::vector<QPointF> points;
        points.reserve(a.size());
        for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) points.emplace_back(a[i], b[i]);
        highlight_->setPoints(std::move(points));
        highlight_->setTitle(QwtText(overlay::cycleLegend(*c), QwtText::PlainText));
        setItemShown(highlight_, true);
    } else {
        highlight_->setPoints({});
        setItemShown(highlight_, false);
    }
    if (scene.reference) {
        reference_->setTrajectory(keepAlive, scene.reference->main.get(), horizontal_, vertical_);
        reference_->setTitle(QwtText(overlay::referenceLegend(scene), QwtText::PlainText));
        setItemShown(reference_, true);
    } else {
        reference_->setTrajectory(nullptr, nullptr, horizontal_, vertical_);
        setItemShown(reference_, false);
    }
}

}  // namespace stickslip::ui
