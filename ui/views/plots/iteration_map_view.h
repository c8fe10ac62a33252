// iteration-map: the paper's Figs. 7-9 for the active parameters. The points (x_i, x_{i+1}) of
// Scene::map (x_i in S1 mapped to the next x in S1), the diagonal x_{i+1} = x_i, the quadratic fit
// with its band fit ± max residual, the fit's fixed point x with its error bar ±ε, the map's own
// fixed points over the wide range of Scene::mapScan as well as the points' range (filled:
// stable, |slope| < 1; hollow: unstable; a cross: a jump of the map across the diagonal, a basin
// boundary but no cycle) with the scan's map as a thin line beyond the points; on the Karnopp band
// the motion's own cycles (the report's attractors, hollow triangles) beside the paper's fixed
// point, with a line in the box saying why they differ (the motion leaves each stick creeping at
// α, the map restarts at v = 0); the Scene's cobweb and a box with
// the numbers, beside the paper's when Scene::paperCase is set (with the paper's fitted curve
// dashed). A Stale map (the previous parameters', while the new one is computed) is drawn greyed
// under "updating…". Without a map: "computing…", or the Scene's reason (PD control, K_i = 0).
#pragma once

#include "ui/views/frame/plot_view.h"

#include <optional>
#include <vector>

class QwtPlotCurve;
class QwtPlotIntervalCurve;
class QwtPlotItem;
class QwtPlotMarker;

namespace stickslip::ui {

class InfiniteLineItem;

class IterationMapView : public PlotView {
    Q_OBJECT
public:
    explicit IterationMapView(QWidget* parent = nullptr);

    QString viewName() const override { return QStringLiteral("iteration-map"); }
    QString viewTitle() const override { return QStringLiteral("Iteration map"); }
    bool needsMap() const override { return true; }

    // Karnopp band: the paper's map fixed point and the motion's cycle side by side, and why they
    // differ (rich text; empty on the ideal formulation or without either).
    static QString paperVersusMotion(const Scene& scene);

    // Whether the map drawn is the previous parameters' (greyed, "updating…").
    bool showsStaleMap() const { return stale_; }

protected:
    void updateItems(const Scene& scene) override;
    QRectF dataBounds() const override;
    QString plotTitle(const Scene& scene) const override;
    QString plotDetails(const Scene& scene) const override;
    // The current stick of the main run at the playhead (core/playback.h currentStick): its
    // point (x_i, x_{i+1}) ringed, or (x_i, x_i) on the diagonal until the next stick, and a line
    // at x_i.
    void updatePlayhead(const Scene& scene) override;

private:
    void showMapItems(bool on);

    InfiniteLineItem* diagonal_ = nullptr;
    QwtPlotIntervalCurve* residualBand_ = nullptr;
    QwtPlotCurve* fit_ = nullptr;
    QwtPlotCurve* paperFit_ = nullptr;
    QwtPlotCurve* points_ = nullptr;
    QwtPlotCurve* cobweb_ = nullptr;
    QwtPlotCurve* cobwebStart_ = nullptr;
    QwtPlotIntervalCurve* fitFixedBar_ = nullptr;
    QwtPlotCurve* fitFixed_ = nullptr;
    QwtPlotCurve* stable_ = nullptr;
    QwtPlotCurve* unstable_ = nullptr;
    QwtPlotMarker* fixedLabel_ = nullptr;
    QwtPlotItem* veil_ = nullptr;
    QwtPlotMarker* currentStick_ = nullptr;
    QwtPlotMarker* currentStickLine_ = nullptr;
    QwtPlotCurve* cycleFixed_ = nullptr;        // the limit cycle's x* on the diagonal, ringed
    QwtPlotCurve* jumps_ = nullptr;             // the wide scan's jumps across the diagonal
    QwtPlotCurve* wideMap_ = nullptr;           // the wide scan's grid: the map beyond the points
    QwtPlotCurve* motionCycles_ = nullptr;      // Karnopp band: the motion's own cycles (triangles)
    QwtPlotCurve* referencePoints_ = nullptr;   // the reference's map, muted
    QwtPlotCurve* referenceFit_ = nullptr;
    QwtPlotCurve* referenceFixed_ = nullptr;
    void updateOverlay(const Scene& scene);
    QRectF bounds_;
    std::vector<QPointF> avoid_;   // data the numbers box must not cover
    bool cobwebOnPoints_ = true;
    bool stale_ = false;
};

}  // namespace stickslip::ui
