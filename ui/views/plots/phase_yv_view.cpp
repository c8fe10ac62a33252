#include "ui/views/plots/phase_yv_view.h"

#include "ui/style/style.h"


#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>

namespace stickslip::ui {

namespace {
enum TextBoxId { PdNote = 1 };
}

PhaseYVView::PhaseYVView(QWidget* parent) : PhasePlaneView(Quantity::Y, Quantity::V, parent) {
    QPen eqPen(style::equilibriumSet(), style::plotPenWidth(style::equilibriumPenWidth));
    eqPen.setCapStyle(Qt::FlatCap);
    equilibriumPID_ = addCurve(plot(), QString(), eqPen, 25);
    equilibriumPID_->setTitle(QwtText(QStringLiteral("E<sub>PID</sub> (v = 0)"), QwtText::RichText));
    equilibriumPID_->setItemAttribute(QwtPlotItem::Legend, true);
}

QString PhaseYVView::plotTitle(const Scene& scene) const {
    return scene.parameters.control == Control::PID ? QStringLiteral("Phase plane (y, v) \u00b7 PID")
                                                    : QStringLiteral("Phase plane (y, v) \u00b7 PD");
}

QString PhaseYVView::plotDetails(const Scene& scene) const {
    return scene.parameters.control == Control::PID
               ? QStringLiteral("Projection of the PID phase space (y, x, v); E<sub>PID</sub>: v = 0, "
                                "y<sub>L</sub> ≤ y ≤ y<sub>H</sub>.")
               : QStringLiteral("Under PD control y = ∫x dt is only recorded.");
}

void PhaseYVView::updateDecorations(const Scene& scene) {
    const SceneGeometry& g = scene.geometry;
    const bool pid = g.stickingBand;
    setItemShown(equilibriumPID_, pid);
    if (pid) {
        setPoints(equilibriumPID_, {QPointF(g.ePID.lo, 0.0), QPointF(g.ePID.hi, 0.0)});
        setTextBox(PdNote, Qt::AlignTop | Qt::AlignRight, QString());
    } else {
        setTextBox(PdNote, Qt::AlignTop | Qt::AlignRight,
                   QStringLiteral("Without the integral term (K<sub>i</sub> = 0) y = ∫x dt is<br>"
                                  "only recorded: it does not act on the motion."),
                   {QStringLiteral("K<sub>i</sub> = 0: y does not act on the motion")},
                   [this](const QRectF& box, const QwtScaleMap& x, const QwtScaleMap& y) {
                       return boxAvoidsTrajectories(box, x, y);
                   },
                   {Qt::AlignTop | Qt::AlignLeft, Qt::AlignBottom | Qt::AlignRight,
                    Qt::AlignBottom | Qt::AlignLeft});
    }
}

}  // namespace stickslip::ui
