#include "ui/views/plotitems.h"

#include "ui/style.h"

#include <qwt_clipper.h>
#include <qwt_graphic.h>
#include <qwt_painter.h>
#include <qwt_plot.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>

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

QPolygonF mapPolyline(const QwtSeriesData<QPointF>& series, const QwtScaleMap& xMap,
                      const QwtScaleMap& yMap, int from, int to, double minStepPx) {
    QPolygonF polyline;
    polyline.reserve(std::min(to - from + 1, 4096));
    QPointF last;
    for (int i = from; i <= to; ++i) {
        const QPointF s = series.sample(static_cast<size_t>(i));
        const QPointF p(xMap.transform(s.x()), yMap.transform(s.y()));
        if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
        if (polyline.isEmpty() || i == to ||
            std::abs(p.x() - last.x()) + std::abs(p.y() - last.y()) >= minStepPx) {
            polyline += p;
            last = p;
        }
    }
    return polyline;
}

void SmoothCurve::drawLines(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                            const QRectF& canvasRect, int from, int to) const {
    if (to <= from || !data()) return;
    QPolygonF polyline = mapPolyline(*data(), xMap, yMap, from, to);
    const double margin = pen().widthF() + 2.0;
    QwtClipper::clipPolygonF(canvasRect.adjusted(-margin, -margin, margin, margin), polyline, false);
    painter->setPen(pen());
    painter->setBrush(Qt::NoBrush);
    // QwtPainter splits long polylines into chunks, which restarts a dash pattern at every chunk.
    if (pen().style() == Qt::SolidLine) QwtPainter::drawPolyline(painter, polyline);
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

QRectF ModeTrajectoryItem::boundingRect() const { return dataRect(); }

void ModeTrajectoryItem::drawSeries(QPainter* painter, const QwtScaleMap& xMap,
                                    const QwtScaleMap& yMap, const QRectF& canvasRect, int from,
                                    int to) const {
    const QwtSeriesData<QPointF>* series = data();
    const int n = static_cast<int>(dataSize());
    if (!series || n < 2 || !modes_ || modes_->size() < static_cast<size_t>(n)) return;
    if (to < 0 || to >= n) to = n - 1;
    from = std::max(from, 0);
    if (to <= from) return;

    // Segments beyond the canvas are cut a little outside it, so clipping artefacts stay hidden.
    const double margin = penWidth_ + 2.0;
    const QRectF clipRect = canvasRect.adjusted(-margin, -margin, margin, margin);
    const auto& modes = *modes_;
    int runStart = from;
    while (runStart < to) {
        const Mode m = modes[runStart];
        int runEnd = runStart + 1;  // first sample of the next run (drawn with this run)
        while (runEnd < to && modes[runEnd] == m) ++runEnd;

        QPolygonF polyline = mapPolyline(*series, xMap, yMap, runStart, runEnd);
        if (polyline.size() >= 2) {
            QwtClipper::clipPolygonF(clipRect, polyline, false);
            QPen pen(style::modeColor(m), penWidth_, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
            painter->setPen(pen);
            painter->setBrush(Qt::NoBrush);
            QwtPainter::drawPolyline(painter, polyline);
        }
        runStart = runEnd;
    }
}

// ---- StickingBandItem ------------------------------------------------------------------------

StickingBandItem::StickingBandItem() : QwtPlotItem(QwtText(QStringLiteral("sticking band S"))) {
    setLegendIconSize(QSize(28, 14));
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
    setLegendIconSize(QSize(28, 14));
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
    painter->setPen(pen_);
    painter->setBrush(brush_);
    for (const auto& [lo, hi] : intervals_) {
        double a = xMap.transform(lo), b = xMap.transform(hi);
        if (a > b) std::swap(a, b);
        if (b - a < minPixelWidth_) {
            const double c = 0.5 * (a + b);
            a = c - 0.5 * minPixelWidth_;
            b = c + 0.5 * minPixelWidth_;
        }
        if (b < canvasRect.left() || a > canvasRect.right()) continue;
        a = std::max(a, canvasRect.left() - 1);
        b = std::min(b, canvasRect.right() + 1);
        QwtPainter::drawRect(painter, QRectF(a, canvasRect.top() - 1, b - a,
                                             canvasRect.height() + 2));
    }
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
    setLegendIconSize(QSize(28, 14));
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

// ---- DirectionFieldItem ----------------------------------------------------------------------

DirectionFieldItem::DirectionFieldItem(const QString& title) : QwtPlotItem(QwtText(title)) {
    setLegendIconSize(QSize(28, 14));
    setItemAttribute(QwtPlotItem::Legend, !title.isEmpty());
    setItemAttribute(QwtPlotItem::AutoScale, false);
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
    setZ(7);
}

namespace {
void drawArrow(QPainter* painter, QPointF centre, QPointF unit, double length) {
    const QPointF tail = centre - 0.5 * length * unit;
    const QPointF head = centre + 0.5 * length * unit;
    painter->drawLine(tail, head);
    const QPointF normal(-unit.y(), unit.x());
    const double h = 0.32 * length;
    QPolygonF tip;
    tip << head << head - h * unit + 0.45 * h * normal << head - h * unit - 0.45 * h * normal;
    painter->drawPolygon(tip);
}
}  // namespace

void DirectionFieldItem::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                              const QRectF& canvasRect) const {
    if (!field_) return;
    // Pixels per unit on both axes (signs included: the vertical pixel axis points down).
    const double kx = (xMap.p2() - xMap.p1()) / (xMap.s2() - xMap.s1());
    const double ky = (yMap.p2() - yMap.p1()) / (yMap.s2() - yMap.s1());
    if (!std::isfinite(kx) || !std::isfinite(ky)) return;
    const int nx = std::max(2, int(canvasRect.width() / spacing_));
    const int ny = std::max(2, int(canvasRect.height() / spacing_));
    const double dx = canvasRect.width() / nx, dy = canvasRect.height() / ny;
    const double length = 0.62 * std::min(dx, dy);
    painter->setPen(QPen(color_, 1.2));
    painter->setBrush(color_);
    for (int i = 0; i < nx; ++i) {
        for (int j = 0; j < ny; ++j) {
            const QPointF c(canvasRect.left() + (i + 0.5) * dx, canvasRect.top() + (j + 0.5) * dy);
            const double a = xMap.invTransform(c.x()), b = yMap.invTransform(c.y());
            const QPointF f = field_(a, b);
            QPointF d(f.x() * kx, f.y() * ky);
            const double n = std::hypot(d.x(), d.y());
            if (!(n > 1e-12) || !std::isfinite(n)) {
                painter->drawEllipse(c, 1.5, 1.5);
                continue;
            }
            drawArrow(painter, c, d / n, length);
        }
    }
}

QwtGraphic DirectionFieldItem::legendIcon(int, const QSizeF& size) const {
    QwtGraphic icon;
    icon.setDefaultSize(size);
    QPainter p(&icon);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(color_, 1.2));
    p.setBrush(color_);
    drawArrow(&p, QPointF(size.width() / 2, size.height() / 2), QPointF(1, 0),
              0.8 * size.width());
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

// ---- factories -------------------------------------------------------------------------------

std::vector<QwtPlotCurve*> addModeLegend(QwtPlot* plot) {
    std::vector<QwtPlotCurve*> curves;
    for (Mode m : {Mode::Stick, Mode::SlipPositive, Mode::SlipNegative}) {
        auto* c = new QwtPlotCurve(style::modeLabel(m));
        c->setPen(QPen(style::modeColor(m), 3.0));
        c->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
        c->setItemAttribute(QwtPlotItem::AutoScale, false);
        c->setLegendIconSize(QSize(28, 14));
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
    c->setLegendIconSize(QSize(28, 14));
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
