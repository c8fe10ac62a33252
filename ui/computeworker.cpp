#include "ui/computeworker.h"

#include "core/simulation.h"

#include <QElapsedTimer>
#include <QMutexLocker>

#include <exception>

namespace stickslip::ui {

// Every field: the structs' operator== (core/parameters.h) cannot forget one.
bool sameParameters(const Parameters& a, const Parameters& b) { return a == b; }

bool sameSimulation(const SimulationOptions& a, const SimulationOptions& b) { return a == b; }

bool sameMapOptions(const MapOptions& a, const MapOptions& b) {
    return a.from == b.from && a.to == b.to && a.points == b.points &&
           sameSimulation(a.simulation, b.simulation) &&
           a.findMapFixedPoints == b.findMapFixedPoints && a.threads == b.threads;
}

MapOptions mapOptionsFor(const ComputeRequest& request) {
    const Parameters& p = request.parameters;
    const MapOptions defaults = defaultMapOptions(p);
    MapOptions o = defaults;
    // The user's integrator and step apply to the map as well (RK4 step noise is part of the
    // lesson), the map keeps its own per-return time limit.
    o.simulation.integrator = request.simulation.integrator;
    o.simulation.step = request.simulation.step;
    if (request.mapPoints >= 3) o.points = request.mapPoints;
    o.threads = request.mapThreads < 1 ? 1 : request.mapThreads;
    if (validate(p, o)) {
        o = defaults;
        o.threads = request.mapThreads < 1 ? 1 : request.mapThreads;
    }
    return o;
}

namespace {

// Stage 1: trajectories and the linear analysis. False when cancelled.
bool computeTrajectories(const ComputeRequest& r, const CancelToken& cancel,
                         const Scene* previous, Scene& out) {
    out.parameters = r.parameters;
    out.simulation = r.simulation;
    out.initialState = r.initialState;
    out.launchedStarts = r.launchedStarts;
    out.cobwebStart = r.cobwebStart;
    out.paperCase = r.paperCase;
    out.generation = r.generation;

    const bool sameModel = previous && sameParameters(previous->parameters, r.parameters) &&
                           sameSimulation(previous->simulation, r.simulation);

    if (sameModel && previous->initialState == r.initialState) {
        out.main = previous->main;
    } else {
        out.main = simulate(r.parameters, r.initialState, r.simulation, cancel);
        if (cancel.cancelled()) return false;
    }

    out.launched.clear();
    out.launched.reserve(r.launchedStarts.size());
    for (std::size_t i = 0; i < r.launchedStarts.size(); ++i) {
        const State& z0 = r.launchedStarts[i];
        if (sameModel && i < previous->launchedStarts.size() &&
            i < previous->launched.size() && previous->launchedStarts[i] == z0) {
            out.launched.push_back(previous->launched[i]);
            continue;
        }
        out.launched.push_back(simulate(r.parameters, z0, r.simulation, cancel));
        if (cancel.cancelled()) return false;
    }

    if (previous && sameParameters(previous->parameters, r.parameters)) {
        out.linear = previous->linear;
        out.linearViscous = previous->linearViscous;
    } else {
        out.linear = analyseLinear(r.parameters, false);
        out.linearViscous = analyseLinear(r.parameters, true);
    }
    return true;
}

// Whether the request wants a map and core can compute one for its parameters.
bool mapApplies(const ComputeRequest& r) {
    return r.wantMap && !validate(r.parameters, mapOptionsFor(r));
}

// A map of `previous` that is still right for this request, if any.
const MapResult* reusableMap(const ComputeRequest& r, const Scene* previous) {
    if (!previous || !previous->map) return nullptr;
    const MapResult& m = *previous->map;
    if (m.cancelled || !sameParameters(m.parameters, r.parameters)) return nullptr;
    MapOptions wanted = mapOptionsFor(r);
    MapOptions had = m.options;
    // The thread count does not change the result.
    wanted.threads = had.threads;
    return sameMapOptions(wanted, had) ? &m : nullptr;
}

// Stage 2: the iteration map. False when cancelled.
bool computeMap(const ComputeRequest& r, const CancelToken& cancel, const Scene* previous,
                Scene& out) {
    if (const MapResult* reuse = reusableMap(r, previous)) {
        out.map = *reuse;
        return true;
    }
    if (!mapApplies(r)) {
        out.map.reset();  // not wanted, or no map for these parameters (PD control, K_i = 0)
        return true;
    }
    MapResult result = iterationMap(r.parameters, mapOptionsFor(r), cancel);
    if (result.cancelled || cancel.cancelled()) return false;
    out.map = std::move(result);
    return true;
}

}  // namespace

ScenePtr computeScene(const ComputeRequest& request, const CancelToken& cancel,
                      const Scene* previous) {
    auto scene = std::make_shared<Scene>();
    if (!computeTrajectories(request, cancel, previous, *scene)) return nullptr;
    if (!computeMap(request, cancel, previous, *scene)) return nullptr;
    return scene;
}

// ---------------------------------------------------------------------------------------------

ComputeWorker::ComputeWorker(QObject* parent) : QObject(parent) {
    qRegisterMetaType<stickslip::ui::ScenePtr>("stickslip::ui::ScenePtr");
    thread_.reset(QThread::create([this] { run(); }));
    thread_->setObjectName(QStringLiteral("stickslip-compute"));
    thread_->start(QThread::LowPriority);
}

ComputeWorker::~ComputeWorker() {
    {
        QMutexLocker lock(&mutex_);
        quit_ = true;
        pending_.reset();
        if (inFlightCancel_) inFlightCancel_->store(true);
        wake_.wakeOne();
    }
    thread_->wait();
}

void ComputeWorker::submit(const ComputeRequest& request) {
    QMutexLocker lock(&mutex_);
    pending_ = request;
    if (inFlightCancel_) inFlightCancel_->store(true);
    wake_.wakeOne();
}

void ComputeWorker::cancelAll() {
    QMutexLocker lock(&mutex_);
    pending_.reset();
    if (inFlightCancel_) inFlightCancel_->store(true);
}

void ComputeWorker::run() {
    // The last scene this thread delivered complete: its results are reused where a request
    // shares inputs with it (a click that launches one more trajectory recomputes only that one).
    ScenePtr last;
    for (;;) {
        ComputeRequest request;
        std::shared_ptr<std::atomic<bool>> cancelFlag;
        {
            QMutexLocker lock(&mutex_);
            while (!quit_ && !pending_) wake_.wait(&mutex_);
            if (quit_) return;
            request = std::move(*pending_);
            pending_.reset();
            cancelFlag = std::make_shared<std::atomic<bool>>(false);
            inFlightCancel_ = cancelFlag;
        }
        ++started_;
        const CancelToken cancel(cancelFlag.get());
        QElapsedTimer clock;
        clock.start();
        try {
            auto scene = std::make_shared<Scene>();
            bool ok = computeTrajectories(request, cancel, last.get(), *scene);
            const bool mapToCompute = ok && mapApplies(request) && !reusableMap(request, last.get());
            if (mapToCompute) {
                // The map takes longest: the trajectories go first, with the previous map
                // (views can tell it is old: its parameters differ from the scene's), and the
                // GUI thread draws them while this thread computes the map.
                auto partial = std::make_shared<Scene>(*scene);
                if (last && last->map) partial->map = last->map;
                if (!cancel.cancelled())
                    emit sceneReady(partial, false, double(clock.nsecsElapsed()) / 1e6);
            }
            if (ok) ok = computeMap(request, cancel, last.get(), *scene);
            if (ok && !cancel.cancelled()) {
                last = scene;
                ++delivered_;
                emit sceneReady(scene, true, double(clock.nsecsElapsed()) / 1e6);
            } else {
                ++cancelled_;
            }
        } catch (const std::exception& e) {
            emit failed(request.generation, QString::fromStdString(e.what()));
        } catch (...) {
            emit failed(request.generation, QStringLiteral("unknown error in the computation"));
        }
        QMutexLocker lock(&mutex_);
        if (inFlightCancel_ == cancelFlag) inFlightCancel_.reset();
    }
}

}  // namespace stickslip::ui
