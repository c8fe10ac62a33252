#include "ui/views/painted/loop_view.h"

#include "ui/style/style.h"
#include "ui/views/frame/plot_view.h"

#include <QFontMetricsF>
#include <QPainter>

#include <algorithm>

namespace stickslip::ui {

namespace {

// The diagram is laid out on a canvas of these units, scaled uniformly into the view.
constexpr double canvasWidth = 1020.0;
constexpr double canvasHeight = 410.0;
QColor ink() { return style::ink(); }
QColor subtle() { return style::subtleInk(); }
QColor blockFill() { return style::blockFill(); }


}  // namespace

LoopView::LoopView(QWidget* parent) : PaintedView(parent) {
    setToolTip(tr("The PID loop of the paper's Fig. 2 (eq. 1, x_d = 0) with the value of every signal "
                  "at the playback time."));
}

QMap<QString, QString> LoopView::signalLabels() const {
    QMap<QString, QString> m;
    const std::optional<PlaybackSample> s = currentSample();
    if (!s) return m;
    const Parameters& p = scene()->parameters;
    const LoopSignals l = loopSignals(p, *s);
    auto n = [](double v) { return PlotView::num(v); };
    m.insert(QStringLiteral("e"), QStringLiteral("e = %1 m").arg(n(l.error)));
    m.insert(QStringLiteral("integral"), QStringLiteral("\u222be dt = %1 m\u00b7s").arg(n(l.integral)));
    m.insert(QStringLiteral("proportional"), QStringLiteral("K_p e = %1 N").arg(n(l.proportional)));
    m.insert(QStringLiteral("integralTerm"), p.control == Control::PID
                                                 ? QStringLiteral("K_i \u222be dt = %1 N").arg(n(l.integralTerm))
                                                 : QStringLiteral("K_i \u222be dt: off (PD)"));
    m.insert(QStringLiteral("derivative"), QStringLiteral("K_d de/dt = %1 N").arg(n(l.derivative)));
    m.insert(QStringLiteral("u"), QStringLiteral("u = %1 N").arg(n(l.u)));
    m.insert(QStringLiteral("Fd"), QStringLiteral("F_d = %1 N").arg(n(l.friction)));
    m.insert(QStringLiteral("net"), QStringLiteral("m v\u2032 = u \u2212 F_d = %1 N").arg(n(l.net)));
    m.insert(QStringLiteral("v"), QStringLiteral("v = %1 m/s").arg(n(l.v)));
    m.insert(QStringLiteral("x"), QStringLiteral("x = %1 m").arg(n(l.x)));
    return m;
}

void LoopView::paint(QPainter* painter, const QRectF& target, double dpi) const {
    if (!(dpi > 0)) dpi = 96.0;
    const double ud = dpi / 96.0;
    painter->save();
    painter->setClipRect(target);
    painter->fillRect(target, style::background());
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setRenderHint(QPainter::TextAntialiasing, true);

    const QFont titleFont = font(style::titlePointSize, dpi, true);
    const QFontMetricsF ft(titleFont, painter->device());
    painter->setPen(ink());
    painter->setFont(titleFont);
    const QRectF titleRect(target.left(), target.top() + 12 * ud, target.width(), ft.height());
    const std::optional<PlaybackSample> s = currentSample();
    painter->drawText(titleRect, Qt::AlignHCenter | Qt::AlignVCenter,
                      s ? QStringLiteral("%1  \u00b7  t = %2 s").arg(viewTitle(), QString::number(s->t, 'f', 2))
                        : viewTitle());
    if (!s) {
        painter->setPen(subtle());
        painter->drawText(target, Qt::AlignCenter, tr("No trajectory to show yet"));
        painter->restore();
        return;
    }
    const QMap<QString, QString> label = signalLabels();

    // The canvas, scaled uniformly into what the title leaves.
    const QRectF area = target.adjusted(8 * ud, titleRect.bottom() - target.top() + 8 * ud, -8 * ud, -8 * ud);
    const double k = std::min(area.width() / canvasWidth, area.height() / canvasHeight);
    painter->translate(area.center().x() - k * canvasWidth / 2, area.center().y() - k * canvasHeight / 2);
    painter->scale(k, k);
    // Text keeps at least its projector size where the view is large, and shrinks with the
    // diagram where it is small (the canvas is sized for 15-unit text).
    QFont text = font(style::axisLabelPointSize, 96.0);
    text.setPixelSize(16);
    QFont bold = text;
    bold.setBold(true);
    QFont sign = text;
    sign.setPixelSize(18);
    sign.setBold(true);
    const double lw = 2.0;

    auto wire = [&](QPointF a, QPointF b, bool head, const QColor& c = ink(), Qt::PenStyle st = Qt::SolidLine) {
        painter->setPen(QPen(c, lw, st, Qt::FlatCap));
        painter->drawLine(a, b);
        if (!head) return;
        const QLineF l(a, b);
        if (l.length() < 1) return;
        const QPointF d = (b - a) / l.length(), n(-d.y(), d.x());
        painter->setPen(Qt::NoPen);
        painter->setBrush(c);
        painter->drawPolygon(QPolygonF{b, b - d * 12 + n * 5, b - d * 12 - n * 5});
    };
    auto block = [&](const QRectF& r, const QStringList& lines, const QColor& border = ink(),
                     const QColor& fill = blockFill()) {
        painter->setPen(QPen(border, lw + (border == ink() ? 0 : 1.5)));
        painter->setBrush(fill);
        painter->drawRoundedRect(r, 6, 6);
        painter->setPen(ink());
        const double lineH = r.height() / std::max<qsizetype>(1, lines.size());
        for (int i = 0; i < lines.size(); ++i) {
            painter->setFont(i == 0 ? bold : text);
            painter->drawText(QRectF(r.left() + 4, r.top() + i * lineH, r.width() - 8, lineH), Qt::AlignCenter,
                              lines[i]);
        }
    };
    auto junction = [&](QPointF c, const QString& left, const QString& below) {
        painter->setPen(QPen(ink(), lw));
        painter->setBrush(style::background());
        painter->drawEllipse(c, 17, 17);
        painter->drawText(QRectF(c.x() - 17, c.y() - 17, 34, 34), Qt::AlignCenter, QStringLiteral("\u03a3"));
        painter->setFont(sign);
        painter->drawText(QRectF(c.x() - 38, c.y() - 32, 18, 18), Qt::AlignCenter, left);
        painter->drawText(QRectF(c.x() + 4, c.y() + 18, 18, 18), Qt::AlignCenter, below);
        painter->setFont(text);
    };
    auto tag = [&](QPointF at, const QString& t, Qt::Alignment align = Qt::AlignHCenter | Qt::AlignBottom,
                   const QColor& c = ink()) {
        painter->setFont(text);
        painter->setPen(c);
        QRectF r(at.x() - 110, at.y() - 26, 220, 24);
        if (align & Qt::AlignTop) r.moveTop(at.y() + 2);
        if (align & Qt::AlignLeft) r.moveLeft(at.x() + 4);
        if (align & Qt::AlignRight) r.moveRight(at.x() - 4);
        painter->drawText(r, align, t);
    };

    const double row = 110;  // the forward path
    const QColor mode = style::modeColor(s->mode);
    // x_d = 0 → Σ1 → e → PID → u → Σ2 → 1/(m s) → v → 1/s → x
    painter->setFont(bold);
    painter->setPen(ink());
    painter->drawText(QRectF(0, row - 14, 72, 28), Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("x_d = 0"));
    const QPointF s1(125, row), s2(590, row);
    wire(QPointF(74, row), QPointF(s1.x() - 17, row), true);
    junction(s1, QStringLiteral("+"), QStringLiteral("\u2212"));
    const QRectF pid(255, row - 75, 205, 150);
    wire(QPointF(s1.x() + 17, row), QPointF(pid.left(), row), true);
    tag(QPointF((s1.x() + pid.left()) / 2 + 8, row), label.value(QStringLiteral("e")));
    block(pid, {tr("PID controller"), label.value(QStringLiteral("proportional")),
                label.value(QStringLiteral("integralTerm")), label.value(QStringLiteral("derivative"))});
    tag(QPointF(pid.center().x(), pid.top()), label.value(QStringLiteral("integral")), Qt::AlignHCenter | Qt::AlignBottom,
        subtle());
    wire(QPointF(pid.right(), row), QPointF(s2.x() - 17, row), true);
    tag(QPointF((pid.right() + s2.x() - 40) / 2, row), label.value(QStringLiteral("u")), Qt::AlignHCenter | Qt::AlignBottom,
        style::legibleOn(style::background(), style::controlForce()));
    junction(s2, QStringLiteral("+"), QStringLiteral("\u2212"));
    const QRectF plant(650, row - 30, 90, 60);
    wire(QPointF(s2.x() + 17, row), QPointF(plant.left(), row), true);
    block(plant, {QStringLiteral("1/(m s)")});
    tag(QPointF(plant.center().x(), plant.top() - 4), label.value(QStringLiteral("net")), Qt::AlignHCenter | Qt::AlignBottom,
        subtle());
    const QRectF integ(840, row - 30, 60, 60);
    wire(QPointF(plant.right(), row), QPointF(integ.left(), row), true);
    tag(QPointF((plant.right() + integ.left()) / 2, row), label.value(QStringLiteral("v")));
    block(integ, {QStringLiteral("1/s")});
    wire(QPointF(integ.right(), row), QPointF(1000, row), true);
    tag(QPointF(945, row), label.value(QStringLiteral("x")));

    // Feedback of x to Σ1.
    const double fb = 385, xTap = 975;
    wire(QPointF(xTap, row), QPointF(xTap, fb), false);
    wire(QPointF(xTap, fb), QPointF(s1.x(), fb), false);
    wire(QPointF(s1.x(), fb), QPointF(s1.x(), row + 17), true);

    // Friction: from v (and u, for the stick force of eq. 4) to Σ2, subtracted.
    const QRectF fr(640, 220, 300, 76);
    const double vTap = 790;
    wire(QPointF(vTap, row), QPointF(vTap, fr.top()), true);
    const QString modeText = s->mode == Mode::Stick ? tr("stuck: F_d = clamp(u, \u00b1F_s)")
                                                    : tr("slipping: F_d = F_slip(v)");
    block(fr, {tr("friction F_d (eqs. 3\u20137)"), modeText}, mode, style::mix(style::background(), mode, 0.18));
    wire(QPointF(fr.left(), fr.top() + 24), QPointF(s2.x(), fr.top() + 24), false);
    wire(QPointF(s2.x(), fr.top() + 24), QPointF(s2.x(), row + 17), true);
    tag(QPointF(s2.x(), (row + 17 + fr.top() + 24) / 2 + 12), label.value(QStringLiteral("Fd")),
        Qt::AlignRight | Qt::AlignBottom, style::legibleOn(style::background(), style::frictionForce()));
    const double uTap = 478, uRow = 330;
    painter->setBrush(ink());
    painter->setPen(Qt::NoPen);
    painter->drawEllipse(QPointF(uTap, row), 4, 4);
    painter->drawEllipse(QPointF(vTap, row), 4, 4);
    painter->drawEllipse(QPointF(xTap, row), 4, 4);
    wire(QPointF(uTap, row), QPointF(uTap, uRow), false, subtle(), Qt::DashLine);
    wire(QPointF(uTap, uRow), QPointF(fr.center().x(), uRow), false, subtle(), Qt::DashLine);
    wire(QPointF(fr.center().x(), uRow), QPointF(fr.center().x(), fr.bottom()), true, subtle(), Qt::DashLine);
    painter->restore();
}

}  // namespace stickslip::ui
