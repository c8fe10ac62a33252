#include "ui/views/painted/mechanism_view.h"

#include "ui/style/style.h"
#include "ui/views/frame/plot_view.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

namespace {

// Lengths in pixels at 96 dpi (scaled by dpi / 96).
constexpr double margin = 16.0;
constexpr double arrowWidth = 5.0;
constexpr double headLength = 16.0;
constexpr double gaugeBarWidth = 7.0;  // the force gauge's bars
QColor ink() { return style::ink(); }
QColor subtle() { return style::subtleInk(); }
QColor ground() { return style::ground(); }

// A 1-2-5 step giving about `target` ticks over `span`.
double niceStep(double span, int target) {
    const double raw = span / std::max(1, target);
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10.0 * p;
}

void drawArrow(QPainter* p, const QLineF& line, const QColor& color, double u, double width) {
    if (line.length() < 0.5) {
        p->setPen(Qt::NoPen);
        p->setBrush(color);
        p->drawEllipse(line.p1(), 0.6 * width, 0.6 * width);
        return;
    }
    const double head = std::min(std::max(headLength * u, width * 3.2), line.length());
    const QPointF dir = (line.p2() - line.p1()) / line.length();
    const QPointF normal(-dir.y(), dir.x());
    const QPointF base = line.p2() - dir * head;
    p->setPen(QPen(color, width, Qt::SolidLine, Qt::FlatCap));
    p->drawLine(line.p1(), base);
    p->setPen(Qt::NoPen);
    p->setBrush(color);
    p->drawPolygon(QPolygonF{line.p2(), base + normal * head * 0.55, base - normal * head * 0.55});
}

// A large view draws the whole figure larger, text and lines with it: the picture of a view 430
// pixels high at 96 dpi (660 wide, so that the legend's rows and the status line fit), up to 2.4
// times. On a projector's full screen it fills the view instead of sitting small in its middle.
double fillScale(const QRectF& target, double dpi) {
    const double u = dpi / 96.0;
    return std::clamp(std::min(target.height() / (430.0 * u), target.width() / (660.0 * u)), 1.0, 2.4);
}

}  // namespace

MechanismView::MechanismView(QWidget* parent) : PaintedView(parent) {
    setToolTip(tr("The block of the paper's Fig. 1 at the playback time: displacement x to scale, "
                  "control force u and friction on the block (\u2212F_d, eq. 3) to one force scale; "
                  "below the ruler the same forces on a gauge in newtons, between the static limits "
                  "\u00b1F_s (eq. 4)."));
}

MechanismView::Figure MechanismView::figure(const QRectF& target, double dpi) const {
    Figure f;
    if (!(dpi > 0)) dpi = 96.0;
    dpi *= fillScale(target, dpi);
    const double u = dpi / 96.0;
    const QFontMetricsF title(font(style::titlePointSize, dpi, true));
    const QFontMetricsF label(font(style::axisLabelPointSize, dpi));
    const QFontMetricsF bold(font(style::axisLabelPointSize, dpi, true));
    const QFontMetricsF small(font(style::legendPointSize, dpi));
    const double m = margin * u, lh = label.height(), sh = small.height();
    auto addLabel = [&f](const QString& name, const QRectF& r, const QString& text) {
        f.labels << r;
        f.labelNames << name;
        f.labelTexts << text;
    };
    const QRectF titleRect(target.left(), target.top() + m, target.width(), title.height());
    addLabel(QStringLiteral("title"), titleRect, viewTitle());

    const double rowH = lh * 1.1;              // a legend row
    const double legendH = 3 * rowH;
    const double top = titleRect.bottom() + 2 * u + lh * 1.4;  // below the status line
    const double bottom = target.bottom() - m;
    const std::optional<PlaybackSample> s = currentSample();
    const double avail = bottom - top;
    if (!s || target.width() - 2 * m < 40 || avail - legendH < 60) {
        f.drawing = QRectF(target.left() + m, top, target.width() - 2 * m, std::max(0.0, avail - legendH));
        return f;
    }
    f.valid = true;
    f.sample = *s;
    const Scene& sc = *scene();
    const Trajectory& run = *sc.main;

    // Scales fixed per scene: the largest displacement and force of the run.
    double xMax = 0.0, fMax = sc.parameters.Fs;
    for (std::size_t i = 0; i < run.size(); ++i) {
        if (std::isfinite(run.x[i])) xMax = std::max(xMax, std::abs(run.x[i]));
        if (std::isfinite(run.u[i])) fMax = std::max(fMax, std::abs(run.u[i]));
        if (std::isfinite(run.friction[i])) fMax = std::max(fMax, std::abs(run.friction[i]));
    }
    if (!(xMax > 0.0)) xMax = 0.1;
    const double width = target.width() - 2 * m;
    // The block's centre stays within the middle half of the width and the longest arrow
    // reaches a quarter of the width, so that every arrow stays in the picture.
    f.metrePx = width * 0.25 / (xMax * 1.02);
    f.newtonPx = width * 0.24 / fMax;
    f.staticLimitPx = sc.parameters.Fs * f.newtonPx;

    // The picture from top to bottom: the target's label, the displacement's label and its
    // dimension line, the block, the surface and the ground, the ruler's numbers. The block takes
    // the room (at most 0.22 of the width, 0.85 to 1.25 times as high as wide, at most 0.8 of
    // the height left for it), and the picture with the legend below it is centred.
    const double groundDepth = std::max(22.0 * u, std::min(40.0 * u, avail * 0.05));
    const double above = rowH * 2.3;           // target and displacement labels
    const double below = groundDepth + 2 * u + sh;  // ground and ruler numbers
    const double gap = lh * 1.2;                // picture to legend
    // The force gauge below the ruler: the ±F_s labels, a bar for u and one for -F_d, the axis
    // and its numbers. A view too small for it keeps the block and leaves the gauge out.
    const double barWidth = gaugeBarWidth * u;
    const double gaugeGap = lh * 0.8;
    const double gaugeH = gaugeGap + 2 * sh + 2 * barWidth + 11 * u;
    double room = avail - legendH - gap - above - below - gaugeH;
    const bool withGauge = room >= 60 * u;
    if (!withGauge) room += gaugeH;
    const double bw = std::max(60.0 * u, std::min(width * 0.22, room * 0.9 / 0.85));
    const double bh = std::max(30.0 * u, std::min({std::max(bw * 0.85, room * 0.5), bw * 1.25, room * 0.8}));
    const double picture = above + bh + below;
    const double spare = std::max(0.0, avail - legendH - gap - picture - (withGauge ? gaugeH : 0.0));
    const double pictureTop = top + spare * 0.5;
    f.drawing = QRectF(target.left() + m, top, width, pictureTop + picture - top);
    f.surfaceY = pictureTop + above + bh;
    f.targetX = f.drawing.center().x();
    f.arrowWidth = std::max(arrowWidth * u, bh * 0.05);

    const double cx = f.targetX + s->z[1] * f.metrePx;
    f.block = QRectF(cx - bw / 2, f.surfaceY - bh, bw, bh);
    f.stuck = s->mode == Mode::Stick;
    const double cy = f.block.center().y();
    // The control force acts on the block's centre; the friction on the block is -F_d (m v' = u - F_d,
    // eq. 2), along the contact just above the surface.
    f.controlArrow = QLineF(cx, cy - bh * 0.05, cx + s->u * f.newtonPx, cy - bh * 0.05);
    const double fy = f.surfaceY - f.arrowWidth - 3 * u;
    f.frictionArrow = QLineF(cx, fy, cx - s->friction * f.newtonPx, fy);

    // The texts. Status: time and mode, below the title.
    const QString state = f.stuck ? tr("stuck") : s->mode == Mode::SlipPositive ? tr("slipping \u2192 (v > 0)")
                                                                                 : tr("slipping \u2190 (v < 0)");
    const QString status = QStringLiteral("t = %1 s  \u00b7  %2  \u00b7  x = %3 m, v = %4 m/s")
                               .arg(QString::number(s->t, 'f', 2), state, PlotView::num(s->z[1]), PlotView::num(s->z[2]));
    const double sw = bold.horizontalAdvance(status) + 8 * u;
    addLabel(QStringLiteral("status"), QRectF(target.center().x() - sw / 2, titleRect.bottom() + 2 * u, sw, lh), status);
    // The target x_d = 0 on the top row, the displacement on the second, beside the target
    // line when the block is close to it.
    const QString targetText = tr("target x_d = 0");
    const double tw = label.horizontalAdvance(targetText) + 8 * u;
    addLabel(QStringLiteral("target"), QRectF(f.targetX - tw / 2, pictureTop, tw, lh), targetText);
    const QString dx = QStringLiteral("x = %1 m").arg(PlotView::num(s->z[1]));
    const double dw = label.horizontalAdvance(dx) + 8 * u;
    double dxLeft = (f.targetX + cx) / 2 - dw / 2;
    if (std::abs(cx - f.targetX) < dw * 0.6) dxLeft = cx >= f.targetX ? f.targetX + 4 * u : f.targetX - 4 * u - dw;
    addLabel(QStringLiteral("displacement"), QRectF(dxLeft, pictureTop + rowH * 1.15, dw, lh), dx);
    // The ruler's numbers below the ground, the unit at the right end.
    const QRectF& d = f.drawing;
    const double rulerY = f.surfaceY + groundDepth + 1 * u;
    const QString unit = QStringLiteral("x (m)");
    const double unitWidth = small.horizontalAdvance(unit) + 30 * u;
    const double halfSpan = (d.width() * 0.5) / f.metrePx;
    const double step = niceStep(2 * halfSpan, 8);
    for (double xm = -std::floor(halfSpan / step) * step; xm <= halfSpan + 1e-12; xm += step) {
        const double px = f.targetX + xm * f.metrePx;
        if (px > d.right() - unitWidth) break;  // the unit's place
        const QString text = std::abs(xm) < 1e-9 * step ? QStringLiteral("0") : PlotView::num(xm);
        const double w = small.horizontalAdvance(text) + 4 * u;
        if (px - w / 2 < d.left()) continue;  // a label would be cut by the edge
        addLabel(QStringLiteral("ruler ") + text, QRectF(px - w / 2, rulerY, w, sh), text);
    }
    addLabel(QStringLiteral("unit"), QRectF(d.right() - unitWidth + 24 * u, rulerY, unitWidth - 24 * u, sh), unit);
    // The force gauge: fixed under the picture's centre (the target), its zero where the
    // forces' arrows would start, to their scale.
    double legendFrom = f.drawing.bottom();
    if (withGauge) {
        const double gTop = f.drawing.bottom() + gaugeGap;
        f.gauge = QRectF(d.left(), gTop, d.width(), gaugeH - gaugeGap);
        f.gaugeZeroX = f.targetX;
        const double uY = gTop + sh + 2 * u + barWidth * 0.5;
        const double fY = uY + barWidth + 1 * u;
        f.gaugeControl = QLineF(f.gaugeZeroX, uY, f.gaugeZeroX + s->u * f.newtonPx, uY);
        f.gaugeFriction = QLineF(f.gaugeZeroX, fY, f.gaugeZeroX - s->friction * f.newtonPx, fY);
        const double axisY = fY + barWidth * 0.5 + 2 * u;
        const double fsW = small.horizontalAdvance(QStringLiteral("\u2212F_s")) + 6 * u;
        for (int side : {-1, 1})
            addLabel(side < 0 ? QStringLiteral("-Fs") : QStringLiteral("+Fs"),
                     QRectF(f.gaugeZeroX + side * f.staticLimitPx - fsW / 2, gTop, fsW, sh),
                     side < 0 ? QStringLiteral("\u2212F_s") : QStringLiteral("+F_s"));
        // The numbers under the axis, the unit beyond its right end.
        const double numbersY = axisY + 6 * u;
        const double fStep = niceStep(2 * fMax, 6);
        double lastRight = d.left();
        for (double fn = -std::floor(fMax / fStep) * fStep; fn <= fMax + 1e-12; fn += fStep) {
            const double px = f.gaugeZeroX + fn * f.newtonPx;
            const QString text = std::abs(fn) < 1e-9 * fStep ? QStringLiteral("0") : PlotView::num(fn);
            const double w = small.horizontalAdvance(text) + 4 * u;
            if (px - w / 2 < d.left() || px + w / 2 > d.right()) continue;
            addLabel(QStringLiteral("gauge ") + text, QRectF(px - w / 2, numbersY, w, sh), text);
            lastRight = px + w / 2;
        }
        const QString gaugeUnit = QStringLiteral("F (N)");
        const double unitW = small.horizontalAdvance(gaugeUnit) + 4 * u;
        const double unitLeft = std::min(std::max(lastRight, f.gaugeZeroX + 0.26 * d.width()) + 8 * u, d.right() - unitW);
        addLabel(QStringLiteral("gauge unit"), QRectF(unitLeft, numbersY, unitW, sh), gaugeUnit);
        legendFrom = f.gauge.bottom();
    }
    // The legend, one row each: the values behind the arrows and the limit.
    const Parameters& p = sc.parameters;
    const QString rows[] = {
        tr("control force u = %1 N").arg(PlotView::num(s->u)),
        tr("friction on the block \u2212F_d  (F_d = %1 N)").arg(PlotView::num(s->friction)),
        tr("static limit F_s = %1 N: |F_d| \u2264 F_s while stuck").arg(PlotView::num(p.Fs))};
    const double legendTop = legendFrom + gap;
    for (int i = 0; i < 3; ++i) {
        const double w = label.horizontalAdvance(rows[i]) + 4 * u;
        addLabel(QStringLiteral("legend %1").arg(i + 1),
                 QRectF(d.left() + 34 * u, legendTop + i * rowH, std::min(w, d.width() - 34 * u), rowH), rows[i]);
    }
    return f;
}

void MechanismView::paint(QPainter* painter, const QRectF& target, double dpi) const {
    if (!(dpi > 0)) dpi = 96.0;
    const Figure f = figure(target, dpi);
    dpi *= fillScale(target, dpi);  // as figure() laid it out
    const double u = dpi / 96.0;
    const QFont titleFont = font(style::titlePointSize, dpi, true);
    const QFont labelFont = font(style::axisLabelPointSize, dpi);
    const QFont boldLabel = font(style::axisLabelPointSize, dpi, true);
    const QFont smallFont = font(style::legendPointSize, dpi);
    painter->save();
    painter->setClipRect(target);
    painter->fillRect(target, style::background());
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setRenderHint(QPainter::TextAntialiasing, true);

    auto text = [&](const QString& name, int flags = Qt::AlignCenter) {
        const int i = f.labelNames.indexOf(name);
        if (i >= 0) painter->drawText(f.labels[i], flags, f.labelTexts[i]);
    };
    painter->setPen(ink());
    painter->setFont(titleFont);
    text(QStringLiteral("title"));
    if (!f.valid) {
        painter->setFont(labelFont);
        painter->setPen(subtle());
        painter->drawText(target, Qt::AlignCenter, tr("No trajectory to show yet"));
        painter->restore();
        return;
    }
    const PlaybackSample& s = f.sample;
    const QColor modeColor = style::modeColor(s.mode);

    painter->setFont(boldLabel);
    painter->setPen(style::legibleOn(style::background(), modeColor));
    text(QStringLiteral("status"));

    // The surface, hatched below, and a ruler in metres along it.
    const QRectF& d = f.drawing;
    const int unitIndex = f.labelNames.indexOf(QStringLiteral("unit"));
    const double groundDepth = f.labels[unitIndex].top() - 1 * u - f.surfaceY;
    painter->fillRect(QRectF(d.left(), f.surfaceY, d.width(), groundDepth), ground());
    painter->setPen(QPen(ink(), 2.0 * u));
    painter->drawLine(QPointF(d.left(), f.surfaceY), QPointF(d.right(), f.surfaceY));
    painter->setFont(smallFont);
    for (int i = 0; i < f.labels.size(); ++i) {
        if (!f.labelNames[i].startsWith(QLatin1String("ruler "))) continue;
        const double px = f.labels[i].center().x();
        painter->setPen(QPen(ink(), 1.0 * u));
        painter->drawLine(QPointF(px, f.surfaceY), QPointF(px, f.surfaceY + 6 * u));
        painter->drawText(f.labels[i], Qt::AlignHCenter | Qt::AlignTop, f.labelTexts[i]);
    }
    text(QStringLiteral("unit"), Qt::AlignRight | Qt::AlignTop);

    // The target x_d = 0.
    const QRectF targetLabel = f.labels[f.labelNames.indexOf(QStringLiteral("target"))];
    painter->setPen(QPen(ink(), 1.5 * u, Qt::DashLine));
    painter->drawLine(QPointF(f.targetX, targetLabel.bottom() + 2 * u), QPointF(f.targetX, f.surfaceY));
    painter->setFont(labelFont);
    painter->setPen(ink());
    text(QStringLiteral("target"));

    // The displacement to scale: a dimension line from the target to the block's centre.
    const QRectF dxLabel = f.labels[f.labelNames.indexOf(QStringLiteral("displacement"))];
    const double dimY = (dxLabel.bottom() + f.block.top()) / 2;
    const double cx = f.block.center().x();
    if (std::abs(cx - f.targetX) > 2 * u) {
        painter->setPen(QPen(subtle(), 1.2 * u));
        painter->drawLine(QPointF(f.targetX, dimY), QPointF(cx, dimY));
        painter->drawLine(QPointF(cx, dimY - 5 * u), QPointF(cx, f.block.top()));
    }
    painter->setPen(ink());
    text(QStringLiteral("displacement"));

    // The block, in its mode's colour.
    painter->setPen(QPen(ink(), 1.5 * u));
    const QColor blockColour = style::mix(style::background(), modeColor, 0.75);
    painter->setBrush(blockColour);
    painter->drawRect(f.block);
    painter->setFont(boldLabel);
    painter->setPen(style::readableOn(blockColour, style::ink()));
    painter->drawText(f.block.adjusted(0, 3 * u, 0, 0), Qt::AlignHCenter | Qt::AlignTop,
                      f.stuck ? tr("STUCK") : tr("SLIP"));

    drawArrow(painter, f.controlArrow, style::controlForce(), u, f.arrowWidth);
    drawArrow(painter, f.frictionArrow, style::frictionForce(), u, f.arrowWidth);

    // The force gauge: the band the friction stays in while stuck (±F_s, dashed at its ends),
    // the bars of u and -F_d from one zero, the axis in newtons.
    if (!f.gauge.isEmpty()) {
        const QRectF fsLabel = f.labels[f.labelNames.indexOf(QStringLiteral("-Fs"))];
        const double barWidth = gaugeBarWidth * u;
        const double barTop = f.gaugeControl.y1() - 0.5 * barWidth - 1 * u;
        const double axisY = f.gaugeFriction.y1() + 0.5 * barWidth + 2 * u;
        const QRectF band(f.gaugeZeroX - f.staticLimitPx, barTop, 2 * f.staticLimitPx, axisY - barTop);
        painter->fillRect(band, style::mix(style::background(), style::staticLevel(), 0.14));
        painter->setPen(QPen(style::staticLevel(), 2.0 * u, Qt::DashLine));
        for (int side : {-1, 1}) {
            const double lx = f.gaugeZeroX + side * f.staticLimitPx;
            painter->drawLine(QPointF(lx, fsLabel.bottom() + 2 * u), QPointF(lx, axisY + 5 * u));
        }
        painter->setPen(QPen(style::controlForce(), barWidth, Qt::SolidLine, Qt::FlatCap));
        painter->drawLine(f.gaugeControl);
        painter->setPen(QPen(style::frictionForce(), barWidth, Qt::SolidLine, Qt::FlatCap));
        painter->drawLine(f.gaugeFriction);
        const double half = f.gaugeZeroX - f.gauge.left();
        painter->setPen(QPen(ink(), 1.2 * u));
        painter->drawLine(QPointF(f.gaugeZeroX - std::min(half, 0.26 * f.gauge.width()), axisY),
                          QPointF(f.gaugeZeroX + std::min(half, 0.26 * f.gauge.width()), axisY));
        painter->drawLine(QPointF(f.gaugeZeroX, barTop), QPointF(f.gaugeZeroX, axisY + 5 * u));  // zero
        painter->setFont(smallFont);
        for (int i = 0; i < f.labels.size(); ++i) {
            if (!f.labelNames[i].startsWith(QLatin1String("gauge ")) || f.labelNames[i] == QLatin1String("gauge unit"))
                continue;
            const double px = f.labels[i].center().x();
            painter->setPen(QPen(ink(), 1.0 * u));
            painter->drawLine(QPointF(px, axisY), QPointF(px, axisY + 5 * u));
            painter->drawText(f.labels[i], Qt::AlignHCenter | Qt::AlignTop, f.labelTexts[i]);
        }
        text(QStringLiteral("gauge unit"), Qt::AlignLeft | Qt::AlignTop);
        painter->setPen(style::legibleOn(style::background(), style::staticLevel()));
        for (const char* name : {"-Fs", "+Fs"}) text(QLatin1String(name));
    }

    // The legend, one row each: the values behind the arrows and the limit.
    painter->setFont(labelFont);
    const double x0 = d.left();
    const QPen swatches[] = {QPen(style::controlForce(), f.arrowWidth), QPen(style::frictionForce(), f.arrowWidth),
                             QPen(style::staticLevel(), 2.0 * u, Qt::DashLine)};
    for (int k = 0; k < 3; ++k) {
        const int i = f.labelNames.indexOf(QStringLiteral("legend %1").arg(k + 1));
        const QRectF r = f.labels[i];
        painter->setPen(swatches[k]);
        if (k == 2) painter->drawLine(QPointF(x0 + 13 * u, r.top() + 2 * u), QPointF(x0 + 13 * u, r.bottom() - 2 * u));
        else painter->drawLine(QPointF(x0, r.center().y()), QPointF(x0 + 26 * u, r.center().y()));
        painter->setPen(ink());
        painter->drawText(r, Qt::AlignLeft | Qt::AlignVCenter, f.labelTexts[i]);
    }
    painter->restore();
}

}  // namespace stickslip::ui
