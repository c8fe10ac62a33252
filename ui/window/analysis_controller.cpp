// ui/window/analysis_controller.h: the sweep's and the atlas's jobs, started, re-run and delivered
// here, drawn by their views.
#include "ui/window/analysis_controller.h"

#include "ui/compute/analysis_jobs.h"
#include "ui/model/explorer_model.h"

#include "core/parameter_table.h"
#include "core/sweep.h"

#include <QTimer>

#include <optional>
#include <type_traits>

namespace stickslip::ui {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

SweepResultPtr computeNow(const SweepInputs& in) { return std::make_shared<const SweepResult>(runSweepNow(in)); }
AtlasResultPtr computeNow(const AtlasInputs& in) { return std::make_shared<const AtlasResult>(runAtlasNow(in)); }
bool sameInputs(const SweepInputs& a, const SweepInputs& b) { return sameSweepInputs(a, b); }
bool sameInputs(const AtlasInputs& a, const AtlasInputs& b) { return sameAtlasInputs(a, b); }

// Core's word on a sweep's settings (the model's parameters are checked when it runs: PID control
// is not a setting of the sweep).
std::optional<ValidationError> settingsRefusal(const SweepView& view, const SweepView::Settings& s) {
    SweepOptions o = defaultSweepOptions();
    o.row = s.row;
    o.from = s.from;
    o.to = s.to;
    o.points = s.points;
    o.logarithmic = s.logarithmic;
    Parameters p = view.scene() ? view.scene()->parameters : Parameters{};
    p.control = Control::PID;
    return validate(p, o);
}

// Core's word on an atlas's axes: what it says of the axes and the cells (a refusal of the model's
// parameters is said on the plot when it runs).
std::optional<ValidationError> settingsRefusal(const AtlasView& view, const AtlasView::Settings& s) {
    const Parameters p = view.scene() ? view.scene()->parameters : Parameters{};
    AtlasOptions o = defaultAtlasOptions(p);
    o.x = s.x;
    o.y = s.y;
    if (auto e = validate(p, o))
        if (e->parameter == "x" || e->parameter == "y" || e->parameter == "cells") return e;
    return std::nullopt;
}

}  // namespace

// One view's job, re-run timer and connections. A QObject without signals of its own: the
// context of every connection made for the view, so that deleting it disconnects them all.
class AnalysisController::Binding : public QObject {
public:
    Binding(AnalysisController* owner, AnalysisPlotView* view, AnalysisJob* job) : view_(view), job_(job) {
        job_->setParent(this);
        rerun_ = new QTimer(this);
        rerun_->setSingleShot(true);
        rerun_->setInterval(rerunDelayMs);
        connect(rerun_, &QTimer::timeout, this, [this] {
            if (!view_->isVisible()) {
                pendingRun_ = true;  // run when shown
                return;
            }
            run();
        });

        connect(view_, &AnalysisPlotView::runRequested, this, [this] { run(); });
        connect(view_, &AnalysisPlotView::cancelRequested, this, [this] { cancel(); });
        connect(view_, &AnalysisPlotView::autoRunToggled, this, [this](bool on) {
            if (on) maybeSchedule();
        });
        connect(view_, &AnalysisPlotView::sceneReceived, this, [this] { sceneReceived(); });
        connect(view_, &AnalysisPlotView::viewShown, this, [this] {
            if (!pendingRun_) return;
            pendingRun_ = false;
            if (view_->autoRun() && !view_->resultCurrent() && !job_->running()) rerun_->start();
        });
        connect(view_, &AnalysisPlotView::valuesRequested, this,
                [owner](const QStringList& keys, const QList<double>& values) { owner->setParameters(keys, values); });

        connect(job_, &AnalysisJob::started, this, [this] { view_->setJobRunning(true); });
        connect(job_, &AnalysisJob::ended, this, [this] { view_->setJobRunning(false); });
        connect(job_, &AnalysisJob::progress, this, [this](int done, int total) { view_->showProgress(done, total); });

        view_->setAutoRunDelay(rerunDelayMs);
        view_->setJobRunning(job_->running());
    }
    // The job goes first: it cancels the computation in flight and waits for it, and nothing of
    // it is delivered (its queued deliveries go with it).
    ~Binding() override { delete job_; }

    AnalysisPlotView* view() const { return view_; }
    AnalysisJob* job() const { return job_; }

    // Starts the job for the view's current inputs; false, with the reason said, when there are
    // none or core refuses them.
    virtual bool run() = 0;
    virtual bool runToCompletion() = 0;
    // Whether the job in flight computes the view's current inputs.
    virtual bool jobCurrent() const = 0;
    // The view's reason: why core refuses its current inputs (empty when it accepts them); left
    // as it is without inputs.
    virtual void updateReason() = 0;

    void cancel() { job_->cancel(); }
    // The job in flight no longer matches the inputs: dropped.
    void abandon() { job_->abandon(); }

    // Accepted settings changed: the stale job dropped, the new inputs run at once.
    void settingsChanged() {
        if (job_->running() && !jobCurrent()) abandon();
        if (view_->scene() && !view_->resultCurrent()) run();
    }

protected:
    AnalysisPlotView* view_;
    AnalysisJob* job_;

private:
    // Before the view draws a new scene: a job of other inputs is no longer coming, the reason
    // is the new inputs', and "auto" waits for the model to stand still.
    void sceneReceived() {
        if (job_->running() && !jobCurrent()) abandon();
        updateReason();
        maybeSchedule();
    }

    void maybeSchedule() {
        if (!view_->scene() || !view_->autoRun()) return;
        if (view_->resultCurrent() || (job_->running() && jobCurrent())) {
            rerun_->stop();
            pendingRun_ = false;
            return;
        }
        rerun_->start();
    }

    QTimer* rerun_ = nullptr;
    bool pendingRun_ = false;
};

// The binding of one kind of view (SweepView with a SweepJob, AtlasView with an AtlasJob): its
// inputs, its results and its settings.
template <class ViewT, class JobT>
class AnalysisController::ViewBinding : public Binding {
public:
    using Settings = typename ViewT::Settings;
    using Inputs = std::decay_t<decltype(*std::declval<const ViewT&>().currentInputs())>;
    using ResultPtr = std::decay_t<decltype(std::declval<const ViewT&>().result())>;

    ViewBinding(AnalysisController* owner, ViewT* view) : Binding(owner, view, new JobT()), typed_(view) {
        auto* job = static_cast<JobT*>(job_);
        connect(job, &JobT::finished, this, [this](const ResultPtr& result) {
            if (jobInputs_) typed_->showResult(result, *jobInputs_);
        });
        if constexpr (std::is_same_v<JobT, AtlasJob>)
            connect(job, &AtlasJob::cellsArrived, this, [this](const AtlasResultPtr& partial) {
                if (jobInputs_) typed_->showPartial(partial, *jobInputs_);
            });
        connect(view, &ViewT::settingsEdited, this, [this](const Settings& s) { edited(s); });
    }

    bool run() override {
        const std::optional<Inputs> in = typed_->currentInputs();
        if (!in) {
            view_->setStatus(AnalysisController::tr("No model yet"), true);
            return false;
        }
        if (const auto e = validate(in->parameters, in->options)) {
            abandon();
            view_->setReason(qs(e->message));
            view_->redrawNow();
            return false;
        }
        view_->setReason(QString());
        jobInputs_ = in;
        static_cast<JobT*>(job_)->start(*in);
        return true;
    }

    bool runToCompletion() override {
        const std::optional<Inputs> in = typed_->currentInputs();
        if (!in) return false;
        if (const auto e = validate(in->parameters, in->options)) {
            view_->setReason(qs(e->message));
            view_->redrawNow();
            return false;
        }
        abandon();
        view_->setReason(QString());
        typed_->showResult(computeNow(*in), *in);
        return true;
    }

    bool jobCurrent() const override {
        const std::optional<Inputs> in = typed_->currentInputs();
        return jobInputs_ && in && sameInputs(*jobInputs_, *in);
    }

    void updateReason() override {
        if (const std::optional<Inputs> in = typed_->currentInputs()) {
            const auto e = validate(in->parameters, in->options);
            view_->setReason(e ? qs(e->message) : QString());
        }
    }

    // Settings not typed: what the controls cannot hold or core refuses is refused in the view.
    bool setSettings(const Settings& s) {
        QString why = typed_->formRefusal(s);
        if (why.isEmpty())
            if (const auto e = settingsRefusal(*typed_, s)) why = qs(e->message);
        if (!why.isEmpty()) {
            typed_->refuseSettings(why);
            return false;
        }
        typed_->showSettings(s);
        settingsChanged();
        view_->refresh();  // texts, items and the axes fitted to the new settings
        return true;
    }

private:
    // Settings typed in the view (they parse): core's refusal said where typed, or accepted and run.
    void edited(const Settings& s) {
        if (const auto e = settingsRefusal(*typed_, s)) {
            typed_->refuseEdit(qs(e->message), qs(e->parameter));
            return;
        }
        typed_->acceptEdit(s);
        settingsChanged();
        view_->refresh();  // texts, items and the axes fitted to the new settings
    }

    ViewT* typed_;
    std::optional<Inputs> jobInputs_;  // what the job in flight (or the last one) computes
};

AnalysisController::AnalysisController(ExplorerModel* model, QObject* parent) : QObject(parent), model_(model) {}

// The jobs cancelled and waited for before anything else of the controller goes.
AnalysisController::~AnalysisController() { bindings_.clear(); }

bool AnalysisController::attach(View* view) {
    if (!view) return false;
    if (bindings_.count(view)) return true;
    std::unique_ptr<Binding> b;
    if (auto* sweep = qobject_cast<SweepView*>(view))
        b = std::make_unique<ViewBinding<SweepView, SweepJob>>(this, sweep);
    else if (auto* atlas = qobject_cast<AtlasView*>(view))
        b = std::make_unique<ViewBinding<AtlasView, AtlasJob>>(this, atlas);
    else
        return false;
    // A view destroyed goes with its binding; its job delivers nothing to it.
    const View* key = view;
    connect(view, &QObject::destroyed, b.get(), [this, key] { bindings_.erase(key); });
    bindings_[key] = std::move(b);
    return true;
}

void AnalysisController::detach(View* view) {
    auto it = bindings_.find(view);
    if (it == bindings_.end()) return;
    AnalysisPlotView* v = it->second->view();
    const bool running = it->second->job()->running();
    bindings_.erase(it);
    if (running) v->setJobRunning(false);
}

bool AnalysisController::attached(const View* view) const { return bindings_.count(view) > 0; }

AnalysisController::Binding* AnalysisController::binding(const View* view) const {
    auto it = bindings_.find(view);
    return it == bindings_.end() ? nullptr : it->second.get();
}

bool AnalysisController::run(AnalysisPlotView* view) {
    Binding* b = binding(view);
    return b && b->run();
}

bool AnalysisController::runToCompletion(AnalysisPlotView* view) {
    Binding* b = binding(view);
    return b && b->runToCompletion();
}

void AnalysisController::cancel(AnalysisPlotView* view) {
    if (Binding* b = binding(view)) b->cancel();
}

bool AnalysisController::jobRunning(const AnalysisPlotView* view) const {
    const Binding* b = binding(view);
    return b && b->job()->running();
}

const AnalysisJob* AnalysisController::job(const AnalysisPlotView* view) const {
    const Binding* b = binding(view);
    return b ? b->job() : nullptr;
}

bool AnalysisController::setSettings(SweepView* view, const SweepView::Settings& settings) {
    auto* b = dynamic_cast<ViewBinding<SweepView, SweepJob>*>(binding(view));
    return b && b->setSettings(settings);
}

bool AnalysisController::setSettings(AtlasView* view, const AtlasView::Settings& settings) {
    auto* b = dynamic_cast<ViewBinding<AtlasView, AtlasJob>*>(binding(view));
    return b && b->setSettings(settings);
}

void AnalysisController::setParameters(const QStringList& keys, const QList<double>& values) {
    if (!model_) return;
    Parameters p = model_->parameters();
    SimulationOptions o = model_->simulation();
    for (int i = 0; i < keys.size() && i < values.size(); ++i)
        if (const ParameterRow* row = findSweepRow(keys[i].toStdString())) row->set(p, o, values[i]);
    model_->setParameters(p);  // one accepted change: one undo step
}

}  // namespace stickslip::ui
