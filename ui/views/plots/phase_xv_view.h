// phase-xv: the (x, v) plane, the whole phase space under PD control (paper Fig. 4).
// Draws E_PD = {v = 0, |x| <= F_s/K_p} (eq. 8) as a thick black segment under PD, the projection
// (0, 0) of E_PID (eq. 9) under PID, and on request the Scene's direction field of eq. (2) with
// the Karnopp friction of eq. (3): the whole PD field, or under PID its slice at the initial y.
#pragma once

#include "ui/views/plots/phase_plane_view.h"

class QCheckBox;
class QwtPlotMarker;

namespace stickslip::ui {

class DirectionFieldItem;

class PhaseXVView : public PhasePlaneView {
    Q_OBJECT
public:
    explicit PhaseXVView(QWidget* parent = nullptr);

    QString viewName() const override { return QStringLiteral("phase-xv"); }
    QString viewTitle() const override { return QStringLiteral("Phase plane (x, v)"); }

    bool directionFieldVisible() const;
    void setDirectionFieldVisible(bool on);

protected:
    void updateDecorations(const Scene& scene) override;
    QString plotTitle(const Scene& scene) const override;
    QString plotDetails(const Scene& scene) const override;

private:
    QwtPlotCurve* equilibriumPD_ = nullptr;
    QwtPlotCurve* equilibriumPID_ = nullptr;
    DirectionFieldItem* field_ = nullptr;
    QCheckBox* fieldToggle_ = nullptr;
};

}  // namespace stickslip::ui
