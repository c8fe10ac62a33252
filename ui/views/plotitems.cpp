#include "ui/views/plotitems.h"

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

const std::vector<double>& column(const Trajectory& t, Quantity q) {
    switch (q) {
    case Quantity::T: return t.t;
    case Quantity::Y: return t.y;
    case Quantity::X: return t.x;
    case Quantity::V: return t.v;
    case Quantity::Friction: return t.friction;
    case Quantity::Control: return t.u;
    }
    return t.t;
}

int stateIndex(Quantity q) {
    switch (q) {
    case Quantity::Y: return 0;
    case Quantity::X: return 1;
    case Quantity::V: return 2;
    default: return -1;
    }
}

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

// ---- StickingBandItem ------------------------------------------------------------------------

StickingBandItem::StickingBandItem() : QwtPlotItem(QwtText(QStringLiteral("sticking band S"))) {
    setLegendIconSize(legendIconSize());
    setItemAttribute(QwtPlotItem::Legend, true);
    setItemAttribute(QwtPlotItem::AutoScale, false);
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
    setZ(5);
}

void StickingBandItem::setBand(double r, double yL, double yH) {
    r_ = r;
    yL_ = yL;
    yH_ = yH;
    itemChanged();
}

void StickingBandItem::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                            const QRectF& canvasRect) const {
    // Horizontal axis: y; vertical axis: x. Border lines y = c - r x for c = y_L, y_H.
    const double x0 = yMap.s1(), x1 = yMap.s2();
    const double pad = 0.5 * std::abs(x1 - x0);
    const double xa = std::min(x0, x1) - pad, xb = std::max(x0, x1) + pad;
    auto toPx = [&](double y, double x) { return QPointF(xMap.transform(y), yMap.transform(x)); };
    QPolygonF band;
    band << toPx(yL_ - r_ * xa, xa) << toPx(yH_ - r_ * xa, xa) << toPx(yH_ - r_ * xb, xb)
         << toPx(yL_ - r_ * xb, xb);
    const QRectF clipRect = canvasRect.adjusted(-4, -4, 4, 4);
    QwtClipper::clipPolygonF(clipRect, band, true);
    painter->setPen(Qt::NoPen);
    painter->setBrush(style::stickingBandFill());
    QwtPainter::drawPolygon(painter, band);

    QPen border(style::stickingBandBorder(), 2.0);
    painter->setPen(border);
    for (double c : {yL_, yH_}) {
        QPolygonF line;
        line << toPx(c - r_ * xa, xa) << toPx(c - r_ * xb, xb);
        QwtClipper::clipPolygonF(clipRect, line, false);
        QwtPainter::drawPolyline(painter, line);
    }
}

QwtGraphic StickingBandItem::legendIcon(int, const QSizeF& size) const {
    QwtGraphic icon;
    icon.setDefaultSize(size);
    icon.setRenderHint(QwtGraphic::RenderPensUnscaled, true);
    QPainter p(&icon);
    const QRectF r(0, 0, size.width(), size.height());
    p.fillRect(r, style::stickingBandFill());
    p.setPen(QPen(style::stickingBandBorder(), 2.0));
    p.drawLine(r.topLeft(), r.topRight());
    p.drawLine(r.bottomLeft(), r.bottomRight());
    return icon;
}

// ---- VerticalBandsItem -----------------------------------------------------------------------

VerticalBandsItem::VerticalBandsItem(const QString& title) : QwtPlotItem(QwtText(title)) {
    setLegendIconSize(legendIconSize());
    setItemAttribute(QwtPlotItem::Legend, !title.isEmpty());
    setItemAttribute(QwtPlotItem::AutoScale, false);
    setZ(4);
}

void VerticalBandsItem::setIntervals(std::vector<std::pair<double, double>> intervals) {
    intervals_ = std::move(intervals);
    itemChanged();
}

void VerticalBandsItem::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap&,
                             const QRectF& canvasRect) const {
    // The bands in device pixels: [a, b) each, at least minPixelWidth wide, within the canvas.
    std::vector<std::pair<double, double>> px;
    px.reserve(intervals_.size());
    for (const auto& [lo, hi] : intervals_) {
        double a = xMap.transform(lo), b = xMap.transform(hi);
        if (a > b) std::swap(a, b);
        if (b - a < minPixelWidth_) {
            const double c = 0.5 * (a + b);
            a = c - 0.5 * minPixelWidth_;
            b = c + 0.5 * minPixelWidth_;
        }
        if (!(b >= canvasRect.left() && a <= canvasRect.right())) continue;
        px.emplace_back(std::max(a, canvasRect.left() - 1), std::min(b, canvasRect.right() + 1));
    }
    const QRectF column(0.0, canvasRect.top() - 1, 0.0, canvasRect.height() + 2);
    const QTransform t = painter->deviceTransform();
    const bool raster = painter->paintEngine() && painter->paintEngine()->type() == QPaintEngine::Raster &&
                        t.type() <= QTransform::TxTranslate && pen_.style() == Qt::NoPen &&
                        brush_.style() == Qt::SolidPattern && !painter->testRenderHint(QPainter::Antialiasing);
    if (!raster || px.size() < 4) {
        painter->setPen(pen_);
        painter->setBrush(brush_);
        for (const auto& [a, b] : px)
            QwtPainter::drawRect(painter, QRectF(a, column.top(), b - a, column.height()));
        return;
    }
    // Many bands on a raster device: the bands are vertical, so one row of pixels says it all.
    // The row is painted as the aliased rectangles would be (a pixel is in [a, b) when its centre
    // is; overlapping bands composite twice) and stretched over the canvas height.
    const int x0 = int(std::floor(canvasRect.left() + t.dx())) - 1;
    const int width = int(std::ceil(canvasRect.right() + t.dx())) + 2 - x0;
    if (width <= 0) return;
    QImage row(width, 1, QImage::Format_ARGB32_Premultiplied);
    row.fill(0);
    auto* bits = reinterpret_cast<QRgb*>(row.bits());
    const QColor c = brush_.color();
    const double alpha = c.alphaF() * painter->opacity();
    for (const auto& [a, b] : px) {
        const int i0 = std::max(0, int(std::ceil(a + t.dx() - 0.5)) - x0);
        const int i1 = std::min(width, int(std::ceil(b + t.dx() - 0.5)) - x0);
        for (int i = i0; i < i1; ++i) {
            const QRgb d = bits[i];
            auto over = [alpha](int dst, int src) { return int(std::lround(dst * (1.0 - alpha) + src * alpha)); };
            bits[i] = qRgba(over(qRed(d), c.red()), over(qGreen(d), c.green()), over(qBlue(d), c.blue()),
                            over(qAlpha(d), 255));
        }
    }
    painter->save();
    painter->setWorldTransform((painter->worldTransform().inverted() * t).inverted());  // device pixels
    const QRect target(x0, int(std::ceil(column.top() + t.dy() - 0.5)), width,
                       int(std::ceil(column.bottom() + t.dy() - 0.5)) - int(std::ceil(column.top() + t.dy() - 0.5)));
    painter->setRenderHint(QPainter::SmoothPixmapTransform, false);
    painter->drawImage(target, row);
    painter->restore();
}

QwtGraphic VerticalBandsItem::legendIcon(int, const QSizeF& size) const {
    QwtGraphic icon;
    icon.setDefaultSize(size);
    QPainter p(&icon);
    p.fillRect(QRectF(0, 0, size.width(), size.height()), brush_);
    if (pen_.style() != Qt::NoPen) {
        p.setPen(pen_);
        p.drawRect(QRectF(0, 0, size.width(), size.height()));
    }
    return icon;
}

// ---- InfiniteLineItem ------------------------------------------------------------------------

InfiniteLineItem::InfiniteLineItem(const QString& title) : QwtPlotItem(QwtText(title)) {
    setLegendIconSize(legendIconSize());
    setItemAttribute(QwtPlotItem::Legend, !title.isEmpty());
    setItemAttribute(QwtPlotItem::AutoScale, false);
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
    setZ(8);
}

void InfiniteLineItem::setLine(QPointF point, QPointF direction) {
    point_ = point;
    direction_ = direction;
    itemChanged();
}

void InfiniteLineItem::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                            const QRectF& canvasRect) const {
    const QPointF p0(xMap.transform(point_.x()), yMap.transform(point_.y()));
    const QPointF p1(xMap.transform(point_.x() + direction_.x()),
                     yMap.transform(point_.y() + direction_.y()));
    QPointF d = p1 - p0;
    const double len = std::hypot(d.x(), d.y());
    if (!(len > 0.0) || !std::isfinite(len)) return;
    d /= len;
    const double reach = 2.0 * (canvasRect.width() + canvasRect.height()) +
                         std::hypot(p0.x() - canvasRect.center().x(),
                                    p0.y() - canvasRect.center().y());
    QPolygonF line;
    line << p0 - reach * d << p0 + reach * d;
    QwtClipper::clipPolygonF(canvasRect.adjusted(-4, -4, 4, 4), line, false);
    painter->setPen(pen_);
    QwtPainter::drawPolyline(painter, line);
}

QwtGraphic InfiniteLineItem::legendIcon(int, const QSizeF& size) const {
    QwtGraphic icon;
    icon.setDefaultSize(size);
    icon.setRenderHint(QwtGraphic::RenderPensUnscaled, true);
    QPainter p(&icon);
    p.setPen(pen_);
    p.drawLine(QPointF(0, size.height() / 2), QPointF(size.width(), size.height() / 2));
    return icon;
}

// ---- ModeRibbonItem --------------------------------------------------------------------------

std::vector<ModeRun> modeRuns(const Trajectory& t) {
    std::vector<ModeRun> runs;
    const size_t n = std::min(t.mode.size(), t.t.size());
    size_t i = 0;
    while (i < n) {
        size_t j = i + 1;
        while (j < n && t.mode[j] == t.mode[i]) ++j;
        runs.push_back({i, j, t.mode[i]});
        i = j;
    }
    return runs;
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

// ---- legends ---------------------------------------------------------------------------------

CompactLegend::CompactLegend(QWidget* parent) : QwtLegend(parent) {
    setMaxColumns(0);  // as many as fit
    if (auto* grid = contentsWidget()->layout()) {
        grid->setSpacing(2);
        grid->setContentsMargins(0, 0, 0, 0);
    }
}

QWidget* CompactLegend::createWidget(const QwtLegendData& data) const {
    QWidget* w = QwtLegend::createWidget(data);
    if (auto* label = qobject_cast<QwtLegendLabel*>(w)) {
        label->setSpacing(4);
        label->setMargin(1);
        label->setIndent(2);
    }
    return w;
}

CanvasLegendItem::CanvasLegendItem(const QFont& font, Qt::Alignment alignment) {
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
    setFont(font);
    setAlignmentInCanvas(alignment);
    setMaxColumns(1);
    setMargin(4);
    setSpacing(1);
    setItemMargin(0);
    setItemSpacing(5);
    setBorderRadius(4);
    setBorderPen(QPen(QColor(0xBB, 0xBB, 0xBB), 1.0));
    setBackgroundBrush(QColor(255, 255, 255, 215));
    setBackgroundMode(QwtPlotLegendItem::LegendBackground);
    setTextPen(QPen(QColor(0x22, 0x22, 0x22)));
    setOffsetInCanvas(Qt::Horizontal | Qt::Vertical, 8);
    setZ(95);
}

void CanvasLegendItem::updateLegend(const QwtPlotItem* item, const QList<QwtLegendData>& data) {
    ++version_;
    QwtPlotLegendItem::updateLegend(item, data);
}

void CanvasLegendItem::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                            const QRectF& canvasRect) const {
    const QPaintEngine* engine = painter->paintEngine();
    const QTransform device = painter->deviceTransform();
    if (!RasterLayer::worthCaching(painter) || !engine || engine->type() != QPaintEngine::Raster ||
        device.type() > QTransform::TxScale) {
        QwtPlotLegendItem::draw(painter, xMap, yMap, canvasRect);
        return;
    }
    if (cachedVersion_ != version_ || cachedCanvas_ != canvasRect || cachedDevice_ != device) {
        cachedVersion_ = version_;
        cachedCanvas_ = canvasRect;
        cachedDevice_ = device;
        cached_ = QImage();
        const QRect box = geometry(canvasRect);
        if (!box.isEmpty()) {
            const QRect px = device.mapRect(QRectF(box)).toAlignedRect().adjusted(-2, -2, 2, 2);
            cached_ = QImage(px.size(), QImage::Format_ARGB32_Premultiplied);
            cached_.fill(0);
            if (painter->device()) {
                cached_.setDotsPerMeterX(qRound(painter->device()->logicalDpiX() / 0.0254));
                cached_.setDotsPerMeterY(qRound(painter->device()->logicalDpiY() / 0.0254));
            }
            QPainter p(&cached_);
            p.setRenderHints(painter->renderHints());
            p.setRenderHint(QPainter::Antialiasing, true);
            p.setFont(painter->font());
            p.setTransform(device * QTransform::fromTranslate(-px.left(), -px.top()));
            QwtPlotLegendItem::draw(&p, xMap, yMap, canvasRect);
            cachedOffset_ = px.topLeft();
        }
    }
    if (cached_.isNull()) return;
    painter->save();
    painter->setWorldTransform((painter->worldTransform().inverted() * device).inverted());
    painter->drawImage(cachedOffset_, cached_);
    painter->restore();
}

// ---- AdaptiveTextBox ---------------------------------------------------------------------------

AdaptiveTextBox::AdaptiveTextBox() {
    setItemAttribute(QwtPlotItem::Legend, false);
    setItemAttribute(QwtPlotItem::AutoScale, false);
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
    setZ(90);
}

int AdaptiveTextBox::rtti() const { return RttiAdaptiveTextBox; }

void AdaptiveTextBox::setVariants(const QList<QwtText>& variants, Qt::Alignment alignment) {
    bool same = variants.size() == variants_.size() && alignment == alignment_;
    for (int i = 0; same && i < variants.size(); ++i) same = variants[i] == variants_[i];
    if (same) return;
    variants_ = variants;
    alignment_ = alignment;
    cachedVariant_ = -1;
    cached_ = QImage();
    itemChanged();
}

QRectF AdaptiveTextBox::boxFor(int variant, Qt::Alignment alignment, const QRectF& canvasRect) const {
    const QSizeF size = variants_[variant].textSize();
    const QRectF area = canvasRect.adjusted(margin_, margin_, -margin_, -margin_);
    double x = area.left(), y = area.top();
    if (alignment & Qt::AlignRight) x = area.right() - size.width();
    else if (alignment & Qt::AlignHCenter) x = area.center().x() - size.width() / 2;
    if (alignment & Qt::AlignBottom) y = area.bottom() - size.height();
    else if (alignment & Qt::AlignVCenter) y = area.center().y() - size.height() / 2;
    return QRectF(QPointF(x, y), size);
}

void AdaptiveTextBox::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                           const QRectF& canvasRect) const {
    lastVariant_ = -1;
    if (variants_.isEmpty()) return;
    int chosen = int(variants_.size()) - 1;
    QRectF box = boxFor(chosen, alignment_, canvasRect);
    const QList<Qt::Alignment> corners = QList<Qt::Alignment>{alignment_} + alternatives_;
    bool found = false;
    for (int i = 0; i < variants_.size() && !found; ++i) {
        for (Qt::Alignment corner : corners) {
            const QRectF b = boxFor(i, corner, canvasRect);
            if (b.width() > maxWidth_ * canvasRect.width() || b.height() > maxHeight_ * canvasRect.height())
                break;  // the same in every corner
            if (test_ && !test_(b, xMap, yMap)) continue;
            chosen = i;
            box = b;
            found = true;
            break;
        }
    }
    lastVariant_ = chosen;
    const QwtText& text = variants_[chosen];
    const QPaintEngine* engine = painter->paintEngine();
    const QTransform device = painter->deviceTransform();
    if (!RasterLayer::worthCaching(painter) || !engine || engine->type() != QPaintEngine::Raster ||
        device.type() > QTransform::TxScale) {
        text.draw(painter, box);
        return;
    }
    if (cachedVariant_ != chosen || cachedSize_ != box.size() || cachedDevice_ != device) {
        cachedVariant_ = chosen;
        cachedSize_ = box.size();
        cachedDevice_ = device;
        const QTransform scale(device.m11(), 0, 0, device.m22(), 0, 0);
        const QSize px = scale.mapRect(QRectF(QPointF(0, 0), box.size())).toAlignedRect().size() + QSize(2, 2);
        cached_ = QImage(px, QImage::Format_ARGB32_Premultiplied);
        cached_.fill(0);
        if (painter->device()) {
            cached_.setDotsPerMeterX(qRound(painter->device()->logicalDpiX() / 0.0254));
            cached_.setDotsPerMeterY(qRound(painter->device()->logicalDpiY() / 0.0254));
        }
        QPainter p(&cached_);
        p.setRenderHints(painter->renderHints());
        p.setRenderHint(QPainter::Antialiasing, true);
        p.setTransform(scale);
        text.draw(&p, QRectF(QPointF(0, 0), box.size()));
    }
    painter->save();
    painter->setWorldTransform((painter->worldTransform().inverted() * device).inverted());
    painter->drawImage(device.map(box.topLeft()).toPoint(), cached_);
    painter->restore();
}

// ---- factories -------------------------------------------------------------------------------

std::vector<QwtPlotCurve*> addModeLegend(QwtPlot* plot) {
    std::vector<QwtPlotCurve*> curves;
    for (Mode m : {Mode::Stick, Mode::SlipPositive, Mode::SlipNegative}) {
        auto* c = new QwtPlotCurve(style::modeLabel(m));
        c->setPen(QPen(style::modeColor(m), 3.0));
        c->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
        c->setItemAttribute(QwtPlotItem::AutoScale, false);
        c->setLegendIconSize(legendIconSize());
        c->attach(plot);
        curves.push_back(c);
    }
    return curves;
}

QwtPlotCurve* addCurve(QwtPlot* plot, const QString& title, const QPen& pen, double z) {
    auto* c = new SmoothCurve(title);
    c->setPen(pen);
    c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    c->setItemAttribute(QwtPlotItem::Legend, !title.isEmpty());
    c->setItemAttribute(QwtPlotItem::AutoScale, false);
    c->setLegendAttribute(QwtPlotCurve::LegendShowLine, pen.style() != Qt::NoPen);
    c->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    c->setLegendIconSize(legendIconSize());
    c->setZ(z);
    c->attach(plot);
    return c;
}

QwtSymbol* makeSymbol(QwtSymbol::Style s, const QColor& fill, const QColor& outline, int sizePx,
                      double outlineWidth) {
    return new QwtSymbol(s, fill.isValid() ? QBrush(fill) : QBrush(Qt::NoBrush),
                         QPen(outline, outlineWidth), QSize(sizePx, sizePx));
}

void setPoints(QwtPlotCurve* curve, const std::vector<QPointF>& points) {
    curve->setSamples(QVector<QPointF>(points.begin(), points.end()));
}

void setItemShown(QwtPlotItem* item, bool shown) {
    item->setVisible(shown);
    item->setItemAttribute(QwtPlotItem::Legend, shown && !item->title().isEmpty());
}

}  // namespace stickslip::ui
