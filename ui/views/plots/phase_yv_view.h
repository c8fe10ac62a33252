// phase-yv: the (y, v) projection of the PID phase space. Under PID it draws the projection of
// E_PID (v = 0, y_L <= y <= y_H, eq. 9) as a thick segment; under PD a note says that y does not
// act on the motion.
#pragma once

#include "ui/views/plots/phase_plane_view.h"

namespace stickslip::ui {

class PhaseYVView : public PhasePlaneView {
    Q_OBJECT
public:
    explicit PhaseYVView(QWidget* parent = nullptr);

    QString viewName() const override { return QStringLiteral("phase-yv"); }
    QString viewTitle() const override { return QStringLiteral("Phase plane (y, v)"); }

protected:
    void updateDecorations(const Scene& scene) override;
    QString plotTitle(const Scene& scene) const override;
    QString plotDetails(const Scene& scene) const override;

private:
    QwtPlotCurve* equilibriumPID_ = nullptr;
};

}  // namespace stickslip::ui
