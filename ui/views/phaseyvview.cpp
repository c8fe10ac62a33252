#include "ui/views/phaseyvview.h"

#include "ui/style.h"

#include "core/geometry.h"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>

namespace stickslip::ui {

namespace {
enum TextBoxId { PdNote = 1 };
}

PhaseYVView::PhaseYVView(QWidget* parent) : PhasePlaneView(Quantity::Y, Quantity::V, parent) {
    QPen eqPen(style::equilibriumSet(), style::equilibriumPenWidth);
    eqPen.setCapStyle(Qt::FlatCap);
    equilibriumPID_ = addCurve(plot(), QString(), eqPen, 25);
    equilibriumPID_->setTitle(QwtText(
        QStringLiteral("E<sub>PID</sub> seen in (y, v): v = 0, y<sub>L</sub> ≤ y ≤ y<sub>H</sub>"),
        QwtText::RichText));
    equilibriumPID_->setItemAttribute(QwtPlotItem::Legend, true);
}

QString PhaseYVView::plotTitle(const Scene& scene) const {
    return scene.parameters.control == Control::PID
               ? QStringLiteral("Phase plane (y, v) — PID control (projection of (y, x, v))")
               : QStringLiteral("Phase plane (y, v) — PD control");
}

void PhaseYVView::updateDecorations(const Scene& scene) {
    const Parameters& p = scene.parameters;
    const bool pid = p.control == Control::PID && p.Ki > 0.0;
    bounds_.reset();
    setItemShown(equilibriumPID_, pid);
    if (pid) {
        const Interval e = equilibriumSetPID(p);
        setPoints(equilibriumPID_, {QPointF(e.lo, 0.0), QPointF(e.hi, 0.0)});
        bounds_ = QRectF(QPointF(e.lo, 0.0), QPointF(e.hi, 0.0));
        setTextBox(PdNote, Qt::AlignTop | Qt::AlignRight, QString());
    } else {
        setTextBox(PdNote, Qt::AlignTop | Qt::AlignRight,
                   QStringLiteral("Under PD control y = ∫x dt is only recorded:<br>"
                                  "it does not act on the motion (K<sub>i</sub> = 0)."));
    }
}

std::optional<QRectF> PhaseYVView::decorationBounds() const { return bounds_; }

}  // namespace stickslip::ui
