// Plot items shared by the Qwt views: trajectory adapters (no copies of the Trajectory arrays), the
// mode-coloured trajectory, the sticking band S of eq. (10), translucent vertical bands (stick
// intervals, the Karnopp band |v| <= alpha), infinite straight lines, and small
// factories for legend swatches, segments and marker sets.
#pragma once

#include "ui/scene.h"
#include "ui/views/polylineraster.h"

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
#include <utility>
#include <vector>

class QwtPlot;
class QPolygonF;

namespace stickslip::ui {

// The quantities a Trajectory stores per sample.
enum class Quantity { T, Y, X, V, Friction, Control };
const std::vector<double>& column(const Trajectory& t, Quantity q);
// Index of a phase-space quantity in State (y, x, v): 0, 1, 2; -1 for the others.
int stateIndex(Quantity q);

// Rtti values of the items below (Qwt reserves values >= Rtti_PlotUserItem for applications).
enum ItemRtti {
    RttiModeTrajectory = QwtPlotItem::Rtti_PlotUserItem + 1,
    RttiStickingBand,
    RttiVerticalBands,
    RttiInfiniteLine,
    RttiModeRibbon,
    RttiAdaptiveTextBox,
};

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
    // The two arrays (horizontal, vertical), read in place.
    const std::vector<double>& horizontalValues() const { return *a_; }
    const std::vector<double>& verticalValues() const { return *b_; }

private:
    ScenePtr keepAlive_;
    const Trajectory* trajectory_;
    const std::vector<double>* a_;
    const std::vector<double>* b_;
};

// The size of a legend entry's icon (pixels at 96 dpi).
inline QSize legendIconSize() { return QSize(22, 12); }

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

// A QwtPlotCurve whose lines are decimated in screen space (smooth at any resolution, small
// SVG/PDF) and, when long and solid on a raster device, drawn with PolylineRaster; the result is
// kept for repaints with unchanged scales and data.
class SmoothCurve : public QwtPlotCurve {
public:
    using QwtPlotCurve::QwtPlotCurve;
    // For a function of the horizontal axis (time series): min/max per pixel column.
    void setColumnDecimation(bool on) { columns_ = on; }
    // Polylines with more points than this go through PolylineRaster (fewer: QPainter).
    static constexpr int rasterMinPoints = 64;

protected:
    void drawLines(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                   const QRectF& canvasRect, int from, int to) const override;
    void dataChanged() override;

private:
    bool columns_ = false;
    mutable RasterLayer layer_;
};

// A trajectory drawn as runs of equal Mode, each run in style::modeColor (the last sample of a run
// is the first of the next, so the polyline is unbroken). One item per trajectory however many
// runs it has; it has no legend entry of its own (see addModeLegend()).
class ModeTrajectoryItem : public QwtPlotSeriesItem, public QwtSeriesStore<QPointF> {
public:
    explicit ModeTrajectoryItem(const QString& title = {});
    int rtti() const override { return RttiModeTrajectory; }

    void setTrajectory(ScenePtr keepAlive, const Trajectory* trajectory, Quantity horizontal,
                       Quantity vertical);
    void setPenWidth(double width) { penWidth_ = width; }

    void drawSeries(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                    const QRectF& canvasRect, int from, int to) const override;
    QRectF boundingRect() const override;

    // Vertices drawn by the last paint (after decimation), for the tests and benchmarks.
    int lastDrawnVertices() const { return lastDrawn_; }

protected:
    void dataChanged() override;

private:
    const std::vector<Mode>* modes_ = nullptr;
    double penWidth_ = 2.0;
    mutable RasterLayer layer_;
    mutable int lastDrawn_ = 0;
};

// The sticking band S of eq. (10) in the (y, x) plane (horizontal axis y, vertical axis x):
// y_L <= y + r x <= y_H with r = K_p / K_i, filled with style::stickingBandFill and bordered by its
// two lines. Infinite: drawn over whatever part of the plane is visible; not autoscaled.
class StickingBandItem : public QwtPlotItem {
public:
    StickingBandItem();
    int rtti() const override { return RttiStickingBand; }
    void setBand(double r, double yL, double yH);
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;
    QwtGraphic legendIcon(int index, const QSizeF& size) const override;

private:
    double r_ = 0.1, yL_ = -0.04, yH_ = 0.04;
};

// Translucent vertical bands over intervals of the horizontal axis (stick intervals in time, the
// Karnopp band |v| <= alpha), each at least minPixelWidth wide so that a tiny interval stays
// visible. One item for any number of intervals.
class VerticalBandsItem : public QwtPlotItem {
public:
    explicit VerticalBandsItem(const QString& title = {});
    int rtti() const override { return RttiVerticalBands; }
    void setIntervals(std::vector<std::pair<double, double>> intervals);
    void setBrush(const QBrush& brush) { brush_ = brush; }
    void setBorderPen(const QPen& pen) { pen_ = pen; }
    void setMinPixelWidth(double w) { minPixelWidth_ = w; }
    const std::vector<std::pair<double, double>>& intervals() const { return intervals_; }
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;
    QwtGraphic legendIcon(int index, const QSizeF& size) const override;

private:
    std::vector<std::pair<double, double>> intervals_;
    QBrush brush_;
    QPen pen_ = QPen(Qt::NoPen);
    double minPixelWidth_ = 0.0;
};

// The straight line through `point` with direction `direction`, across the whole canvas.
class InfiniteLineItem : public QwtPlotItem {
public:
    explicit InfiniteLineItem(const QString& title = {});
    int rtti() const override { return RttiInfiniteLine; }
    void setLine(QPointF point, QPointF direction);
    void setPen(const QPen& pen) { pen_ = pen; }
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;
    QwtGraphic legendIcon(int index, const QSizeF& size) const override;

private:
    QPointF point_{0, 0}, direction_{1, 1};
    QPen pen_;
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

// The legend below a plot, compact: as many columns as fit, small gaps, no scroll bars.
class CompactLegend : public QwtLegend {
public:
    explicit CompactLegend(QWidget* parent = nullptr);

protected:
    QWidget* createWidget(const QwtLegendData& data) const override;
};

// The legend as a translucent box in a corner of the canvas. Its picture is rendered once per
// legend change, canvas size and device transform and blitted on later paints (rich-text labels
// cost about a millisecond each to lay out); vector devices get it drawn directly.
class CanvasLegendItem : public QwtPlotLegendItem {
public:
    CanvasLegendItem(const QFont& font, Qt::Alignment alignment);
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;
    void updateLegend(const QwtPlotItem* item, const QList<QwtLegendData>& data) override;
    // Where the box is for this canvas (logical coordinates).
    QRect boxFor(const QRectF& canvasRect) const { return geometry(canvasRect); }

private:
    quint64 version_ = 0;
    mutable quint64 cachedVersion_ = ~0ull;
    mutable QRectF cachedCanvas_;
    mutable QTransform cachedDevice_;
    mutable QImage cached_;
    mutable QPoint cachedOffset_;
};

// A boxed text in a corner of the canvas with variants, longest first: at each paint it shows the
// first variant whose box fits the canvas (at most maxWidth / maxHeight of it) and, when a test
// is set, passes it (e.g. covers no data), trying the corner it was given and then the
// alternative corners; when none does, the last variant in the first corner. The picture of the
// chosen variant is cached like CanvasLegendItem's.
class AdaptiveTextBox : public QwtPlotItem {
public:
    // True when the box (device rectangle of the canvas painter) may be drawn there.
    using Test = std::function<bool(const QRectF& box, const QwtScaleMap& xMap, const QwtScaleMap& yMap)>;

    AdaptiveTextBox();
    int rtti() const override;
    void setVariants(const QList<QwtText>& variants, Qt::Alignment alignment);
    void setTest(Test test) { test_ = std::move(test); }
    void setAlternativeAlignments(const QList<Qt::Alignment>& alignments) { alternatives_ = alignments; }
    void setMaxFraction(double width, double height) {
        maxWidth_ = width;
        maxHeight_ = height;
    }
    void setMargin(int px) { margin_ = px; }
    // The variant chosen by the last paint (-1: none), for the tests.
    int lastVariant() const { return lastVariant_; }
    const QList<QwtText>& variants() const { return variants_; }

    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;

private:
    QRectF boxFor(int variant, Qt::Alignment alignment, const QRectF& canvasRect) const;

    QList<QwtText> variants_;
    Qt::Alignment alignment_ = Qt::AlignTop | Qt::AlignLeft;
    QList<Qt::Alignment> alternatives_;
    Test test_;
    double maxWidth_ = 0.95, maxHeight_ = 0.6;
    int margin_ = 10;
    mutable int lastVariant_ = -1;
    mutable int cachedVariant_ = -1;
    mutable QSizeF cachedSize_;
    mutable QTransform cachedDevice_;
    mutable QImage cached_;
};

// Runs of equal Mode in a trajectory: (first sample, one past the last sample, mode).
struct ModeRun {
    size_t begin = 0, end = 0;
    Mode mode = Mode::Stick;
};
std::vector<ModeRun> modeRuns(const Trajectory& t);

// Three legend-only curves, one per Mode (stick, slip+, slip-) in style colours: the one mode
// legend every view shows. Returns them so a view can hide them.
std::vector<QwtPlotCurve*> addModeLegend(QwtPlot* plot);

// A curve of the given points (small sets: segments, markers, cobwebs) attached to `plot`.
QwtPlotCurve* addCurve(QwtPlot* plot, const QString& title, const QPen& pen, double z);
QwtSymbol* makeSymbol(QwtSymbol::Style style, const QColor& fill, const QColor& outline,
                      int sizePx, double outlineWidth = 1.5);
void setPoints(QwtPlotCurve* curve, const std::vector<QPointF>& points);
// Shows or hides an item together with its legend entry.
void setItemShown(QwtPlotItem* item, bool shown);

}  // namespace stickslip::ui
