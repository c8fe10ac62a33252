// PlotView: what every Qwt view of the explorer shares.
//
// - A QwtPlot with a white canvas, a light grid, projector-sized fonts (style.h), a short
//   one-line title, and a compact legend: one or two rows below the canvas, or (setCanvasLegend)
//   a translucent box in a corner of the canvas that the view keeps free of data.
// - Fitted to its size (the widget's, or an export's): a title too wide for the plot is shortened
//   to the view's title (then set smaller), the legend below the canvas folds away before it
//   takes more than a tenth of the height (legendMaxShare), the ticks thin out so their labels never meet, and a
//   small plot gets the short axis titles. The view's
//   details and the parameters in the paper's symbols form a footer when the plot is at least
//   footerMinHeight high (a large window or export), and the title's tooltip otherwise.
// - Navigation: left-drag zooms to the dragged rectangle (QwtPlotZoomer; a rectangle of a few
//   pixels is not a zoom), the wheel zooms about the cursor (QwtPlotMagnifier), a right- or
//   middle-button drag pans (QwtPlotPanner), Esc goes back to the whole picture, - and + step
//   through the zoom history. resetZoom() autoscales to the data plus a margin.
// - Optional click-to-launch (phase planes): a left click without a drag (press and release within
//   clickTolerancePx) emits launchRequested with the clicked point; the coordinate the plane does
//   not show is taken from the Scene's initial state. A drag is a zoom, never a launch.
// - setScene() stores the Scene, lets the subclass update its items (no physics), autoscales unless
//   the user has zoomed or panned, and replots once (autoReplot is off); texts that did not change
//   are not set again (a rich-text layout costs about a millisecond). The orbits' layers are then
//   rasterized on the thread pool, all views' at once (LayerAhead), and the paint blits them.
// - paint() renders the plot at any size and resolution (the export path of ui/output/export.h).
#pragma once

#include "ui/views/frame/view.h"

#include <QMargins>
#include <QPointF>
#include <QRectF>

#include <array>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

class QwtPlot;
class QwtPlotGrid;
class QwtPlotItem;
class QwtPlotPanner;
class QwtPlotMagnifier;
class QwtPlotPicker;
class QwtPlotTextLabel;
class QwtPlotZoomer;
class QwtScaleMap;
class QwtLegend;
class QHBoxLayout;
class QPainter;
class QVBoxLayout;

namespace stickslip::ui {

class AdaptiveTextBox;

class PlotView : public View {
    Q_OBJECT
public:
    // A press and release closer than this (Manhattan distance, pixels) is a click.
    static constexpr int clickTolerancePx = 4;
    // Autoscale margin on each side, as a fraction of the data extent.
    static constexpr double autoscaleMargin = 0.06;
    // While a shown view follows new scenes (a slider dragged), an axis keeps its interval as long
    // as the new one lies inside it and spans at least this share of it: the axes stand still
    // instead of twitching with every step (and the tick labels are not laid out again). A view
    // not shown (an export), a reset of the zoom and a larger or much smaller picture fit exactly.
    static constexpr double autoscaleKeepShare = 0.8;
    // The footer (the parameters, and the view's details when the plot is at least
    // footerDetailsMinWidth wide) is shown when the plot is at least footerMinHeight high, in
    // pixels at 96 dpi: an export of 800 x 600 shows the parameters, 1600 x 1000 both, a 550 x 400
    // dock neither (they are the title's tooltip there).
    static constexpr int footerMinHeight = 560;
    static constexpr int footerDetailsMinWidth = 1000;
    // The legend below the canvas folds away when it would take more of the plot's height.
    static constexpr double legendMaxShare = 0.1;
    // The margins of the figure around the plot's title, axes, legend and footer (pixels at 96
    // dpi); the 3-D view lays its frame out with the same.
    static constexpr QMargins contentsMargins{8, 8, 12, 4};

    explicit PlotView(QWidget* parent = nullptr);
    ~PlotView() override;

    void setScene(const ScenePtr& scene) final;
    long aheadSamples() const override { return aheadSamples_; }
    // Renders the canvas's picture into its backing store now (the paint then blits it).
    void prepaint() override;
    void resetZoom() override;
    // View::paint: renderPlot() into the target (QwtPlotRenderer takes the resolution from the
    // painter's device).
    void paint(QPainter* painter, const QRectF& target, double dpi) const override;
    QSize sizeHint() const override { return QSize(800, 600); }
    // Renders the plot into `target` of the painter's device (the export path): the footer and the
    // legend are laid out for the target's size, as the widget would be at that size.
    void renderPlot(QPainter* painter, const QRectF& target) const;

    QwtPlot* plot() const { return plot_; }
    const ScenePtr& scene() const { return scene_; }
    // True once the user zoomed, panned or wheeled away from the autoscaled picture.
    bool userNavigated() const { return userNavigated_; }
    // What the footer shows at the plot's current size.
    enum class Footer { None, Parameters, Full };
    Footer footer() const { return footer_; }
    static Footer footerFor(QSizeF plotSize);
    // The details and the parameters (the title's tooltip; the footer when shown).
    QString footerText() const;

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
    // The plot title, one short line; viewTitle() unless a view says more.
    virtual QString plotTitle(const Scene&) const { return viewTitle(); }
    // What the title leaves out (rich text, may be empty): the first line of the footer.
    virtual QString plotDetails(const Scene&) const { return {}; }
    // Moves the view's playhead marker to the scene's state at playhead() (no replot, no
    // physics; hidden when there is no playhead). Called after updateItems and on every move.
    virtual void updatePlayhead(const Scene&) {}
    // A move of the playhead repaints the canvas from its cached picture with the playhead layer
    // over it: no replot, no item of the picture drawn again.
    void playheadChanged() override;
    // Puts an item of the plot into the playhead layer: drawn over the canvas's cached picture at
    // every paint (and last in exports), so that moving it costs no replot.
    void addToPlayheadLayer(QwtPlotItem* item);

    // Axis titles, with shorter forms for a small plot (less than 560 x 420 pixels).
    void setAxisTitles(const QString& bottom, const QString& left, const QString& shortBottom = {},
                       const QString& shortLeft = {});
    // Moves the legend from below the canvas into its corner at `alignment`, as a translucent box
    // (for views that keep that corner free of data).
    void setCanvasLegend(Qt::Alignment alignment);
    void enableRightAxis(const QString& title);
    // A centred message over the canvas ("computing…"); empty hides it.
    void setMessage(const QString& text);

public:
    // The message shown over the canvas (rich text; empty when none), for the tests.
    QString messageText() const;
    // How many times the canvas's picture (every item but the playhead layer) has been rendered
    // for the widget: once per replot or resize that is painted, never for a playhead move.
    int canvasRenders() const;
    // How long the canvas's last paint event took (benchmarks).
    double lastCanvasPaintMilliseconds() const;

protected:
    // A boxed rich-text label inside the canvas, placed at `alignment` (its text is always
    // left-aligned); one per id, created on first use. Empty text hides it. Shorter variants are
    // shown when the text does not fit the canvas or fails `test` (AdaptiveTextBox).
    void setTextBox(int id, Qt::Alignment alignment, const QString& richText,
                    const QStringList& shorter = {},
                    std::function<bool(const QRectF&, const QwtScaleMap&, const QwtScaleMap&)> test = {},
                    const QList<Qt::Alignment>& otherCorners = {});
    // Coordinates of the tracker (shown next to the cursor), e.g. "x = 0.12 m, v = 0.3 m/s".
    void setTrackerFormat(std::function<QString(QPointF)> format);
    // Turns on click-to-launch: `toState` maps the clicked plot coordinates to an initial state.
    void enableClickLaunch(std::function<State(QPointF)> toState);
    // A row above the plot for view-specific controls (created on first use; not exported).
    QHBoxLayout* controlRow();

    QwtPlotZoomer* zoomer() const { return zoomer_; }

    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    // What the plot shows at a size: the title in full or short (and its type size), the legend
    // below the canvas or folded away, how many ticks, short or full axis titles.
    struct Fit {
        bool valid = false;
        QString title;
        int titlePointSize = 0;
        bool legend = true;
        int xTicks = 0, yTicks = 0;
        bool shortAxisTitles = false;
    };
    Fit fitFor(QSizeF size) const;
    void applyFit(const Fit& fit) const;
    void fitTo(QSizeF size) const;
    // `keep`: an axis keeps its interval within autoscaleKeepShare (see there).
    void autoscale(bool keep = false);
    // Starts rasterizing the long polylines of the coming paint on the thread pool (PaintsAhead).
    void paintLayersAhead();
    void updateToolTip();
    void setFooter(Footer footer) const;
    void updateFooterForSize() const;
    // Lays a view that is not shown out as if it had `size` (its plot), once per size.
    void layOutHiddenFor(QSizeF size) const;

    ScenePtr scene_;
    long aheadSamples_ = 0;  // what the last setScene started on the pool
    QVBoxLayout* layout_ = nullptr;
    QHBoxLayout* controlRow_ = nullptr;
    QwtPlot* plot_ = nullptr;
    QwtPlotGrid* grid_ = nullptr;
    mutable QwtLegend* legend_ = nullptr;
    mutable bool legendFolded_ = false;
    mutable std::function<int(int)> legendHeightFor_;  // the folded legend's height at a width
    mutable Fit fit_;
    QStringList axisTitles_;  // bottom, left, short bottom, short left
    QwtPlotItem* canvasLegend_ = nullptr;
    QString titleText_, detailsText_, parametersText_, messageText_;
    mutable Footer footer_ = Footer::Full;  // as the plot's footer is now (exports switch it briefly)
    QwtPlotZoomer* zoomer_ = nullptr;
    QwtPlotZoomer* zoomerRight_ = nullptr;
    QwtPlotPanner* panner_ = nullptr;
    QwtPlotPanner* pannerMiddle_ = nullptr;
    QwtPlotMagnifier* magnifier_ = nullptr;
    QwtPlotPicker* tracker_ = nullptr;
    QwtPlotPicker* clickPicker_ = nullptr;
    QwtPlotTextLabel* message_ = nullptr;
    std::vector<std::pair<int, AdaptiveTextBox*>> textBoxes_;
    std::function<State(QPointF)> clickToState_;
    bool userNavigated_ = false;
    bool autoscaling_ = false;
    // The intervals the last autoscale set: bottom, left, right (lo > hi: none).
    std::array<std::pair<double, double>, 3> autoIntervals_{{{1, 0}, {1, 0}, {1, 0}}};
};

}  // namespace stickslip::ui
