// PlotView: what every Qwt view of the explorer shares.
//
// - A QwtPlot with a white canvas, a light grid, projector-sized fonts (style.h), a title, a
//   footer with the parameters in the paper's symbols, and a legend below the canvas.
// - Navigation: left-drag zooms to the dragged rectangle (QwtPlotZoomer; a rectangle of a few
//   pixels is not a zoom), the wheel zooms about the cursor (QwtPlotMagnifier), a right- or
//   middle-button drag pans (QwtPlotPanner), Esc goes back to the whole picture, - and + step
//   through the zoom history. resetZoom() autoscales to the data plus a margin.
// - Optional click-to-launch (phase planes): a left click without a drag (press and release within
//   clickTolerancePx) emits launchRequested with the clicked point; the coordinate the plane does
//   not show is taken from the Scene's initial state. A drag is a zoom, never a launch.
// - setScene() stores the Scene, lets the subclass update its items (no physics), autoscales unless
//   the user has zoomed or panned, and replots once (autoReplot is off).
// - exportTo()/renderImage() go through ui/export.h, like every other export.
#pragma once

#include "ui/view.h"

#include <QPointF>
#include <QRectF>

#include <functional>
#include <optional>
#include <utility>
#include <vector>

class QwtPlot;
class QwtPlotGrid;
class QwtPlotPanner;
class QwtPlotMagnifier;
class QwtPlotPicker;
class QwtPlotTextLabel;
class QwtPlotZoomer;
class QwtLegend;
class QHBoxLayout;
class QVBoxLayout;

namespace stickslip::ui {

class PlotView : public View {
    Q_OBJECT
public:
    // A press and release closer than this (Manhattan distance, pixels) is a click.
    static constexpr int clickTolerancePx = 4;
    // Autoscale margin on each side, as a fraction of the data extent.
    static constexpr double autoscaleMargin = 0.06;

    explicit PlotView(QWidget* parent = nullptr);
    ~PlotView() override;

    void setScene(const ScenePtr& scene) final;
    void resetZoom() override;
    bool exportTo(const QString& fileName, QSize sizePx, int dpi, QString* error) const override;
    QImage renderImage(QSize sizePx) const override;
    QSize sizeHint() const override { return QSize(800, 600); }

    QwtPlot* plot() const { return plot_; }
    const ScenePtr& scene() const { return scene_; }
    // True once the user zoomed, panned or wheeled away from the autoscaled picture.
    bool userNavigated() const { return userNavigated_; }

    // Number formatting used in labels: `digits` significant digits, no trailing zeros,
    // "∞" for infinity, a true minus sign.
    static QString num(double value, int digits = 3);
    // The Scene's parameters in the paper's symbols (rich text), for footers.
    static QString parameterSummary(const Scene& scene);

protected:
    // Update the plot items from the scene (called by setScene; no replot, no physics).
    virtual void updateItems(const Scene& scene) = 0;
    // The region to show on the bottom and left axes when autoscaling (before the margin).
    // An invalid rectangle leaves the axes as they are.
    virtual QRectF dataBounds() const = 0;
    // The range of the right axis when autoscaling, for views that use it.
    virtual std::optional<std::pair<double, double>> rightAxisBounds() const { return {}; }
    // Whether dataBounds() already includes its margin (then none is added).
    virtual bool boundsIncludeMargin() const { return false; }
    // The plot title; viewTitle() unless a view says more.
    virtual QString plotTitle(const Scene&) const { return viewTitle(); }

    void setAxisTitles(const QString& bottom, const QString& left);
    void enableRightAxis(const QString& title);
    // A centred message over the canvas ("computing…"); empty hides it.
    void setMessage(const QString& text);
    // A boxed rich-text label inside the canvas, placed at `alignment` (its text is always
    // left-aligned); one per id, created on first use. Empty text hides it.
    void setTextBox(int id, Qt::Alignment alignment, const QString& richText);
    // Coordinates of the tracker (shown next to the cursor), e.g. "x = 0.12 m, v = 0.3 m/s".
    void setTrackerFormat(std::function<QString(QPointF)> format);
    // Turns on click-to-launch: `toState` maps the clicked plot coordinates to an initial state.
    void enableClickLaunch(std::function<State(QPointF)> toState);
    // A row above the plot for view-specific controls (created on first use; not exported).
    QHBoxLayout* controlRow();

    QwtPlotZoomer* zoomer() const { return zoomer_; }

    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void autoscale();
    void updateToolTip();

    ScenePtr scene_;
    QVBoxLayout* layout_ = nullptr;
    QHBoxLayout* controlRow_ = nullptr;
    QwtPlot* plot_ = nullptr;
    QwtPlotGrid* grid_ = nullptr;
    QwtLegend* legend_ = nullptr;
    QwtPlotZoomer* zoomer_ = nullptr;
    QwtPlotZoomer* zoomerRight_ = nullptr;
    QwtPlotPanner* panner_ = nullptr;
    QwtPlotPanner* pannerMiddle_ = nullptr;
    QwtPlotMagnifier* magnifier_ = nullptr;
    QwtPlotPicker* tracker_ = nullptr;
    QwtPlotPicker* clickPicker_ = nullptr;
    QwtPlotTextLabel* message_ = nullptr;
    std::vector<std::pair<int, QwtPlotTextLabel*>> textBoxes_;
    std::function<State(QPointF)> clickToState_;
    bool userNavigated_ = false;
    bool autoscaling_ = false;
};

}  // namespace stickslip::ui
