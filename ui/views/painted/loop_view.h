// loop: the paper's Fig. 2, the PID loop as a block diagram, with the live value of every signal
// at the playhead: the error e = x_d - x, its integral, the three terms of the controller and
// their sum u (eq. 1), the friction F_d (eq. 3) subtracted from u, the velocity v and the
// position x fed back. The friction block takes the mode's colour (stuck, slipping + or -).
#pragma once

#include "ui/views/frame/painted_view.h"

#include <QMap>

namespace stickslip::ui {

class LoopView : public PaintedView {
    Q_OBJECT
public:
    explicit LoopView(QWidget* parent = nullptr);

    QString viewName() const override { return QStringLiteral("loop"); }
    QString viewTitle() const override { return QStringLiteral("Control loop (PID and friction)"); }
    void paint(QPainter* painter, const QRectF& target, double dpi) const override;

    // The labels drawn on the signals at the current sample, by signal: "e", "integral",
    // "proportional", "integralTerm", "derivative", "u", "Fd", "net", "v", "x" (empty without a
    // trajectory).
    QMap<QString, QString> signalLabels() const;
};

}  // namespace stickslip::ui
