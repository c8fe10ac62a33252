#include "ui/views/mechanismview.h"

#include "ui/style.h"
#include "ui/views/plotview.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

namespace {

// Lengths in pixels at 96 dpi (scaled by dpi / 96).
constexpr double margin = 16.0;
constexpr double blockWidth = 130.0;
constexpr double blockHeight = 95.0;
constexpr double arrowWidth = 5.0;
constexpr double headLength = 16.0;
const QColor ink(0x20, 0x20, 0x20);
const QColor subtle(0x55, 0x55, 0x55);
const QColor ground(0xE6, 0xE1, 0xD8);

// A 1-2-5 step giving about `target` ticks over `span`.
double niceStep(double span, int target) {
    const double raw = span / std::max(1, target);
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10.0 * p;
}

void drawArrow(QPainter* p, const QLineF& line, const QColor& color, double u) {
    if (line.length() < 0.5) {
        p->setPen(Qt::NoPen);
        p->setBrush(color);
        p->drawEllipse(line.p1(), 3 * u, 3 * u);
        return;
    }
    const double head = std::min(headLength * u, line.length());
    const QPointF dir = (line.p2() - line.p1()) / line.length();
    const QPointF normal(-dir.y(), dir.x());
    const QPointF base = line.p2() - dir * head;
    p->setPen(QPen(color, arrowWidth * u, Qt::SolidLine, Qt::FlatCap));
    p->drawLine(line.p1(), base);
    p->setPen(Qt::NoPen);
    p->setBrush(color);
    p->drawPolygon(QPolygonF{line.p2(), base + normal * head * 0.55, base - normal * head * 0.55});
}

}  // namespace

MechanismView::MechanismView(QWidget* parent) : PaintedView(parent) {
    setToolTip(tr("The block of the paper's Fig. 1 at the playback time: displacement x to scale, "
                  "control force u and friction on the block (\u2212F_d, eq. 3) to one force scale, "
                  "\u00b1F_s the static limit (eq. 4)."));
}

MechanismView::Figure MechanismView::figure(const QRectF& target, double dpi) const {
    Figure f;
    const double u = dpi / 96.0;
    const QFontMetricsF title(font(style::titlePointSize, dpi, true));
    const QFontMetricsF label(font(style::axisLabelPointSize, dpi));
    const double top = target.top() + margin * u + title.height() * 2.2;
    const double bottom = target.bottom() - margin * u - label.height() * 3.6;
    f.drawing = QRectF(target.left() + margin * u, top, target.width() - 2 * margin * u, bottom - top);
    const std::optional<PlaybackSample> s = currentSample();
    if (!s || f.drawing.width() < 40 || f.drawing.height() < 40) return f;
    f.valid = true;
    f.sample = *s;
    const Scene& sc = *scene();
    const Trajectory& tr = *sc.main;

    // Scales fixed per scene: the largest displacement and force of the run.
    double xMax = 0.0, fMax = sc.parameters.Fs;
    for (std::size_t i = 0; i < tr.size(); ++i) {
        if (std::isfinite(tr.x[i])) xMax = std::max(xMax, std::abs(tr.x[i]));
        if (std::isfinite(tr.u[i])) fMax = std::max(fMax, std::abs(tr.u[i]));
        if (std::isfinite(tr.friction[i])) fMax = std::max(fMax, std::abs(tr.friction[i]));
    }
    if (!(xMax > 0.0)) xMax = 0.1;
    const double bw = std::min(blockWidth * u, f.drawing.width() * 0.16);
    const double bh = std::min(blockHeight * u, f.drawing.height() * 0.45);
    f.targetX = f.drawing.center().x();
    // The block's centre stays within the middle half of the width and the longest arrow
    // reaches a quarter of the width, so that every arrow stays in the picture.
    f.metrePx = f.drawing.width() * 0.25 / (xMax * 1.02);
    f.newtonPx = f.drawing.width() * 0.24 / fMax;
    // The picture (target label, dimension line, block, ground, ruler) centred in the height.
    const double content = label.height() * 4.4 + bh + 22 * u;
    f.surfaceY = std::min(f.drawing.center().y() + content / 2 - 22 * u - label.height() * 1.2,
                          f.drawing.bottom() - 22 * u - label.height() * 1.2);
    f.surfaceY = std::max(f.surfaceY, f.drawing.top() + bh + label.height() * 3.0);

    const double cx = f.targetX + s->z[1] * f.metrePx;
    f.block = QRectF(cx - bw / 2, f.surfaceY - bh, bw, bh);
    f.stuck = s->mode == Mode::Stick;
    const double cy = f.block.center().y();
    // The control force acts on the block's centre; the friction on the block is -F_d (m v' = u - F_d,
    // eq. 2), along the contact just above the surface.
    f.controlArrow = QLineF(cx, cy - bh * 0.05, cx + s->u * f.newtonPx, cy - bh * 0.05);
    const double fy = f.surfaceY - 5 * u;
    f.frictionArrow = QLineF(cx, fy, cx - s->friction * f.newtonPx, fy);
    f.staticLimitPx = sc.parameters.Fs * f.newtonPx;
    return f;
}

void MechanismView::paint(QPainter* painter, const QRectF& target, double dpi) const {
    if (!(dpi > 0)) dpi = 96.0;
    const double u = dpi / 96.0;
    const QFont titleFont = font(style::titlePointSize, dpi, true);
    const QFont labelFont = font(style::axisLabelPointSize, dpi);
    const QFont boldLabel = font(style::axisLabelPointSize, dpi, true);
    const QFont smallFont = font(style::legendPointSize, dpi);
    painter->save();
    painter->setClipRect(target);
    painter->fillRect(target, Qt::white);
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setRenderHint(QPainter::TextAntialiasing, true);

    const Figure f = figure(target, dpi);
    const QFontMetricsF ft(titleFont, painter->device()), fl(labelFont, painter->device());
    painter->setPen(ink);
    painter->setFont(titleFont);
    const QRectF titleRect(target.left(), target.top() + margin * u, target.width(), ft.height());
    painter->drawText(titleRect, Qt::AlignHCenter | Qt::AlignVCenter, viewTitle());
    if (!f.valid) {
        painter->setFont(labelFont);
        painter->setPen(subtle);
        painter->drawText(target, Qt::AlignCenter, tr("No trajectory to show yet"));
        painter->restore();
        return;
    }
    const PlaybackSample& s = f.sample;
    const Parameters& p = scene()->parameters;
    const QColor modeColor = style::modeColor(s.mode);

    // Status line: time and mode.
    const QString state = f.stuck ? tr("stuck") : s.mode == Mode::SlipPositive ? tr("slipping \u2192 (v > 0)")
                                                                                : tr("slipping \u2190 (v < 0)");
    painter->setFont(boldLabel);
    painter->setPen(style::legibleOn(Qt::white, modeColor));
    painter->drawText(QRectF(target.left(), titleRect.bottom() + 2 * u, target.width(), fl.height()),
                      Qt::AlignHCenter | Qt::AlignVCenter,
                      QStringLiteral("t = %1 s  \u00b7  %2  \u00b7  x = %3 m, v = %4 m/s")
                          .arg(QString::number(s.t, 'f', 2), state, PlotView::num(s.z[1]), PlotView::num(s.z[2])));

    // The surface, hatched below, and a ruler in metres along it.
    const QRectF& d = f.drawing;
    const double groundDepth = std::min(22.0 * u, d.bottom() - f.surfaceY);
    painter->fillRect(QRectF(d.left(), f.surfaceY, d.width(), groundDepth), ground);
    painter->setPen(QPen(ink, 2.0 * u));
    painter->drawLine(QPointF(d.left(), f.surfaceY), QPointF(d.right(), f.surfaceY));
    const double halfSpan = (d.width() * 0.5) / f.metrePx;
    const double step = niceStep(2 * halfSpan, 8);
    painter->setFont(smallFont);
    const QFontMetricsF fs(smallFont, painter->device());
    const double unitWidth = fs.horizontalAdvance(QStringLiteral("x (m)")) + 30 * u;
    for (double xm = -std::floor(halfSpan / step) * step; xm <= halfSpan + 1e-12; xm += step) {
        const double px = f.targetX + xm * f.metrePx;
        if (px > d.right() - unitWidth) break;  // the unit's place
        if (px < d.left() + 18 * u) continue;  // a label would be cut by the edge
        painter->setPen(QPen(ink, 1.0 * u));
        painter->drawLine(QPointF(px, f.surfaceY), QPointF(px, f.surfaceY + 6 * u));
        const QString text = std::abs(xm) < 1e-9 * step ? QStringLiteral("0") : PlotView::num(xm);
        painter->drawText(QRectF(px - 40 * u, f.surfaceY + groundDepth + 1 * u, 80 * u, fs.height()),
                          Qt::AlignHCenter | Qt::AlignTop, text);
    }
    painter->drawText(QRectF(d.right() - 80 * u, f.surfaceY + groundDepth + 1 * u, 80 * u, fs.height()),
                      Qt::AlignRight | Qt::AlignTop, QStringLiteral("x (m)"));

    // The target x_d = 0.
    painter->setPen(QPen(ink, 1.5 * u, Qt::DashLine));
    const double targetTop = std::max(d.top(), f.block.top() - fl.height() * 3.2);
    painter->drawLine(QPointF(f.targetX, targetTop + fl.height() * 1.1), QPointF(f.targetX, f.surfaceY));
    painter->setFont(labelFont);
    painter->setPen(ink);
    painter->drawText(QRectF(f.targetX - 120 * u, targetTop, 240 * u, fl.height()), Qt::AlignCenter,
                      tr("target x_d = 0"));

    // The displacement to scale: a dimension line from the target to the block's centre.
    const double dimY = f.block.top() - fl.height() * 0.9;
    const double cx = f.block.center().x();
    if (std::abs(cx - f.targetX) > 2 * u) {
        painter->setPen(QPen(subtle, 1.2 * u));
        painter->drawLine(QPointF(f.targetX, dimY), QPointF(cx, dimY));
        painter->drawLine(QPointF(cx, dimY - 5 * u), QPointF(cx, f.block.top()));
    }
    painter->setPen(ink);
    const double labelCentre = (f.targetX + cx) / 2;
    painter->drawText(QRectF(labelCentre - 100 * u, dimY - fl.height() * 1.05, 200 * u, fl.height()),
                      Qt::AlignCenter, QStringLiteral("x = %1 m").arg(PlotView::num(s.z[1])));

    // The static limit ±F_s: where the friction arrow stops while stuck.
    const double fy = f.frictionArrow.p1().y();
    painter->setPen(QPen(style::staticLevel(), 2.0 * u, Qt::DashLine));
    for (int side : {-1, 1}) {
        const double lx = cx + side * f.staticLimitPx;
        painter->drawLine(QPointF(lx, fy - 14 * u), QPointF(lx, fy + 10 * u));
    }
    painter->setFont(smallFont);
    painter->setPen(style::legibleOn(Qt::white, style::staticLevel()));
    for (int side : {-1, 1}) {
        const double lx = cx + side * f.staticLimitPx;
        painter->drawText(QRectF(lx - 40 * u, fy - 14 * u - fs.height(), 80 * u, fs.height()), Qt::AlignCenter,
                          side < 0 ? QStringLiteral("\u2212F_s") : QStringLiteral("+F_s"));
    }

    // The block, in its mode's colour.
    painter->setPen(QPen(ink, 1.5 * u));
    painter->setBrush(style::mix(Qt::white, modeColor, 0.75));
    painter->drawRect(f.block);
    painter->setFont(boldLabel);
    painter->setPen(style::readableOn(style::mix(Qt::white, modeColor, 0.75), Qt::black));
    painter->drawText(f.block.adjusted(0, 3 * u, 0, 0), Qt::AlignHCenter | Qt::AlignTop,
                      f.stuck ? tr("STUCK") : tr("SLIP"));

    drawArrow(painter, f.controlArrow, style::controlForce(), u);
    drawArrow(painter, f.frictionArrow, style::frictionForce(), u);

    // The legend, one row each: the values behind the arrows and the limit.
    painter->setFont(labelFont);
    const double x0 = target.left() + margin * u;
    const double rowH = fl.height() * 1.1;
    double ly = target.bottom() - margin * u - 3 * rowH;
    auto row = [&](const QPen& pen, bool vertical, const QString& text) {
        painter->setPen(pen);
        if (vertical) painter->drawLine(QPointF(x0 + 13 * u, ly + 2 * u), QPointF(x0 + 13 * u, ly + rowH - 2 * u));
        else painter->drawLine(QPointF(x0, ly + rowH / 2), QPointF(x0 + 26 * u, ly + rowH / 2));
        painter->setPen(ink);
        painter->drawText(QRectF(x0 + 34 * u, ly, target.width() - 50 * u, rowH), Qt::AlignLeft | Qt::AlignVCenter,
                          text);
        ly += rowH;
    };
    row(QPen(style::controlForce(), arrowWidth * u), false, tr("control force u = %1 N").arg(PlotView::num(s.u)));
    row(QPen(style::frictionForce(), arrowWidth * u), false,
        tr("friction on the block \u2212F_d  (F_d = %1 N)").arg(PlotView::num(s.friction)));
    row(QPen(style::staticLevel(), 2.0 * u, Qt::DashLine), true,
        tr("static limit F_s = %1 N: |F_d| \u2264 F_s while stuck").arg(PlotView::num(p.Fs)));
    painter->restore();
}

}  // namespace stickslip::ui
