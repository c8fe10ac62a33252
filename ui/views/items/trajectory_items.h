// Plot items that draw trajectories: adapters over the Trajectory arrays (no copies), curves
// decimated in screen space, the mode-coloured trajectory and the mode ribbon of the time series.
#pragma once

#include "ui/scene/scene.h"
#include "ui/render/polyline_raster.h"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_item.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_seriesitem.h>
#include <qwt_series_data.h>
#include <qwt_series_store.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QPen>
#include <QPointF>

#include <functional>
#include <memory>
#include <utility>
#include <vector>
#include "ui/views/items/plot_common.h"

class QwtPlot;
class QPolygonF;

namespace stickslip::ui {

// (a, b) samples of one Trajectory, two of its arrays side by side. Holds the Scene so the arrays
// stay alive as long as a curve uses them.
class TrajectorySeries : public QwtSeriesData<QPointF> {
public:
    TrajectorySeries(ScenePtr keepAlive, const Trajectory* trajectory, Quantity horizontal,
                     Quantity vertical);
    size_t size() const override;
    QPointF sample(size_t i) const override;
    QRectF boundingRect() const override;

    const Trajectory& trajectory() const { return *trajectory_; }
    // The scene that owns the arrays (what a painting ahead keeps alive).
    const ScenePtr& keepAlive() const { return keepAlive_; }
    // The two arrays (horizontal, vertical), read in place.
    const std::vector<double>& horizontalValues() const { return *a_; }
    const std::vector<double>& verticalValues() const { return *b_; }

private:
    ScenePtr keepAlive_;
    const Trajectory* trajectory_;
    const std::vector<double>* a_;
    const std::vector<double>* b_;
};

// Screen-space decimation (Decimator, polylineraster.h), in device pixels: vertices closer than
// the radius to the last kept one are dropped (their extremes kept), and so are vertices that stay
// within the deviation of the straight segment that replaces them.
constexpr double decimationRadiusPx = 0.5;
constexpr double decimationDeviationPx = 0.15;

// Maps samples [from, to] of a series to device coordinates without rounding them to whole pixels
// (rounded vertices make antialiased lines look stepped), decimated with decimatePolyline (or
// decimateColumns with `columns`, for functions of the horizontal axis).
QPolygonF mapPolyline(const QwtSeriesData<QPointF>& series, const QwtScaleMap& xMap,
                      const QwtScaleMap& yMap, int from, int to, bool columns = false);

// An item that can rasterize its layer ahead of the paint, on the thread pool (LayerAhead):
// PlotView::setScene calls it with the scales and canvas of the coming paint; the paint then
// blits the result when its scales, canvas and data are those, and paints itself otherwise.
class PaintsAhead {
public:
    virtual ~PaintsAhead() = default;
    // Returns how many samples it started rasterizing (0: none).
    virtual int paintAhead(const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                           const QRectF& canvasRect) = 0;
};

// A QwtPlotCurve whose lines are decimated in screen space (smooth at any resolution, small
// SVG/PDF) and, when long and solid on a raster device, drawn with PolylineRaster; the result is
// kept for repaints with unchanged scales and data.
class SmoothCurve : public QwtPlotCurve, public PaintsAhead {
public:
    using QwtPlotCurve::QwtPlotCurve;
    int paintAhead(const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF& canvasRect) override;
    // For a function of the horizontal axis (time series): min/max per pixel column.
    void setColumnDecimation(bool on) { columns_ = on; }
    // Polylines with more points than this go through PolylineRaster (fewer: QPainter).
    static constexpr int rasterMinPoints = 64;

protected:
    void drawLines(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                   const QRectF& canvasRect, int from, int to) const override;
    void dataChanged() override;

private:
    bool rastered(int points) const;
    quint64 contentKey(int from, int to) const;
    bool columns_ = false;
    mutable RasterLayer layer_;
    mutable std::shared_ptr<LayerAhead> ahead_;
};

// A trajectory drawn as runs of equal Mode, each run in style::modeColor (the last sample of a run
// is the first of the next, so the polyline is unbroken). One item per trajectory however many
// runs it has; it has no legend entry of its own (see addModeLegend()).
class ModeTrajectoryItem : public QwtPlotSeriesItem, public QwtSeriesStore<QPointF>, public PaintsAhead {
public:
    explicit ModeTrajectoryItem(const QString& title = {});
    int rtti() const override { return RttiModeTrajectory; }

    void setTrajectory(ScenePtr keepAlive, const Trajectory* trajectory, Quantity horizontal,
                       Quantity vertical);
    void setPenWidth(double width) { penWidth_ = width; }

    void drawSeries(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                    const QRectF& canvasRect, int from, int to) const override;
    QRectF boundingRect() const override;
    int paintAhead(const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF& canvasRect) override;

    // Vertices drawn by the last paint (after decimation; -1 when it blitted a layer painted
    // before or ahead), for the tests and benchmarks.
    int lastDrawnVertices() const { return lastDrawn_; }

protected:
    void dataChanged() override;

private:
    quint64 contentKey(int from, int to) const;
    const std::vector<Mode>* modes_ = nullptr;
    double penWidth_ = 2.0;
    mutable RasterLayer layer_;
    mutable std::shared_ptr<LayerAhead> ahead_;
    mutable int lastDrawn_ = 0;
};

// A ribbon along the bottom of the canvas coloured by the Mode of a trajectory over the horizontal
// axis, which must be time: a timeline of stick, slip+ and slip- runs.
class ModeRibbonItem : public QwtPlotItem {
public:
    ModeRibbonItem();
    int rtti() const override { return RttiModeRibbon; }
    void setTrajectory(ScenePtr keepAlive, const Trajectory* trajectory);
    void setHeight(double px) { height_ = px; }
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;

private:
    ScenePtr keepAlive_;
    const Trajectory* trajectory_ = nullptr;
    double height_ = 10.0;
};

}  // namespace stickslip::ui
