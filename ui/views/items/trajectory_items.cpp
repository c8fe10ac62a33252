#include "ui/views/items/trajectory_items.h"

#include "ui/style/style.h"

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

namespace {

// Plot coordinates to the raster's device pixels (its transform scales and translates only).
struct ToDevice {
    QwtScaleMap xMap, yMap;
    double sx, sy, dx, dy;
    ToDevice(const QwtScaleMap& x, const QwtScaleMap& y, const QTransform& t)
        : xMap(x), yMap(y), sx(t.m11()), sy(t.m22()), dx(t.dx()), dy(t.dy()) {}
    QPointF operator()(double x, double y) const {
        return QPointF(sx * xMap.transform(x) + dx, sy * yMap.transform(y) + dy);
    }
};

// A curve's samples [from, to], decimated in device pixels, stroked into `raster`.
template <class Sample>
void strokeCurve(PolylineRaster& raster, Sample&& sample, int from, int to, const QwtScaleMap& xMap,
                 const QwtScaleMap& yMap, bool columns, const QPen& pen) {
    const ToDevice toDevice(xMap, yMap, raster.transform());
    QPolygonF polyline;
    polyline.reserve(std::min(to - from + 1, 8192));
    if (columns)
        decimateColumns(sample, from, to, toDevice, decimationRadiusPx, decimationDeviationPx, &polyline);
    else
        decimatePolyline(sample, from, to, toDevice, decimationRadiusPx, decimationDeviationPx, &polyline);
    const bool dashed = pen.style() == Qt::DashLine || pen.style() == Qt::CustomDashLine;
    if (dashed) raster.strokeDashed(polyline, pen.color(), raster.deviceWidth(pen), pen.dashPattern());
    else raster.stroke(polyline, pen.color(), raster.deviceWidth(pen));
}

// Samples read in place from two arrays.
struct ArraySample {
    const double* h;
    const double* v;
    bool operator()(int i, double* x, double* y) const {
        *x = h[i];
        *y = v[i];
        return true;
    }
};

// The mode colours of the current theme, read on the GUI thread (a painting ahead runs on the pool).
struct ModeColors {
    QColor stick = style::modeColor(Mode::Stick), positive = style::modeColor(Mode::SlipPositive),
           negative = style::modeColor(Mode::SlipNegative);
    const QColor& operator()(Mode m) const {
        return m == Mode::Stick ? stick : (m == Mode::SlipPositive ? positive : negative);
    }
};

// A trajectory's runs of equal mode over samples [from, to], each decimated in device pixels
// (toDevice) and handed to draw(polyline, mode), which may change the polyline. A run is
// [runStart, runEnd], runEnd being the first sample of the next run (drawn with this run, so that
// the line is unbroken).
template <class ToDeviceFn, class Draw>
void forEachModeRun(const ArraySample& sample, const std::vector<Mode>& modes, int from, int to,
                    const ToDeviceFn& toDevice, Draw&& draw) {
    QPolygonF polyline;
    polyline.reserve(4096);
    int runStart = from;
    while (runStart < to) {
        const Mode m = modes[runStart];
        int runEnd = runStart + 1;
        while (runEnd < to && modes[runEnd] == m) ++runEnd;
        polyline.clear();
        decimatePolyline(sample, runStart, runEnd, toDevice, decimationRadiusPx, decimationDeviationPx,
                         &polyline);
        draw(polyline, m);
        runStart = runEnd;
    }
}

// The runs of equal mode stroked in their mode's colour; returns the vertices stroked.
int strokeModeRuns(PolylineRaster& raster, const ArraySample& sample, const std::vector<Mode>& modes,
                   int from, int to, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                   double penWidth, const ModeColors& colors) {
    const double width = raster.deviceWidth(QPen(Qt::black, penWidth));
    int drawn = 0;
    forEachModeRun(sample, modes, from, to, ToDevice(xMap, yMap, raster.transform()),
                   [&](const QPolygonF& polyline, Mode m) {
                       drawn += int(polyline.size());
                       raster.stroke(polyline, colors(m), width);
                   });
    return drawn;
}

}  // namespace

void SmoothCurve::dataChanged() {
    layer_.invalidate();
    ahead_.reset();
    QwtPlotCurve::dataChanged();
}

bool SmoothCurve::rastered(int points) const {
    const Qt::PenStyle style = pen().style();
    return (style == Qt::SolidLine || style == Qt::DashLine || style == Qt::CustomDashLine) &&
           points > rasterMinPoints;
}

quint64 SmoothCurve::contentKey(int from, int to) const {
    const QPen& p = pen();
    quint64 content = mix(mix(mix(mix(quint64(quintptr(data())), quint64(dataSize())), quint64(from)),
                              quint64(to)),
                          mix(quint64(p.color().rgba()), bitsOf(p.widthF())));
    for (qreal d : p.dashPattern()) content = mix(content, bitsOf(d));
    return mix(content, quint64(columns_));
}

int SmoothCurve::paintAhead(const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF& canvasRect) {
    const auto* ts = dynamic_cast<const TrajectorySeries*>(data());
    const int n = int(dataSize());
    ahead_.reset();
    if (!ts || !isVisible() || style() != QwtPlotCurve::Lines || !rastered(n) ||
        !testRenderHint(QwtPlotItem::RenderAntialiased))
        return 0;
    const int from = 0, to = n - 1;  // what QwtPlotCurve::drawSeries asks for
    const ArraySample sample{ts->horizontalValues().data(), ts->verticalValues().data()};
    const RasterLayer::Key key = RasterLayer::keyFor(xMap, yMap, canvasRect, QTransform(), contentKey(from, to));
    ahead_ = LayerAhead::start(canvasRect, key,
                               [keep = ts->keepAlive(), sample, from, to, xMap, yMap, columns = columns_,
                                p = pen()](PolylineRaster& raster) {
                                   strokeCurve(raster, sample, from, to, xMap, yMap, columns, p);
                               });
    return n;
}

void SmoothCurve::drawLines(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                            const QRectF& canvasRect, int from, int to) const {
    if (to <= from || !data()) return;
    const QPen& p = pen();
    if (rastered(to - from + 1) && PolylineRaster::usable(painter)) {
        const RasterLayer::Key key =
            RasterLayer::keyFor(xMap, yMap, canvasRect, painter->deviceTransform(), contentKey(from, to));
        const std::shared_ptr<LayerAhead> ahead = std::move(ahead_);
        if (ahead && ahead->adoptInto(&layer_, painter, key)) {
            PolylineRaster::blit(painter, layer_);
            return;
        }
        if (layer_.blitIfValid(painter, key)) return;
        PolylineRaster raster(painter, canvasRect, &layer_);
        if (const auto* ts = dynamic_cast<const TrajectorySeries*>(data())) {
            // A trajectory's arrays, read in place.
            strokeCurve(raster, ArraySample{ts->horizontalValues().data(), ts->verticalValues().data()},
                        from, to, xMap, yMap, columns_, p);
        } else {
            strokeCurve(raster,
                        [this](int i, double* x, double* y) {
                            const QPointF s = data()->sample(static_cast<size_t>(i));
                            *x = s.x();
                            *y = s.y();
                            return true;
                        },
                        from, to, xMap, yMap, columns_, p);
        }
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
    ahead_.reset();
    QwtPlotSeriesItem::dataChanged();
}

QRectF ModeTrajectoryItem::boundingRect() const { return dataRect(); }

quint64 ModeTrajectoryItem::contentKey(int from, int to) const {
    return mix(mix(mix(quint64(quintptr(data())), quint64(dataSize())), mix(quint64(from), quint64(to))),
               bitsOf(penWidth_));
}

int ModeTrajectoryItem::paintAhead(const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                                   const QRectF& canvasRect) {
    const auto* series = dynamic_cast<const TrajectorySeries*>(data());
    const int n = static_cast<int>(dataSize());
    ahead_.reset();
    if (!series || n < 2 || !modes_ || modes_->size() < static_cast<size_t>(n) || !isVisible() ||
        !testRenderHint(QwtPlotItem::RenderAntialiased))
        return 0;
    const int from = 0, to = n - 1;  // what QwtPlotSeriesItem::draw asks for
    const ArraySample sample{series->horizontalValues().data(), series->verticalValues().data()};
    ahead_ = LayerAhead::start(
        canvasRect, RasterLayer::keyFor(xMap, yMap, canvasRect, QTransform(), contentKey(from, to)),
        [keep = series->keepAlive(), sample, modes = modes_, from, to, xMap, yMap,
         width = penWidth_, colors = ModeColors()](PolylineRaster& raster) {
            strokeModeRuns(raster, sample, *modes, from, to, xMap, yMap, width, colors);
        });
    return n;
}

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

    const ArraySample sample{series->horizontalValues().data(), series->verticalValues().data()};
    if (PolylineRaster::usable(painter)) {
        const RasterLayer::Key key =
            RasterLayer::keyFor(xMap, yMap, canvasRect, painter->deviceTransform(), contentKey(from, to));
        const std::shared_ptr<LayerAhead> ahead = std::move(ahead_);
        if (ahead && ahead->adoptInto(&layer_, painter, key)) {
            PolylineRaster::blit(painter, layer_);
            lastDrawn_ = -1;
            return;
        }
        if (layer_.blitIfValid(painter, key)) {
            lastDrawn_ = -1;
            return;
        }
        PolylineRaster raster(painter, canvasRect, &layer_);
        lastDrawn_ = strokeModeRuns(raster, sample, *modes_, from, to, xMap, yMap, penWidth_, ModeColors());
        raster.finish(key);
        return;
    }

    // Vector devices (SVG, PDF): QPainter's own stroking of the decimated runs. Segments beyond
    // the canvas are cut a little outside it, so clipping artefacts stay hidden.
    const double margin = penWidth_ + 2.0;
    const QRectF clipRect = canvasRect.adjusted(-margin, -margin, margin, margin);
    auto toDevice = [&](double x, double y) { return QPointF(xMap.transform(x), yMap.transform(y)); };
    painter->setBrush(Qt::NoBrush);
    forEachModeRun(sample, *modes_, from, to, toDevice, [&](QPolygonF& polyline, Mode m) {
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
