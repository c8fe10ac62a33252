#include "ui/views/items/band_line_items.h"

#include "ui/style/style.h"

#include <qwt_clipper.h>
#include <qwt_graphic.h>
#include <qwt_legend_label.h>
#include <qwt_painter.h>
#include <qwt_plot.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>
#include <qwt_interval.h>

#include <QPaintEngine>
#include <QLayout>
#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>
#include <cstring>


namespace stickslip::ui {

namespace {
// A clipped straight line: one segment goes through QPainter::drawLine, which strokes a wide
// antialiased line about ten times faster than a two-point polyline (no join to build).
void drawStraight(QPainter* painter, const QPolygonF& line) {
    if (line.size() == 2) painter->drawLine(line[0], line[1]);
    else if (line.size() > 2) QwtPainter::drawPolyline(painter, line);
}
}  // namespace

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
    // The fill without antialiasing (a sixth of the time): its slanted edges lie under the
    // border lines drawn next, its other edges outside the canvas.
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing, false);
    painter->setPen(Qt::NoPen);
    painter->setBrush(style::stickingBandFill());
    QwtPainter::drawPolygon(painter, band);
    painter->restore();

    QPen border(style::stickingBandBorder(), 2.0);
    painter->setPen(border);
    for (double c : {yL_, yH_}) {
        QPolygonF line;
        line << toPx(c - r_ * xa, xa) << toPx(c - r_ * xb, xb);
        QwtClipper::clipPolygonF(clipRect, line, false);
        drawStraight(painter, line);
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

// ---- BandZoneItem ----------------------------------------------------------------------------

BandZoneItem::BandZoneItem(const QString& title) {
    setTitle(QwtText(title));
    setLegendIconSize(legendIconSize());
    setItemAttribute(QwtPlotItem::Legend, !title.isEmpty());
    setOrientation(Qt::Vertical);
    setZ(4);
}

void BandZoneItem::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                        const QRectF& canvasRect) const {
    const QwtInterval band = interval();
    const QwtScaleMap& map = orientation() == Qt::Vertical ? xMap : yMap;
    const double a = map.transform(band.minValue()), b = map.transform(band.maxValue());
    if (!band.isValid() || std::abs(b - a) >= minPixelWidth_) {
        QwtPlotZoneItem::draw(painter, xMap, yMap, canvasRect);
        return;
    }
    // Narrower than minPixelWidth: the same zone, widened about its centre.
    const double c = 0.5 * (a + b), half = 0.5 * minPixelWidth_;
    QwtPlotZoneItem wide;
    wide.setOrientation(orientation());
    wide.setBrush(brush());
    wide.setPen(pen());
    wide.setInterval(map.invTransform(c - half), map.invTransform(c + half));
    wide.draw(painter, xMap, yMap, canvasRect);
}

QwtGraphic BandZoneItem::legendIcon(int, const QSizeF& size) const {
    QwtGraphic icon;
    icon.setDefaultSize(size);
    QPainter p(&icon);
    p.fillRect(QRectF(0, 0, size.width(), size.height()), brush());
    if (pen().style() != Qt::NoPen) {
        p.setPen(pen());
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
    drawStraight(painter, line);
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

}  // namespace stickslip::ui
