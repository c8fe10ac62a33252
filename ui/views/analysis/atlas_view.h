// atlas: the gain atlas. A plane of two parameters (K_p × K_i by default), each cell classified
// by core/atlas.h gainAtlas from the model's initial state: settles and unstable in two muted
// colours, a limit cycle coloured by its amplitude on a perceptual map (viridis, logarithmic when
// the amplitudes span more than a decade) with a colour
// bar "cycle amplitude (m)", undecided grey; on the Karnopp band the cells whose cycle the ideal
// model has no stable cycle at all are hatched (the band's); the multistable cells (more than one
// attractor of the motion's section map, whatever the start) are dotted over their motion's
// colour, and the fold lines (cell edges where the map's fixed points change by a pair: hunting
// starts or stops) are drawn solid magenta on a white halo. The colours are the motion from the
// atlas's initial state, which the legend states. Over it the Routh–Hurwitz boundary
// K_d K_p = m K_i of the frictionless loop (when it crosses the plane) and the model's current
// parameters as a cross-hair. The legend (a box in the upper left corner) names the verdicts
// present, the band's hatching and the boundary; the colour bar the amplitudes. Hovering shows a cell's values; clicking a cell loads its two
// values into the model (one undo step).
//
// Computed in the background on all cores, coarse first, by the job the analysis controller
// (ui/window/analysis_controller.h) starts: while cells arrive (at most at frame rate, showPartial)
// every pending cell is drawn from its covering coarser cell, so the picture refines in place.
// Cancel keeps what was computed, marked as cancelled. Re-run as AnalysisPlotView says (automatic
// after a model change, or on Run with "auto" off).
//
// Settings: for each axis the parameter, from, to, cells (1 to maxCellsPerAxis) and lin/log.
// Defaults: K_p 1 .. 40 × K_i 10 .. 300, 32 × 32, linear (core's defaultAtlasOptions within the
// rows' ranges, so that every cell can be loaded); another
// parameter chosen for an axis gets 0.25x .. 4x its current value within its row's range (the
// row's range when the value is 0).
#pragma once

#include "ui/scene/analysis_inputs.h"
#include "ui/views/frame/analysis_plot_view.h"

#include <optional>
#include <vector>

class QwtPlotCurve;
class QwtPlotItem;

namespace stickslip::ui {

class AtlasCellsItem;
class CrossHairItem;
class FoldLinesItem;

class AtlasView : public AnalysisPlotView {
    Q_OBJECT
public:
    static constexpr int defaultCells = 32;
    static constexpr int maxCellsPerAxis = 128;

    explicit AtlasView(QWidget* parent = nullptr);
    ~AtlasView() override;

    QString viewName() const override { return QStringLiteral("atlas"); }
    QString viewTitle() const override { return QStringLiteral("Gain atlas"); }

    struct Settings {
        AtlasAxis x, y;
    };
    // The amplitudes' colours (viridis) and the colour bar: from the smallest to the largest cycle
    // of the atlas shown, logarithmic when the largest is more than logAbove times the smallest
    // (so that one large cycle does not leave the rest one colour), linear otherwise, from 0
    // unless the smallest is more than a quarter of the largest.
    static constexpr double logAbove = 10.0;
    struct AmplitudeScale {
        bool valid = false;  // false without any cycle: no colour bar
        double lo = 0.0, hi = 1.0;
        bool logarithmic = false;
        double fraction(double amplitude) const;  // 0 .. 1 along the colour map
    };
    static AmplitudeScale amplitudeScaleFor(const AtlasResult& atlas);
    AmplitudeScale amplitudeScale() const { return barScale_; }
    // The settings in force (what the next atlas computes).
    Settings settings() const { return settings_; }
    static AtlasAxis defaultAxis(const ParameterRow* row, const Parameters& p);
    // Settings accepted by the controller (not typed): in force and in the controls; a new scene
    // keeps them.
    void showSettings(const Settings& s);
    // Why the controls cannot hold `s` ("y cells: "200" is not a whole number from 1 to 128"),
    // empty when they can; the controls are left as they were.
    QString formRefusal(const Settings& s);
    // What was typed (settingsEdited) is accepted: in force and in the controls, the status line
    // cleared.
    void acceptEdit(const Settings& s);
    // What was typed is refused for `why` (core's, naming `parameter`): the accepted settings
    // back in the controls, the field edited marked, the reason in the status line.
    void refuseEdit(const QString& why, const QString& parameter);
    // Settings not typed are refused: the accepted ones stay, the reason in the status line.
    void refuseSettings(const QString& why);

    std::optional<AtlasInputs> currentInputs() const;
    // The atlas drawn: the finished result, or while a job runs the cells computed so far.
    const AtlasResultPtr& shown() const { return shown_; }
    // The last finished (or cancelled) result and the number of them drawn.
    const AtlasResultPtr& result() const { return result_; }
    int resultsShown() const { return resultsShown_; }
    // Partial pictures drawn while the job in flight computed (frame-rate updates).
    int partialsShown() const { return partialsShown_; }
    // Draws a finished (or cancelled) atlas computed from `inputs`.
    void showResult(const AtlasResultPtr& result, const AtlasInputs& inputs);
    // One frame of the refining picture: the cells of `inputs` computed so far, the rest drawn
    // from their covering cells (a job's cells as they arrive, at most at frame rate).
    void showPartial(const AtlasResultPtr& partial, const AtlasInputs& inputs);

    // "(y, x, v)" of a state, the view's numbers.
    static QString stateText(const State& z);
    // The status counts: the kinds, the band's cycles, multistable cells, folds, and the initial
    // state the colours' motion starts from.
    static QString countsText(const AtlasResult& atlas);
    // A cell's verdict in words: its motion, and for a multistable cell its attractors first
    // ("multistable: 2 attractors, cycles 0.025–0.2 m; from (y, x, v) = (…) the motion: …").
    static QString cellText(const AtlasCell& c, const State& initialState);

    // The cell under plot coordinates (false outside the plane).
    bool cellAt(QPointF p, int* ix, int* iy) const;
    // The tracker's text for a plot position (rich text; empty outside the plane).
    QString describeAt(QPointF p) const;

    bool resultCurrent() const override;
    bool hasResult() const override { return bool(result_); }

signals:
    // The controls were edited into `settings` (they parse; a chosen parameter brings its
    // default range): the controller accepts (acceptEdit) or refuses them (refuseEdit).
    void settingsEdited(const stickslip::ui::AtlasView::Settings& settings);

protected:
    void sceneArrived(const Scene& scene) override;
    void redraw() override;
    void clicked(QPointF plotPosition) override;
    void settingEdited(QWidget* which) override;
    QRectF dataBounds() const override { return bounds_; }
    bool boundsIncludeMargin() const override { return true; }
    QString plotTitle(const Scene& scene) const override;
    QString plotDetails(const Scene& scene) const override;

private:
    struct AxisControls {
        QComboBox* row = nullptr;
        QLineEdit* from = nullptr;
        QLineEdit* to = nullptr;
        QLineEdit* cells = nullptr;
        QCheckBox* log = nullptr;
    };
    void addAxisControls(const QString& which, AxisControls& c);
    void settingsToControls() { settingsToControls(settings_); }
    void settingsToControls(const Settings& s);
    // The controls parsed (numbers, whole numbers of cells from 1 to maxCellsPerAxis); nullopt
    // with the reason and the field otherwise.
    std::optional<Settings> settingsFromControls(QString* why, QWidget** field) const;
    void showAtlas(const AtlasResultPtr& atlas);
    void updateAxes();
    void updateColourBar();
    void updateCrossHair(const Scene& scene);

    Settings settings_;
    bool settingsInitialised_ = false;
    AxisControls xc_, yc_;
    AtlasResultPtr result_, shown_;
    std::optional<AtlasInputs> resultInputs_, shownInputs_;
    int resultsShown_ = 0, partialsShown_ = 0;
    QRectF bounds_;
    bool logX_ = false, logY_ = false;
    AmplitudeScale barScale_;
    bool colourBar_ = false;
    QString axisTitleX_, axisTitleY_;
    QWidget* edited_ = nullptr;  // the control of the last settingsEdited

    AtlasCellsItem* cells_ = nullptr;
    CrossHairItem* crossHair_ = nullptr;
    std::vector<QwtPlotCurve*> boundary_;  // pooled: halo and line per polyline
    QwtPlotCurve* boundaryLegend_ = nullptr;
    // legend-only: settles, unstable, undecided, the band's, invalid, multistable
    std::vector<QwtPlotCurve*> swatches_;
    FoldLinesItem* folds_ = nullptr;
    QwtPlotCurve* foldLegend_ = nullptr;   // legend-only
    QwtPlotCurve* startLegend_ = nullptr;  // legend-only: "cells: the motion from (y, x, v) = …"
    QwtPlotItem* veil_ = nullptr;
};

}  // namespace stickslip::ui
