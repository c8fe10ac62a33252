// AnalysisController: what computes the sweep and the gain atlas, so that their views
// (ui/views/analysis/) only draw. For every view attached it owns one job
// (ui/compute/analysis_jobs.h) and answers the view's requests:
//
// - Inputs: the view's scene and settings (its currentInputs()). Core's validate() decides: a
//   refused input is said on the plot (the view's reason: "No sweep for these parameters", PD
//   control), a refused setting in its field (the view's refuseEdit), and no job starts.
// - Run starts a job for the current inputs, cancelling the one in flight; Cancel stops it and its
//   partial result is drawn, marked cancelled. Settings edited and accepted run at once.
// - Re-running: when a new scene changes the job's inputs, the job in flight is abandoned at once
//   (stale: its result never shows) and, with the view's "auto" on (the default), a new one
//   starts after rerunDelayMs without further change (a dragged slider is one run), while the
//   view is shown (a view behind a tab runs when it is raised).
// - Delivery: the job's start and end, its progress, the atlas's cells as they arrive and the
//   final result go to the view that asked (setJobRunning, showProgress, showPartial, showResult);
//   nothing of a stale job is delivered.
// - Clicks: the view's valuesRequested(keys, values) are set on the model together through
//   ExplorerModel::setParameters (one accepted change, so one undo step).
// - A view destroyed while its job runs: the job is cancelled and waited for, nothing is
//   delivered. Destroying the controller does the same for every view.
//
// runToCompletion() computes the current inputs in the calling thread and draws the result: the
// headless export and the tests. It and the jobs compute the same thing for the same inputs.
#pragma once

#include "ui/views/analysis/atlas_view.h"
#include "ui/views/analysis/sweep_view.h"

#include <QObject>
#include <QPointer>

#include <map>
#include <memory>

namespace stickslip::ui {

class AnalysisJob;
class AnalysisPlotView;
class ExplorerModel;
class View;

class AnalysisController : public QObject {
    Q_OBJECT
public:
    // After the last change of the model, the wait before "auto" re-runs.
    static constexpr int rerunDelayMs = 700;

    // `model` (not owned, may be null) receives the views' value requests.
    explicit AnalysisController(ExplorerModel* model = nullptr, QObject* parent = nullptr);
    ~AnalysisController() override;

    // Takes charge of a sweep or atlas view: true when it is one (attached once however often
    // asked), false for any other view. The view's scene, when it has one, is not run here:
    // the next scene, Run or a change of settings is.
    bool attach(View* view);
    // Lets the view go: its job is cancelled and waited for, its requests reach nothing.
    void detach(View* view);
    bool attached(const View* view) const;

    // Starts the job for the view's current scene and settings (cancelling any in flight); false
    // when there is no scene (said in the status line) or core refuses the inputs (said on the
    // plot), or the view is not attached.
    bool run(AnalysisPlotView* view);
    // Computes the current inputs in the calling thread and draws the result; false as run().
    bool runToCompletion(AnalysisPlotView* view);
    // The user's cancel: the job stops, what it computed is drawn marked as cancelled.
    void cancel(AnalysisPlotView* view);
    bool jobRunning(const AnalysisPlotView* view) const;
    // The view's job (null when the view is not attached), for its counts.
    const AnalysisJob* job(const AnalysisPlotView* view) const;

    // New settings for the view, as if typed: refused ones (that its controls cannot hold or
    // core rejects) are said in its status line and false returned; accepted ones are drawn and,
    // when the result is not of them, run.
    bool setSettings(SweepView* view, const SweepView::Settings& settings);
    bool setSettings(AtlasView* view, const AtlasView::Settings& settings);

private:
    class Binding;
    template <class ViewT, class JobT>
    class ViewBinding;
    Binding* binding(const View* view) const;
    void setParameters(const QStringList& keys, const QList<double>& values);

    QPointer<ExplorerModel> model_;
    std::map<const View*, std::unique_ptr<Binding>> bindings_;
};

}  // namespace stickslip::ui
