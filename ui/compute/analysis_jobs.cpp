// ui/compute/analysis_jobs.h: the sweep and atlas jobs on QtConcurrent, the newest generation delivered.
#include "ui/compute/analysis_jobs.h"

#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

namespace stickslip::ui {

SweepResult runSweepNow(const SweepInputs& in, const CancelToken& cancel) {
    return continueFixedPoints(in.parameters, in.options, cancel);
}

AtlasResult runAtlasNow(const AtlasInputs& in, const CancelToken& cancel) {
    return gainAtlas(in.parameters, in.options, {}, cancel);
}

// ---- AnalysisJob ------------------------------------------------------------------------------

AnalysisJob::AnalysisJob(QObject* parent) : QObject(parent) {
    timer_ = new QTimer(this);
    timer_->setInterval(progressIntervalMs);
    connect(timer_, &QTimer::timeout, this, [this] { poll(); });
}

AnalysisJob::~AnalysisJob() {
    if (cancelFlag_) cancelFlag_->store(true);
    for (QFuture<void>& f : futures_) f.waitForFinished();
}

void AnalysisJob::track(QFuture<void> future) {
    futures_.erase(std::remove_if(futures_.begin(), futures_.end(),
                                  [](const QFuture<void>& f) { return f.isFinished(); }),
                   futures_.end());
    futures_.push_back(std::move(future));
}

std::shared_ptr<std::atomic<bool>> AnalysisJob::beginNew() {
    if (cancelFlag_) cancelFlag_->store(true);
    if (running_) ++replaced_;
    ++generation_;
    cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
    running_ = true;
    timer_->start();
    emit started();
    return cancelFlag_;
}

void AnalysisJob::cancel() {
    if (running_ && cancelFlag_) cancelFlag_->store(true);
}

void AnalysisJob::abandon() {
    if (!running_) return;
    if (cancelFlag_) cancelFlag_->store(true);
    ++replaced_;
    ++generation_;
    markFinished();
    emit abandoned();
}

void AnalysisJob::markFinished() {
    running_ = false;
    timer_->stop();
    emit ended();
}

// ---- SweepJob ---------------------------------------------------------------------------------

void SweepJob::start(const SweepInputs& in) {
    const std::shared_ptr<std::atomic<bool>> flag = beginNew();
    const unsigned long g = generation_;
    auto shared = std::make_shared<Shared>();
    shared->total = in.options.points;
    shared_ = shared;
    track(QtConcurrent::run([this, in, flag, shared, g] {
        const CancelToken cancel(flag.get());
        auto result = std::make_shared<SweepResult>();
        try {
            *result = continueFixedPoints(in.parameters, in.options, cancel, [shared](int done, int total) {
                std::lock_guard<std::mutex> lock(shared->mutex);
                shared->done = done;
                shared->total = total;
                shared->dirty = true;
            });
        } catch (const std::exception&) {
            // The controller validated the inputs; an exception here is a programming error. What
            // was computed is dropped and the job ends as cancelled.
            result->parameters = in.parameters;
            result->options = in.options;
            result->cancelled = true;
        }
        SweepResultPtr done = result;
        QMetaObject::invokeMethod(this, [this, done, g] {
            if (!current(g)) return;
            poll();
            markFinished();
            emit finished(done);
        }, Qt::QueuedConnection);
    }));
}

void SweepJob::poll() {
    if (!shared_) return;
    int done = 0, total = 0;
    {
        std::lock_guard<std::mutex> lock(shared_->mutex);
        if (!shared_->dirty) return;
        shared_->dirty = false;
        done = shared_->done;
        total = shared_->total;
    }
    emit progress(done, total);
}

// ---- AtlasJob ---------------------------------------------------------------------------------

void AtlasJob::start(const AtlasInputs& in) {
    const std::shared_ptr<std::atomic<bool>> flag = beginNew();
    const unsigned long g = generation_;
    auto shared = std::make_shared<Shared>();
    shared->partial.parameters = in.parameters;
    shared->partial.options = in.options;
    shared->total = in.options.x.cells * in.options.y.cells;
    shared->partial.cells.assign(static_cast<std::size_t>(shared->total), AtlasCell{});
    shared->partial.routhHurwitz = routhHurwitzBoundary(in.parameters, in.options.x, in.options.y);
    shared_ = shared;
    track(QtConcurrent::run([this, in, flag, shared, g] {
        const CancelToken cancel(flag.get());
        auto result = std::make_shared<AtlasResult>();
        try {
            *result = gainAtlas(in.parameters, in.options,
                                [shared](int cell, const AtlasCell& c, int done, int total) {
                                    // Called serialised by gainAtlas's own mutex.
                                    std::lock_guard<std::mutex> lock(shared->mutex);
                                    shared->partial.cells[static_cast<std::size_t>(cell)] = c;
                                    shared->partial.computed = done;
                                    shared->done = done;
                                    shared->total = total;
                                    shared->dirty = true;
                                },
                                cancel);
        } catch (const std::exception&) {
            std::lock_guard<std::mutex> lock(shared->mutex);
            *result = shared->partial;
            result->cancelled = true;
        }
        AtlasResultPtr done = result;
        QMetaObject::invokeMethod(this, [this, done, g] {
            if (!current(g)) return;
            markFinished();
            emit progress(done->computed, done->options.x.cells * done->options.y.cells);
            emit finished(done);
        }, Qt::QueuedConnection);
    }));
}

void AtlasJob::poll() {
    if (!shared_) return;
    AtlasResultPtr partial;
    int done = 0, total = 0;
    {
        std::lock_guard<std::mutex> lock(shared_->mutex);
        if (!shared_->dirty) return;
        shared_->dirty = false;
        partial = std::make_shared<AtlasResult>(shared_->partial);
        done = shared_->done;
        total = shared_->total;
    }
    emit progress(done, total);
    emit cellsArrived(partial);
}

}  // namespace stickslip::ui
