// sweep: the bifurcation diagram of hunting. The iteration map's fixed points continued along one
// parameter (core/sweep.h continueFixedPoints): stable branches solid (a limit cycle of that
// amplitude), unstable ones dashed; folds (a stable and an unstable branch meet: hunting appears
// or ends there) as open diamonds on the branches, each labelled with its parameter value (beside
// the diamond, on the side away from the branches' run, kept inside the canvas); the brute-force
// orbit diagram as dots (the stick positions
// x in S1 after the transients), so that what continuation misses still shows; the model's
// current value of the parameter as a vertical marker. Clicking sets the parameter to the value
// under the pointer (rounded to 3 significant digits) through the model, one undo step; the
// marker can be dragged too (previewed while dragged, set on release: one step).
//
// Settings (controls above the plot): the parameter (any sweepable row), from, to, points and
// linear or logarithmic. Defaults follow the current value when the parameter is chosen (and at
// the first scene): 0.25x .. 4x, logarithmic, for a positive value, within the row's range when
// that allows; the row's range, linear, otherwise; 40 points. The sweep drawn is computed by the
// analysis controller (ui/window/analysis_controller.h): after a change of the model with "auto"
// on, on Run, and when the settings change.
#pragma once

#include "ui/scene/analysis_inputs.h"
#include "ui/views/frame/analysis_plot_view.h"

#include <optional>
#include <vector>

class QwtPlotCurve;
class QwtPlotItem;
class QwtPlotMarker;

namespace stickslip::ui {

class SweepView : public AnalysisPlotView {
    Q_OBJECT
public:
    static constexpr int defaultPoints = 40;
    static constexpr int grabTolerancePx = 6;  // a press this close to the current-value line drags it

    explicit SweepView(QWidget* parent = nullptr);

    QString viewName() const override { return QStringLiteral("sweep"); }
    QString viewTitle() const override { return QStringLiteral("Sweep (bifurcation diagram)"); }

    // The settings the controls show.
    struct Settings {
        const ParameterRow* row = nullptr;
        double from = 0.0, to = 1.0;
        int points = defaultPoints;
        bool logarithmic = false;
    };
    // The settings in force (what the next sweep computes).
    Settings settings() const { return settings_; }
    // The defaults for `row` around its value in `p`.
    static Settings defaultSettings(const ParameterRow* row, const Parameters& p);
    // Settings accepted by the controller (not typed): in force and in the controls; a new scene
    // keeps them.
    void showSettings(const Settings& s);
    // Why the controls cannot hold `s` ("from: "nan" is not a number"), empty when they can; the
    // controls are left as they were.
    QString formRefusal(const Settings& s);
    // What was typed (settingsEdited) is accepted: in force, the fields unmarked, the status
    // line cleared.
    void acceptEdit(const Settings& s);
    // What was typed is refused for `why`: the accepted settings back in the controls, the field
    // of core's `parameter` ("points", "log"; otherwise the one edited) marked, the reason in
    // the status line.
    void refuseEdit(const QString& why, const QString& parameter);
    // Settings not typed are refused: the accepted ones stay, the reason in the status line.
    void refuseSettings(const QString& why);

    // The job's inputs for the current scene and settings (nullopt without a scene).
    std::optional<SweepInputs> currentInputs() const;
    // Draws a sweep computed from `inputs` (finished, or cancelled).
    void showResult(const SweepResultPtr& result, const SweepInputs& inputs);
    // The result drawn (null before the first), and the inputs it was computed from.
    const SweepResultPtr& result() const { return result_; }
    // Results drawn since construction (each finished job of the current inputs adds one).
    int resultsShown() const { return resultsShown_; }

    bool resultCurrent() const override;
    bool hasResult() const override { return bool(result_); }

signals:
    // The controls were edited into `settings` (they parse; a chosen parameter brings its
    // defaults): the controller accepts (acceptEdit) or refuses them (refuseEdit).
    void settingsEdited(const stickslip::ui::SweepView::Settings& settings);

protected:
    void sceneArrived(const Scene& scene) override;
    void redraw() override;
    void clicked(QPointF plotPosition) override;
    // The current-value line is a handle: dragged, it previews the value; released, sets it.
    bool grabsAt(QPointF px) const override;
    void dragTo(QPointF plotPosition) override;
    void settingEdited(QWidget* which) override;
    QRectF dataBounds() const override { return bounds_; }
    bool boundsIncludeMargin() const override { return true; }
    QString plotTitle(const Scene& scene) const override;
    QString plotDetails(const Scene& scene) const override;

private:
    void replotNow();
    void updateMarker(const Scene& scene);
    void settingsToControls() { settingsToControls(settings_); }
    void settingsToControls(const Settings& s);
    // The controls parsed (numbers, a whole number of points); nullopt with the reason and the
    // field otherwise.
    std::optional<Settings> settingsFromControls(QString* why, QWidget** field) const;
    void updateAxisTitles();

    Settings settings_;
    bool settingsInitialised_ = false;
    SweepResultPtr result_;
    std::optional<SweepInputs> resultInputs_;
    int resultsShown_ = 0;
    QRectF bounds_;
    bool logAxis_ = false;
    QWidget* edited_ = nullptr;  // the control of the last settingsEdited

    QComboBox* param_ = nullptr;
    QLineEdit* from_ = nullptr;
    QLineEdit* to_ = nullptr;
    QLineEdit* points_ = nullptr;
    QCheckBox* log_ = nullptr;

    std::vector<QwtPlotCurve*> branchCurves_;  // pooled, one per run of equal stability
    QwtPlotCurve* stableLegend_ = nullptr;
    QwtPlotCurve* unstableLegend_ = nullptr;
    QwtPlotCurve* orbit_ = nullptr;
    QwtPlotCurve* settled_ = nullptr;   // columns whose orbit settles
    QwtPlotCurve* noReturn_ = nullptr;  // whose orbit does not return within the time limit
    QwtPlotCurve* leaves_ = nullptr;    // whose orbit diverges
    QwtPlotCurve* folds_ = nullptr;             // the fold diamonds (and their legend entry)
    std::vector<QwtPlotMarker*> foldLabels_;   // pooled, one label per fold
    QwtPlotMarker* marker_ = nullptr;
    QwtPlotItem* veil_ = nullptr;
};

}  // namespace stickslip::ui
