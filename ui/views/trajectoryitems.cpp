#include "ui/views/trajectoryitems.h"

#include "ui/style.h"

#include <qwt_clipper.h>
#include <qwt_graphic.h>
#include <qwt_legend_label.h>
#include <qwt_painter.h>
#include <qwt_plot.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <QPaintEngine>
#include <QLayout>
#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>
#include <cstring>


namespace stickslip::ui {

// ---- TrajectorySeries ------------------------------------------------------------------------

TrajectorySeries::TrajectorySeries(ScenePtr keepAlive, const Trajectory* trajectory,
                                   Quantity horizontal, Quantity vertical)
    : keepAlive_(std::move(keepAlive)),
      trajectory_(trajectory),
      a_(&column(*trajectory, horizontal)),
      b_(&column(*trajectory, vertical)) {}

size_t TrajectorySeries::size() const { return std::min(a_->size(), b_->size()); }

QPointF TrajectorySeries::sample(size_t i) const { return QPointF((*a_)[i], (*b_)[i]); }

QRectF TrajectorySeries::boundingRect() const {
    if (cachedBoundingRect.width() < 0.0) cachedBoundingRect = qwtBoundingRect(*this);
    return cachedBoundingRect;
}

// ---- polylines --------------------------------------------------------------------------------

namespace {

// Everything of two scale maps that decides where a sample lands.
void mapKey(const QwtScaleMap& xMap, const QwtScaleMap& yMap, double out[8]) {
    out[0] = xMap.s1(), out[1] = xMap.s2(), out[2] = xMap.p1(), out[3] = xMap.p2();
    out[4] = yMap.s1(), out[5] = yMap.s2(), out[6] = yMap.p1(), out[7] = yMap.p2();
}

quint64 mix(quint64 h, quint64 v) {
    h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    return h;
}

quint64 bitsOf(double d) {
    quint64 u;
    std::memcpy(&u, &d, sizeof u);
    return u;
}

}  // namespace

QPolygonF mapPolyline(const QwtSeriesData<QPointF>& series, const QwtScaleMap& xMap,
                      const QwtScaleMap& yMap, int from, int to, bool columns) {
    QPolygonF polyline;
    polyline.reserve(std::min(to - from + 1, 4096));
    auto sample = [&series](int i, double* x, double* y) {
        const QPointF s = series.sample(static_cast<size_t>(i));
        *x = s.x();
        *y = s.y();
        return true;
    };
    auto toDevice = [&](double x, double y) { return QPointF(xMap.transform(x), yMap.transform(y)); };
    if (columns)
        decimateColumns(sample, from, to, toDevice, decimationRadiusPx, decimationDeviationPx, &polyline);
    else
        decimatePolyline(sample, from, to, toDevice, decimationRadiusPx, decimationDeviationPx, &polyline);
    return polyline;
}

void SmoothCurve::dataChanged() {
    layer_.invalidate();
    QwtPlotCurve::dataChanged();
}

void SmoothCurve::drawLines(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                            const QRectF& canvasRect, int from, int to) const {
    if (to <= from || !data()) return;
    const QPen& p = pen();
    const bool dashed = p.style() == Qt::DashLine || p.style() == Qt::CustomDashLine;
    if ((p.style() == Qt::SolidLine || dashed) && to - from + 1 > rasterMinPoints &&
        PolylineRaster::usable(painter)) {
        RasterLayer::Key key;
        mapKey(xMap, yMap, key.maps);
        key.canvas = canvasRect;
        key.device = painter->deviceTransform();
        key.content = mix(mix(mix(mix(quint64(quintptr(data())), quint64(dataSize())), quint64(from)),
                              quint64(to)),
                          mix(quint64(p.color().rgba()), bitsOf(p.widthF())));
        for (qreal d : p.dashPattern()) key.content = mix(key.content, bitsOf(d));
        key.content = mix(key.content, quint64(columns_));
        if (layer_.blitIfValid(painter, key)) return;
        PolylineRaster raster(painter, canvasRect, &layer_);
        const QTransform& t = raster.transform();  // scale and translation only (usable())
        const double sx = t.m11(), sy = t.m22(), dx = t.dx(), dy = t.dy();
        auto toDevice = [&](double x, double y) {
            return QPointF(sx * xMap.transform(x) + dx, sy * yMap.transform(y) + dy);
        };
        QPolygonF polyline;
        polyline.reserve(std::min(to - from + 1, 8192));
        auto decimate = [&](auto&& sample) {
            if (columns_)
                decimateColumns(sample, from, to, toDevice, decimationRadiusPx, decimationDeviationPx,
                                &polyline);
            else
                decimatePolyline(sample, from, to, toDevice, decimationRadiusPx, decimationDeviationPx,
                                 &polyline);
        };
        if (const auto* ts = dynamic_cast<const TrajectorySeries*>(data())) {
            // A trajectory's arrays, read in place.
            const double* h = ts->horizontalValues().data();
            const double* v = ts->verticalValues().data();
            decimate([h, v](int i, double* x, double* y) {
                *x = h[i];
                *y = v[i];
                return true;
            });
        } else {
            decimate([this](int i, double* x, double* y) {
                const QPointF s = data()->sample(static_cast<size_t>(i));
                *x = s.x();
                *y = s.y();
                return true;
            });
        }
        if (dashed) raster.strokeDashed(polyline, p.color(), raster.deviceWidth(p), p.dashPattern());
        else raster.stroke(polyline, p.color(), raster.deviceWidth(p));
        raster.finish(key);
        return;
    }
    QPolygonF polyline = mapPolyline(*data(), xMap, yMap, from, to, columns_);
    const double margin = p.widthF() + 2.0;
    QwtClipper::clipPolygonF(canvasRect.adjusted(-margin, -margin, margin, margin), polyline, false);
    painter->setPen(p);
    painter->setBrush(Qt::NoBrush);
    // QwtPainter splits long polylines into chunks, which restarts a dash pattern at every chunk.
    if (p.style() == Qt::SolidLine) QwtPainter::drawPolyline(painter, polyline);
    else painter->drawPolyline(polyline);
}

// ---- ModeTrajectoryItem ----------------------------------------------------------------------

ModeTrajectoryItem::ModeTrajectoryItem(const QString& title) : QwtPlotSeriesItem(title) {
    setItemAttribute(QwtPlotItem::Legend, false);
    setItemAttribute(QwtPlotItem::AutoScale, true);
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
    setZ(20);
}

void ModeTrajectoryItem::setTrajectory(ScenePtr keepAlive, const Trajectory* trajectory,
                                       Quantity horizontal, Quantity vertical) {
    modes_ = &trajectory->mode;
    setData(new TrajectorySeries(std::move(keepAlive), trajectory, horizontal, vertical));
}

void ModeTrajectoryItem::dataChanged() {
    layer_.invalidate();
    QwtPlotSeriesItem::dataChanged();
}

QRectF ModeTrajectoryItem::boundingRect() const { return dataRect(); }

void ModeTrajectoryItem::drawSeries(QPainter* painter, const QwtScaleMap& xMap,
                                    const QwtScaleMap& yMap, const QRectF& canvasRect, int from,
                                    int to) const {
    const auto* series = dynamic_cast<const TrajectorySeries*>(data());
    const int n = static_cast<int>(dataSize());
    lastDrawn_ = 0;
    if (!series || n < 2 || !modes_ || modes_->size() < static_cast<size_t>(n)) return;
    if (to < 0 || to >= n) to = n - 1;
    from = std::max(from, 0);
    if (to <= from) return;

    const double* h = series->horizontalValues().data();
    const double* v = series->verticalValues().data();
    auto sample = [h, v](int i, double* x, double* y) {
        *x = h[i];
        *y = v[i];
        return true;
    };
    const auto& modes = *modes_;
    // Runs of one mode: [runStart, runEnd], runEnd being the first sample of the next run (drawn
    // with this run, so that the line is unbroken).
    auto forEachRun = [&](auto&& draw) {
        int runStart = from;
        while (runStart < to) {
            const Mode m = modes[runStart];
            int runEnd = runStart + 1;
            while (runEnd < to && modes[runEnd] == m) ++runEnd;
            draw(runStart, runEnd, m);
            runStart = runEnd;
        }
    };

    QPolygonF polyline;
    polyline.reserve(4096);
    if (PolylineRaster::usable(painter)) {
        RasterLayer::Key key;
        mapKey(xMap, yMap, key.maps);
        key.canvas = canvasRect;
        key.device = painter->deviceTransform();
        key.content = mix(mix(mix(quint64(quintptr(series)), quint64(n)), mix(quint64(from), quint64(to))),
                          bitsOf(penWidth_));
        if (layer_.blitIfValid(painter, key)) {
            lastDrawn_ = -1;
            return;
        }
        PolylineRaster raster(painter, canvasRect, &layer_);
        const QTransform& t = raster.transform();  // scale and translation only (usable())
        const double sx = t.m11(), sy = t.m22(), dx = t.dx(), dy = t.dy();
        auto toDevice = [&](double x, double y) {
            return QPointF(sx * xMap.transform(x) + dx, sy * yMap.transform(y) + dy);
        };
        QPen pen(Qt::black, penWidth_);
        const double width = raster.deviceWidth(pen);
        forEachRun([&](int a, int b, Mode m) {
            polyline.clear();
            decimatePolyline(sample, a, b, toDevice, decimationRadiusPx, decimationDeviationPx, &polyline);
            lastDrawn_ += int(polyline.size());
            raster.stroke(polyline, style::modeColor(m), width);
        });
        raster.finish(key);
        return;
    }

    // Vector devices (SVG, PDF): QPainter's own stroking of the decimated runs. Segments beyond
    // the canvas are cut a little outside it, so clipping artefacts stay hidden.
    const double margin = penWidth_ + 2.0;
    const QRectF clipRect = canvasRect.adjusted(-margin, -margin, margin, margin);
    auto toDevice = [&](double x, double y) { return QPointF(xMap.transform(x), yMap.transform(y)); };
    painter->setBrush(Qt::NoBrush);
    forEachRun([&](int a, int b, Mode m) {
        polyline.clear();
        decimatePolyline(sample, a, b, toDevice, decimationRadiusPx, decimationDeviationPx, &polyline);
        if (polyline.size() < 2) return;
        QwtClipper::clipPolygonF(clipRect, polyline, false);
        lastDrawn_ += int(polyline.size());
        painter->setPen(QPen(style::modeColor(m), penWidth_, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        QwtPainter::drawPolyline(painter, polyline);
    });
}


ModeRibbonItem::ModeRibbonItem() : QwtPlotItem(QwtText(QStringLiteral("mode"))) {
    setItemAttribute(QwtPlotItem::Legend, false);
    setItemAttribute(QwtPlotItem::AutoScale, false);
    setZ(6);
}

void ModeRibbonItem::setTrajectory(ScenePtr keepAlive, const Trajectory* trajectory) {
    keepAlive_ = std::move(keepAlive);
    trajectory_ = trajectory;
    itemChanged();
}

void ModeRibbonItem::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap&,
                          const QRectF& canvasRect) const {
    if (!trajectory_ || trajectory_->size() < 2) return;
    const Trajectory& t = *trajectory_;
    const double top = canvasRect.bottom() - height_;
    painter->setPen(Qt::NoPen);
    for (const ModeRun& run : modeRuns(t)) {
        const double t0 = t.t[run.begin];
        const double t1 = t.t[std::min(run.end, t.size() - 1)];
        double a = xMap.transform(t0), b = xMap.transform(t1);
        if (b < canvasRect.left() || a > canvasRect.right()) continue;
        a = std::max(a, canvasRect.left());
        b = std::min(b, canvasRect.right());
        painter->setBrush(style::modeColor(run.mode));
        // At least a pixel, so short runs do not vanish.
        QwtPainter::drawRect(painter, QRectF(a, top, std::max(b - a, 1.0), height_));
    }
}

}  // namespace stickslip::ui
