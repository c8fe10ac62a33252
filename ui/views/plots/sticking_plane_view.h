// sticking-plane: the (y, x) plane of the paper's Fig. 5. Under PID it shades the sticking band
// S = {y_L <= y + (K_p/K_i) x <= y_H} of eq. (10) with its two border lines, labels its halves
// S1 (x > 0) and S2 (x < 0) with the direction in which a stuck state slides, draws
// E_PID = {x = 0, y_L <= y <= y_H} (eq. 9) as a thick segment, the trajectories projected, and a
// marker at every stick entry (Trajectory::events). Under PD the band does not exist (K_i = 0):
// a note says so.
#pragma once

#include "ui/views/plots/phase_plane_view.h"

class QwtPlotMarker;

namespace stickslip::ui {

class StickingBandItem;

class StickingPlaneView : public PhasePlaneView {
    Q_OBJECT
public:
    explicit StickingPlaneView(QWidget* parent = nullptr);

    QString viewName() const override { return QStringLiteral("sticking-plane"); }
    QString viewTitle() const override { return QStringLiteral("Sticking plane (y, x)"); }

protected:
    void updateDecorations(const Scene& scene) override;
    int stickMarkerSize() const override { return 10; }
    QString plotTitle(const Scene& scene) const override;
    QString plotDetails(const Scene& scene) const override;

private:
    StickingBandItem* band_ = nullptr;
    QwtPlotCurve* equilibriumPID_ = nullptr;
    QwtPlotMarker* labelS1_ = nullptr;
    QwtPlotMarker* labelS2_ = nullptr;
};

}  // namespace stickslip::ui
