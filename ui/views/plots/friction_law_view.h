// friction-law: the slipping force F_slip(v) of the active law (eq. 7, Fig. 3) as the Scene's
// FrictionCurve carries it, over v in [-V, V], the static levels ±F_s dashed, the sticking force at v = 0 (any value in
// [-F_s, F_s], eq. 4) as a vertical segment, Karnopp's band |v| <= alpha shaded (drawn a few pixels
// wide however small alpha is, with its true value in the legend), and the set-U verdict of eq. (11)
// / Table 1 and dissipativity (eq. 6) of the scene (V: core/friction_curve.h).
#pragma once

#include "ui/views/frame/plot_view.h"

#include <vector>

class QwtPlotCurve;
class QwtPlotMarker;

namespace stickslip::ui {

class InfiniteLineItem;
class BandZoneItem;

class FrictionLawView : public PlotView {
    Q_OBJECT
public:
    explicit FrictionLawView(QWidget* parent = nullptr);

    QString viewName() const override { return QStringLiteral("friction-law"); }
    QString viewTitle() const override { return QStringLiteral("Friction law"); }

protected:
    void updateItems(const Scene& scene) override;
    // The main run's (v, F_d) at the playhead: on the slip law while slipping, on the stick
    // segment (|F_d| <= F_s at v = 0) while stuck.
    void updatePlayhead(const Scene& scene) override;
    QRectF dataBounds() const override;
    bool boundsIncludeMargin() const override { return true; }
    QString plotTitle(const Scene& scene) const override;
    QString plotDetails(const Scene& scene) const override;

private:
    QwtPlotCurve* positive_ = nullptr;
    QwtPlotCurve* negative_ = nullptr;
    QwtPlotCurve* referencePositive_ = nullptr;  // the reference run's law, muted and dashed
    QwtPlotCurve* referenceNegative_ = nullptr;
    QwtPlotCurve* stick_ = nullptr;
    QwtPlotMarker* staticUp_ = nullptr;
    QwtPlotMarker* staticDown_ = nullptr;
    BandZoneItem* alpha_ = nullptr;
    QwtPlotMarker* stickLabel_ = nullptr;
    QwtPlotMarker* vStarPos_ = nullptr;
    QwtPlotMarker* vStarNeg_ = nullptr;
    QwtPlotMarker* playhead_ = nullptr;
    QRectF bounds_;
    std::vector<QPointF> curvePoints_;  // what the verdict box must not cover
};

}  // namespace stickslip::ui
