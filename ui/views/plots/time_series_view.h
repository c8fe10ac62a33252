// time: x(t) and v(t) on the left axis (m, m/s), the friction force F_d(t) and the control force
// u(t) on the right axis (N); the stick intervals (Mode = stick) shaded as translucent vertical
// bands, and a ribbon along the bottom showing the mode at every time in the mode colours. Both
// y axes are symmetric about zero, so their zeros line up.
#pragma once

#include "ui/views/frame/plot_view.h"

class QwtPlotCurve;
class QwtPlotMarker;

namespace stickslip::ui {

class ModeRibbonItem;
class VerticalBandsItem;

class TimeSeriesView : public PlotView {
    Q_OBJECT
public:
    explicit TimeSeriesView(QWidget* parent = nullptr);

    QString viewName() const override { return QStringLiteral("time"); }
    QString viewTitle() const override { return QStringLiteral("Time series"); }

protected:
    void updateItems(const Scene& scene) override;
    QRectF dataBounds() const override;
    std::optional<std::pair<double, double>> rightAxisBounds() const override;
    bool boundsIncludeMargin() const override { return true; }
    QString plotTitle(const Scene& scene) const override;
    QString plotDetails(const Scene& scene) const override;
    // A vertical cursor at the playhead and a marker on x(t).
    void updatePlayhead(const Scene& scene) override;

private:
    QwtPlotCurve* x_ = nullptr;
    QwtPlotCurve* v_ = nullptr;
    QwtPlotCurve* friction_ = nullptr;
    QwtPlotCurve* control_ = nullptr;
    VerticalBandsItem* stick_ = nullptr;
    ModeRibbonItem* ribbon_ = nullptr;
    QwtPlotMarker* cursor_ = nullptr;
    QwtPlotMarker* cursorX_ = nullptr;
    VerticalBandsItem* cycleSpan_ = nullptr;   // one period of the limit cycle, shaded
    QwtPlotCurve* referenceX_ = nullptr;       // the reference run's x(t) and v(t), dashed
    QwtPlotCurve* referenceV_ = nullptr;
    QRectF bounds_;
    std::pair<double, double> rightBounds_{-1.0, 1.0};
};

}  // namespace stickslip::ui
