// The analysis views' background jobs: a sweep of the iteration map's fixed points
// (core/sweep.h continueFixedPoints) and a gain atlas (core/atlas.h gainAtlas), each run off the
// GUI thread by QtConcurrent, one job at a time per runner. Their inputs and results are the types
// of ui/scene/analysis_inputs.h; the analysis controller (ui/window/analysis_controller.h) starts
// them and hands what they deliver to the views.
//
// Contract
// - start() cancels the job in flight through its CancelToken (core checks it inside its loops)
//   and starts the new one. A job replaced this way is stale: nothing of it is ever delivered,
//   neither progress nor result (every delivery carries its generation and only the newest
//   generation's reaches the signals).
// - cancel() stops the job in flight at the user's request: what it computed so far is delivered
//   by `finished`, marked `cancelled` (an atlas keeps the cells it has; a sweep keeps nothing but
//   the flag, continueFixedPoints returns a partial result).
// - Progress comes at most at frame rate (progressIntervalMs), from a timer on the GUI thread that
//   reads what the worker threads have written under a mutex: `progress(done, total)` for both,
//   and for the atlas `cellsArrived(partial)`, a copy of the atlas with the cells computed so far
//   (the others Pending), for the view to draw each pending cell from its covering coarser cell.
// - The destructor cancels the job in flight and waits for it.
// - runSweepNow()/runAtlasNow() compute synchronously in the calling thread (the headless export
//   and the tests); they and the jobs compute exactly the same thing for the same inputs.
#pragma once

#include "ui/scene/analysis_inputs.h"

#include "core/atlas.h"
#include "core/sweep.h"

#include <QFuture>
#include <QObject>
#include <QTimer>

#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

namespace stickslip::ui {

SweepResult runSweepNow(const SweepInputs& in, const CancelToken& cancel = {});
AtlasResult runAtlasNow(const AtlasInputs& in, const CancelToken& cancel = {});

// What both runners share: the generation, the cancel flag, the frame-rate timer.
class AnalysisJob : public QObject {
    Q_OBJECT
public:
    static constexpr int progressIntervalMs = 33;  // about 30 frames a second

    explicit AnalysisJob(QObject* parent = nullptr);
    ~AnalysisJob() override;

    bool running() const { return running_; }
    // Increases with every start().
    unsigned long generation() const { return generation_; }
    // Jobs stopped before they finished because a newer one replaced them (stale).
    int replaced() const { return replaced_; }
    // The user's cancel: the job stops and its partial result is delivered marked cancelled.
    void cancel();
    // Drops the job in flight (its inputs are stale): cancelled, and nothing of it is delivered.
    void abandon();

signals:
    void started();
    // The job in flight ended without delivering (abandon()).
    void abandoned();
    // The job in flight ended (finished, cancelled or abandoned); running() is false.
    void ended();
    void progress(int done, int total);

protected:
    // Cancels (and forgets) the job in flight; returns the new generation's cancel flag.
    std::shared_ptr<std::atomic<bool>> beginNew();
    // Whether a delivery of generation `g` is still wanted.
    bool current(unsigned long g) const { return g == generation_; }
    void markFinished();
    virtual void poll() = 0;  // the timer's tick: deliver progress written by the workers

    // Every job started and not yet known to be finished (a replaced one runs on until it sees
    // its cancel flag); the destructor waits for all of them.
    void track(QFuture<void> future);
    std::vector<QFuture<void>> futures_;
    std::shared_ptr<std::atomic<bool>> cancelFlag_;
    unsigned long generation_ = 0;
    int replaced_ = 0;
    bool running_ = false;
    QTimer* timer_ = nullptr;
};

class SweepJob : public AnalysisJob {
    Q_OBJECT
public:
    using AnalysisJob::AnalysisJob;

    // Precondition: validate(in.parameters, in.options) (the controller refuses what core rejects).
    void start(const SweepInputs& in);

signals:
    void finished(const stickslip::ui::SweepResultPtr& result);

private:
    void poll() override;

    struct Shared {
        std::mutex mutex;
        int done = 0, total = 0;
        bool dirty = false;
    };
    std::shared_ptr<Shared> shared_;
};

class AtlasJob : public AnalysisJob {
    Q_OBJECT
public:
    using AnalysisJob::AnalysisJob;

    // Precondition: validate(in.parameters, in.options).
    void start(const AtlasInputs& in);

signals:
    // The cells computed so far (the rest Pending), at most at frame rate.
    void cellsArrived(const stickslip::ui::AtlasResultPtr& partial);
    void finished(const stickslip::ui::AtlasResultPtr& result);

private:
    void poll() override;

    struct Shared {
        std::mutex mutex;
        AtlasResult partial;
        int done = 0, total = 0;
        bool dirty = false;
    };
    std::shared_ptr<Shared> shared_;
};

}  // namespace stickslip::ui
