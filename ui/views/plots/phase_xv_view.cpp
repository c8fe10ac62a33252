#include "ui/views/plots/phase_xv_view.h"

#include "ui/style/style.h"
#include "ui/views/items/direction_field_item.h"


#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QCheckBox>
#include <QHBoxLayout>

#include <cmath>

namespace stickslip::ui {

PhaseXVView::PhaseXVView(QWidget* parent) : PhasePlaneView(Quantity::X, Quantity::V, parent) {
    QPen eqPen(style::equilibriumSet(), style::plotPenWidth(style::equilibriumPenWidth));
    eqPen.setCapStyle(Qt::FlatCap);
    equilibriumPD_ = addCurve(plot(), QString(), eqPen, 10);
    equilibriumPD_->setTitle(QwtText(
        QStringLiteral("E<sub>PD</sub>: |x| ≤ F<sub>s</sub>/K<sub>p</sub>, v = 0"), QwtText::RichText));
    equilibriumPD_->setItemAttribute(QwtPlotItem::Legend, true);

    equilibriumPID_ = addCurve(plot(), QString(), QPen(Qt::NoPen), 33);
    equilibriumPID_->setStyle(QwtPlotCurve::NoCurve);
    equilibriumPID_->setSymbol(
        makeSymbol(QwtSymbol::Diamond, style::equilibriumSet(), style::background(), 14, 1.5));
    equilibriumPID_->setTitle(
        QwtText(QStringLiteral("E<sub>PID</sub> (x = v = 0)"), QwtText::RichText));
    equilibriumPID_->setItemAttribute(QwtPlotItem::Legend, true);

    field_ = new DirectionFieldItem(QStringLiteral("direction field"));
    field_->attach(plot());
    setItemShown(field_, false);

    fieldToggle_ = new QCheckBox(QStringLiteral("Direction field"), this);
    fieldToggle_->setObjectName(QStringLiteral("directionFieldToggle"));
    fieldToggle_->setToolTip(QStringLiteral(
        "Arrows of the vector field (x', v') of eq. (2) with Karnopp friction: the direction in "
        "which a state moves (all arrows of one length). Under PID the field depends on y too; "
        "the arrows show the slice at the initial y."));
    controlRow()->addWidget(fieldToggle_);
    controlRow()->addStretch(1);
    connect(fieldToggle_, &QCheckBox::toggled, this, [this](bool on) {
        setItemShown(field_, on);
        plot()->replot();
    });
}

bool PhaseXVView::directionFieldVisible() const { return fieldToggle_->isChecked(); }

void PhaseXVView::setDirectionFieldVisible(bool on) { fieldToggle_->setChecked(on); }

QString PhaseXVView::plotTitle(const Scene& scene) const {
    return scene.parameters.control == Control::PD ? QStringLiteral("Phase plane (x, v) \u00b7 PD")
                                                   : QStringLiteral("Phase plane (x, v) \u00b7 PID");
}

QString PhaseXVView::plotDetails(const Scene& scene) const {
    QString s = scene.parameters.control == Control::PD
                    ? QStringLiteral("Under PD control (x, v) is the whole phase space: every "
                                     "trajectory ends on E<sub>PD</sub> = {v = 0, |x| ≤ "
                                     "F<sub>s</sub>/K<sub>p</sub>}.")
                    : QStringLiteral("Projection of the PID phase space (y, x, v); E<sub>PID</sub> "
                                     "is seen as the origin.");
    if (fieldToggle_->isChecked() && scene.parameters.control == Control::PID)
        s += QStringLiteral(" Arrows: direction of motion at y = %1 m·s.").arg(num(scene.initialState[0]));
    return s;
}

void PhaseXVView::updateDecorations(const Scene& scene) {
    const SceneGeometry& g = scene.geometry;
    const bool pd = !g.pid;
    const bool segment = pd && std::isfinite(g.ePD.lo) && std::isfinite(g.ePD.hi);
    if (segment) setPoints(equilibriumPD_, {QPointF(g.ePD.lo, 0.0), QPointF(g.ePD.hi, 0.0)});
    setItemShown(equilibriumPD_, segment);
    setPoints(equilibriumPID_, {QPointF(0.0, 0.0)});
    setItemShown(equilibriumPID_, !pd);

    field_->setField(scene.directionField);  // the slice's y is named in the footer (plotDetails)
    setItemShown(field_, fieldToggle_->isChecked());
}

}  // namespace stickslip::ui
