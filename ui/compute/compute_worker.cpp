#include "ui/compute/compute_worker.h"

#include "core/display_trajectory.h"
#include "core/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>

#include <QElapsedTimer>
#include <QMutexLocker>
#include <QTimer>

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

// The extent of one trajectory in the three planes (every sample; a decimated one has at most
// displaySampleBudget plus its mode changes).
struct Extent {
    PlaneBounds xv, yx, yv;
    double speed = 0.0;
    double xMax = 0.0;
};

Extent extentOf(const Trajectory& t) {
    Extent e;
    const std::size_t n = t.size();
    double yLo = INFINITY, yHi = -INFINITY, xLo = INFINITY, xHi = -INFINITY, vLo = INFINITY, vHi = -INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
        const double y = t.y[i], x = t.x[i], v = t.v[i];
        if (!std::isfinite(y) || !std::isfinite(x) || !std::isfinite(v)) continue;
        yLo = std::min(yLo, y);
        yHi = std::max(yHi, y);
        xLo = std::min(xLo, x);
        xHi = std::max(xHi, x);
        vLo = std::min(vLo, v);
        vHi = std::max(vHi, v);
    }
    if (xLo <= xHi) {
        e.xv.include(xLo, vLo);
        e.xv.include(xHi, vHi);
        e.yx.include(yLo, xLo);
        e.yx.include(yHi, xHi);
        e.yv.include(yLo, vLo);
        e.yv.include(yHi, vHi);
        e.speed = std::max(std::abs(vLo), std::abs(vHi));
        e.xMax = std::max(std::abs(xLo), std::abs(xHi));
    }
    return e;
}

SceneGeometry geometryOf(const Parameters& p, const State& z0, double xMax) {
    SceneGeometry g;
    g.pid = p.control == Control::PID;
    g.stickingBand = g.pid && p.Ki > 0.0;
    g.ePD = equilibriumSetPD(p);  // eq. (8)
    if (g.stickingBand) {
        g.ePID = equilibriumSetPID(p);  // eq. (9)
        g.bandRatio = p.Kp / p.Ki;       // eq. (10)
    } else if (!g.pid) {
        g.noBandReason = "PD control: no integral term, so no sticking band S (eq. 10); y = \u222Bx dt "
                         "is only recorded";
    } else {
        g.noBandReason = "K_i = 0: without the integral term there is no sticking band S (eq. 10)";
    }
    g.initialRegion = classify(p, z0);
    if (g.stickingBand && (g.initialRegion == Region::S1 || g.initialRegion == Region::S2))
        g.breakFreeTime = breakFreeTime(p, z0);
    if (!(xMax > 0.0)) xMax = std::max(std::abs(z0[1]), 0.5 * p.Fs / std::max(p.Kp, 1e-12));
    g.labelX = 1.12 * xMax;
    return g;
}

// Bounds of the planes: the motion, the starts and the paper's sets.
void planeBounds(const std::vector<Extent>& extents, const std::vector<State>& starts, Scene& s) {
    s.boundsXV = s.boundsYX = s.boundsYV = {};
    s.largestSpeed = 0.0;
    for (const Extent& e : extents) {
        s.boundsXV.include(e.xv);
        s.boundsYX.include(e.yx);
        s.boundsYV.include(e.yv);
        s.largestSpeed = std::max(s.largestSpeed, e.speed);
    }
    for (const State& z : starts) {
        s.boundsXV.include(z[1], z[2]);
        s.boundsYX.include(z[0], z[1]);
        s.boundsYV.include(z[0], z[2]);
    }
    const SceneGeometry& g = s.geometry;
    if (!g.pid && std::isfinite(g.ePD.lo) && std::isfinite(g.ePD.hi)) {
        s.boundsXV.include(g.ePD.lo, 0.0);
        s.boundsXV.include(g.ePD.hi, 0.0);
    }
    if (g.stickingBand) {
        s.boundsYX.include(g.ePID.lo, 0.0);
        s.boundsYX.include(g.ePID.hi, 0.0);
        // The S1 and S2 labels on the band's centre line.
        const double r = g.bandRatio, xl = g.labelX;
        s.boundsYX.include(-r * xl, 1.04 * xl);
        s.boundsYX.include(r * xl, -1.04 * xl);
        s.boundsYV.include(g.ePID.lo, 0.0);
        s.boundsYV.include(g.ePID.hi, 0.0);
    }
}

}  // namespace

bool computeMotion(const ComputeRequest& r, const CancelToken& cancel, const Scene* previous,
                   Scene& out) {
    out.parameters = r.parameters;
    out.simulation = r.simulation;
    out.initialState = r.initialState;
    out.launchedStarts = r.launchedStarts;
    out.cobwebStart = r.cobwebStart;
    out.paperCase = r.paperCase;
    out.generation = r.generation;
    out.reference = r.reference;
    out.referenceSummary = r.referenceSummary;
    out.showCycle = r.showCycle;

    const bool sameModel = previous && sameParameters(previous->parameters, r.parameters) &&
                           sameSimulation(previous->simulation, r.simulation);
    auto run = [&](const State& z0) {
        return std::make_shared<const Trajectory>(
            simulateForDisplay(r.parameters, z0, r.simulation, cancel));
    };

    if (sameModel && previous->initialState == r.initialState) {
        out.main = previous->main;
    } else {
        out.main = run(r.initialState);
        if (cancel.cancelled()) return false;
    }

    out.launched.clear();
    out.launched.reserve(r.launchedStarts.size());
    for (std::size_t i = 0; i < r.launchedStarts.size(); ++i) {
        const State& z0 = r.launchedStarts[i];
        if (sameModel && i < previous->launchedStarts.size() && i < previous->launched.size() &&
            previous->launchedStarts[i] == z0) {
            out.launched.push_back(previous->launched[i]);
            continue;
        }
        out.launched.push_back(run(z0));
        if (cancel.cancelled()) return false;
    }

    const std::size_t expected = expectedSamples(r.simulation);
    out.decimatedSamples = 0;
    std::vector<Extent> extents;
    extents.reserve(1 + out.launched.size());
    for (const Trajectory* t : out.trajectories()) {
        extents.push_back(extentOf(*t));
        if (t->size() < expected && t->stopReason == StopReason::EndTime)
            out.decimatedSamples += expected - t->size();
    }

    if (previous && sameParameters(previous->parameters, r.parameters)) {
        out.linear = previous->linear;
        out.linearViscous = previous->linearViscous;
    } else {
        out.linear = analyseLinear(r.parameters, false);
        out.linearViscous = analyseLinear(r.parameters, true);
    }

    out.geometry = geometryOf(r.parameters, r.initialState, extents.front().xMax);
    std::vector<State> starts = r.launchedStarts;
    starts.push_back(r.initialState);
    planeBounds(extents, starts, out);
    out.friction = frictionCurve(r.parameters, out.largestSpeed);

    // The direction field over the (x, v) bounds with the views' margin, at the initial y.
    PlaneBounds b = out.boundsXV;
    if (b.valid) {
        const double mx = std::max(0.08 * (b.xHi - b.xLo), 1e-3);
        const double mv = std::max(0.08 * (b.yHi - b.yLo), 1e-3);
        out.directionField = directionField(r.parameters, r.initialState[0], b.xLo - mx, b.xHi + mx,
                                            b.yLo - mv, b.yHi + mv, directionFieldColumns,
                                            directionFieldRows);
    }
    return true;
}

std::string mapUnavailableReason(const ComputeRequest& r) {
    if (auto e = validate(r.parameters, mapOptionsFor(r))) return e->message;
    return {};
}

namespace {

// Whether the request wants a map and core can compute one for its parameters.
bool mapApplies(const ComputeRequest& r) {
    return r.wantMap && !validate(r.parameters, mapOptionsFor(r));
}

// A map of `previous` that is still right for this request, if any.
const MapResult* reusableMap(const ComputeRequest& r, const Scene* previous) {
    if (!previous || !previous->map || previous->mapStatus != MapStatus::Ready) return nullptr;
    const MapResult& m = *previous->map;
    if (m.cancelled || !sameParameters(m.parameters, r.parameters)) return nullptr;
    MapOptions wanted = mapOptionsFor(r);
    MapOptions had = m.options;
    // The thread count does not change the result.
    wanted.threads = had.threads;
    return sameMapOptions(wanted, had) ? &m : nullptr;
}

// The cobweb and the bounds of the map (the points, the cobweb, the fixed points and the fit's
// fixed point with its error bar; the same range on both axes, so the diagonal is the diagonal).
void finishMapSection(Scene& s) {
    s.cobweb = {};
    s.boundsMap = {};
    if (!s.map) {
        const double upper = defaultMapOptions(s.parameters).to;
        s.boundsMap.include(0.0, 0.0);
        s.boundsMap.include(upper, upper);
        return;
    }
    const MapResult& m = *s.map;
    s.cobweb = cobweb(m, s.cobwebStart);
    double lo = m.options.from, hi = m.options.to;
    for (const MapPoint& mp : m.points)
        if (mp.returned && std::isfinite(mp.next)) {
            lo = std::min({lo, mp.x, mp.next});
            hi = std::max({hi, mp.x, mp.next});
        }
    for (const auto& q : s.cobweb.path) {
        lo = std::min({lo, q.first, q.second});
        hi = std::max({hi, q.first, q.second});
    }
    for (const FixedPoint& fp : m.fixedPoints) {
        lo = std::min(lo, fp.x);
        hi = std::max(hi, fp.x);
    }
    // Every fixed point of the wide scan is marked, so the picture holds them (with a margin
    // that keeps the outermost off the frame).
    if (s.mapScan)
        for (const FixedPoint& fp : s.mapScan->fixedPoints)
            if (std::isfinite(fp.x) && fp.x > 0) {
                lo = std::min(lo, fp.x);
                hi = std::max(hi, 1.08 * fp.x);
            }
    // The motion's own cycles (the report's attractors) beside the paper's fixed points.
    if (s.cycle && s.cycle->attractors && s.parameters.formulation == Formulation::KarnoppBand)
        for (const Attractor& at : s.cycle->attractors->attractors)
            if (at.kind == AttractorKind::Cycle && std::isfinite(at.amplitude) && at.amplitude > 0) {
                lo = std::min(lo, at.amplitude);
                hi = std::max(hi, 1.08 * at.amplitude);
            }
    const FitFixedPoint& ff = m.fitFixed;
    if (ff.found && std::isfinite(ff.x) && ff.x > lo - (hi - lo) && ff.x < hi + (hi - lo)) {
        lo = std::min(lo, ff.x - ff.epsilon);
        hi = std::max(hi, ff.x + ff.epsilon);
    }
    s.boundsMap.include(lo, lo);
    s.boundsMap.include(hi, hi);
}

}  // namespace

void markMapPending(const Scene* previous, Scene& out) {
    if (previous && previous->map && previous->mapShown()) {
        out.map = previous->map;
        out.mapScan = previous->mapScan;
        out.mapStatus = MapStatus::Stale;
    } else {
        out.map.reset();
        out.mapScan.reset();
        out.mapStatus = MapStatus::Computing;
    }
    out.mapReason.clear();
    finishMapSection(out);
}

bool computeMapSection(const ComputeRequest& r, const CancelToken& cancel, const Scene* previous,
                       Scene& out, bool scanNow) {
    return computeMapSection(r, cancel, previous, out, nullptr, nullptr, scanNow);
}

std::shared_ptr<const AttractorScan> mapScanFor(const ComputeRequest& r, const CancelToken& cancel) {
    const Parameters& p = r.parameters;
    if (p.control != Control::PID || !(p.Ki > 0) || !(p.Kp > 0)) return nullptr;
    AttractorScanOptions o = defaultAttractorScanOptions(p);
    o.map = SectionMap::Paper;
    o.simulation = mapOptionsFor(r).simulation;  // the map's engine, step and per-return limit
    o.simulation.recordSamples = false;
    o.threads = 1;
    try {
        AttractorScan scan = scanAttractors(p, o, cancel);
        if (scan.cancelled || cancel.cancelled()) return nullptr;
        return std::make_shared<const AttractorScan>(std::move(scan));
    } catch (const std::exception&) {
        return nullptr;  // the map stands without it
    }
}

bool computeMapSection(const ComputeRequest& r, const CancelToken& cancel, const Scene* previous,
                       Scene& out, MapResult* computed, std::shared_ptr<const AttractorScan> computedScan,
                       bool scanNow) {
    out.mapReason.clear();
    const std::shared_ptr<const AttractorScan> previousScan = previous ? previous->mapScan : nullptr;  // previous may be &out
    out.mapScan.reset();
    if (computed) {  // computed beforehand for this request (the worker's map job)
        if (computed->cancelled || cancel.cancelled()) return false;
        out.map = std::move(*computed);
        out.mapStatus = MapStatus::Ready;
        out.mapScan = std::move(computedScan);  // null: the worker adds it once requests pause
    } else if (const MapResult* reuse = reusableMap(r, previous)) {
        out.map = *reuse;
        out.mapStatus = MapStatus::Ready;
        out.mapScan = previousScan ? previousScan : scanNow ? mapScanFor(r, cancel) : nullptr;
    } else if (!r.wantMap) {
        out.map.reset();
        out.mapStatus = MapStatus::NotWanted;
        out.mapReason = mapUnavailableReason(r);  // said even when not wanted (analysis panel)
        if (!out.mapReason.empty()) out.mapStatus = MapStatus::Unavailable;
    } else if (std::string why = mapUnavailableReason(r); !why.empty()) {
        out.map.reset();
        out.mapStatus = MapStatus::Unavailable;  // PD control, K_i = 0
        out.mapReason = std::move(why);
    } else {
        MapResult result = iterationMap(r.parameters, mapOptionsFor(r), cancel);
        if (result.cancelled || cancel.cancelled()) return false;
        out.map = std::move(result);
        out.mapStatus = MapStatus::Ready;
        if (scanNow) out.mapScan = mapScanFor(r, cancel);
    }
    if (cancel.cancelled()) return false;
    finishMapSection(out);
    return true;
}

CycleOptions cycleOptionsFor(const ComputeRequest& r) {
    CycleOptions o = defaultCycleOptions(r.parameters);
    o.simulation.integrator = r.simulation.integrator;
    o.simulation.step = r.simulation.step;
    o.simulation.divergenceBound = r.simulation.divergenceBound;
    if (validate(r.parameters, o.simulation)) o = defaultCycleOptions(r.parameters);
    // The analysis simulates up to maxTime at the step: at most the 2e7 samples of a run
    // (validate), so a very small step gets a shorter budget (h = 1e-5: 190 s, not 400 s).
    o.maxTime = std::min(o.maxTime, 1.9e7 * o.simulation.step);
    // The report runs on every step of a dragged slider: its attractor scan at the atlas's
    // coarseness (4 points a decade, down to 1e-4 F_s/K_p) keeps it within the frame.
    o.attractorPointsPerDecade = 4;
    o.attractorLowestFactor = 1e-4;
    return o;
}

namespace {

// The last section point of the main run (core/cycle.h: a stick entry with x > 0, or a reversal
// from v > 0 at x > 0) that still has a whole period after it: the span the time series shades.
void cycleSpan(const Trajectory& main, Scene& s) {
    s.cycleSpanT0 = 1.0;
    s.cycleSpanT1 = 0.0;
    if (!s.cycle || s.cycle->verdict != CycleVerdict::LimitCycle || !(s.cycle->period > 0) ||
        main.size() < 2)
        return;
    const double period = s.cycle->period;
    const double tEnd = main.t.back();
    const bool stickSection = s.cycle->sectionState[2] == 0.0 && s.cycle->sticksPositive;
    for (auto e = main.events.rbegin(); e != main.events.rend(); ++e) {
        const bool section = e->z[1] > 0 && (e->kind == EventKind::Stick ||
                                            (!stickSection && e->kind == EventKind::Reversal));
        if (section && e->t + period <= tEnd * (1 + 1e-12)) {
            s.cycleSpanT0 = e->t;
            s.cycleSpanT1 = e->t + period;
            return;
        }
    }
}

bool sameStart(const ComputeRequest& r, const Scene& previous) {
    return sameParameters(previous.parameters, r.parameters) && previous.initialState == r.initialState;
}

}  // namespace

namespace {

// The limit-cycle report of computeCycleSection, without its span on the main run (it needs only
// the parameters and the initial state: the worker computes it beside the trajectories).
bool computeCycleReport(const ComputeRequest& r, const CancelToken& cancel, const Scene* previous,
                        Scene& out) {
    if (previous && previous->cycleStatus == CycleStatus::Ready && previous->cycle &&
        sameStart(r, *previous) && sameSimulation(previous->simulation, r.simulation)) {
        out.cycle = previous->cycle;
    } else {
        CycleReport report;
        try {
            report = limitCycle(r.parameters, r.initialState, cycleOptionsFor(r), cancel);
        } catch (const std::exception& e) {
            // The trajectories and the map stand without it: the panel says why there is none.
            report = CycleReport{};
            report.verdict = CycleVerdict::Undecided;
            report.reason = std::string("no analysis: ") + e.what();
        }
        if (report.cancelled || cancel.cancelled()) return false;
        out.cycle = std::move(report);
    }
    out.cycleStatus = CycleStatus::Ready;
    return true;
}

}  // namespace

bool computeCycleSection(const ComputeRequest& r, const CancelToken& cancel, const Scene* previous,
                         Scene& out) {
    if (!computeCycleReport(r, cancel, previous, out)) return false;
    cycleSpan(*out.main, out);
    return true;
}

bool scanPending(const Scene& s) {
    const Parameters& p = s.parameters;
    return s.mapStatus == MapStatus::Ready && s.map && !s.map->cancelled && !s.mapScan &&
           p.control == Control::PID && p.Ki > 0 && p.Kp > 0;
}

bool computeScanSection(const ComputeRequest& r, const CancelToken& cancel, Scene& out) {
    if (!scanPending(out)) return true;
    out.mapScan = mapScanFor(r, cancel);
    if (cancel.cancelled()) return false;
    finishMapSection(out);  // the picture holds every fixed point
    return true;
}

bool computeOriginSection(const ComputeRequest& r, const CancelToken& cancel, const Scene* previous,
                          Scene& out, bool compute) {
    out.origin.reset();
    out.originUpdate = false;
    const bool applies = out.cycle && out.cycle->verdict == CycleVerdict::LimitCycle &&
                         r.parameters.formulation == Formulation::KarnoppBand;
    if (!applies) {
        out.originStatus = OriginStatus::NotApplicable;
        return true;
    }
    if (!r.wantOrigin) {
        out.originStatus = OriginStatus::NotWanted;
        return true;
    }
    if (previous && previous->originStatus == OriginStatus::Ready && previous->origin &&
        sameStart(r, *previous)) {
        out.origin = previous->origin;  // the sweep runs on its own engines: the options do not matter
        out.originStatus = OriginStatus::Ready;
        return true;
    }
    out.originStatus = OriginStatus::Computing;
    if (!compute) return true;
    BandOrigin origin;
    try {
        origin = bandOrigin(r.parameters, r.initialState, defaultBandOriginOptions(r.parameters), cancel);
    } catch (const std::exception& e) {
        origin = BandOrigin{};
        origin.origin = CycleOrigin::Undetermined;
        origin.summary = std::string("no answer: ") + e.what();
    }
    if (origin.cancelled || cancel.cancelled()) return false;
    out.origin = std::move(origin);
    out.originStatus = OriginStatus::Ready;
    return true;
}

ScenePtr computeScene(const ComputeRequest& request, const CancelToken& cancel,
                      const Scene* previous) {
    auto scene = std::make_shared<Scene>();
    if (!computeMotion(request, cancel, previous, *scene)) return nullptr;
    if (!computeCycleSection(request, cancel, previous, *scene)) return nullptr;
    if (!computeMapSection(request, cancel, previous, *scene)) return nullptr;
    if (!computeOriginSection(request, cancel, previous, *scene)) return nullptr;
    return scene;
}

// ---------------------------------------------------------------------------------------------

// The trajectories of a request and, when it needs one, its map: queued by submit() for the side
// thread, so that they start as soon as the request is made (not when the worker thread has
// woken up for it), while the worker thread computes the limit-cycle report.
struct ComputeWorker::SideJob {
    ComputeRequest request;
    ScenePtr base;  // the scene whose results are reused where the inputs are the same
    std::shared_ptr<std::atomic<bool>> cancel;  // the request's
    bool map = false;
    std::promise<std::shared_ptr<Scene>> motion;  // computeMotion's scene; null when cancelled
    std::promise<ComputedMap> mapDone;
};

ComputeWorker::ComputeWorker(QObject* parent) : QObject(parent) {
    qRegisterMetaType<stickslip::ui::ScenePtr>("stickslip::ui::ScenePtr");
    thread_.reset(QThread::create([this] { run(); }));
    thread_->setObjectName(QStringLiteral("stickslip-compute"));
    thread_->start(QThread::LowPriority);
    sideThread_.reset(QThread::create([this] { runSide(); }));
    sideThread_->setObjectName(QStringLiteral("stickslip-compute-side"));
    sideThread_->start(QThread::LowPriority);
}

ComputeWorker::~ComputeWorker() {
    {
        QMutexLocker lock(&mutex_);
        quit_ = true;
        pending_.reset();
        if (pendingCancel_) pendingCancel_->store(true);
        if (inFlightCancel_) inFlightCancel_->store(true);
        wake_.wakeOne();
        sideWake_.wakeOne();
    }
    // The worker may wait for its side job: the side thread finishes (cancelled) what it has.
    thread_->wait();
    sideThread_->wait();
}

void ComputeWorker::submit(const ComputeRequest& request) {
    QMutexLocker lock(&mutex_);
    // A request replaced before it started is cancelled, its map with it.
    if (pendingCancel_) pendingCancel_->store(true);
    pending_ = request;
    pendingCancel_ = std::make_shared<std::atomic<bool>>(false);
    pendingMap_ = {};
    // The trajectories and the map need only the request: they start now on the side thread.
    // The map is left out when the scene the request is made from (or the worker's last) has it.
    auto job = std::make_shared<SideJob>();
    job->request = request;
    job->base = request.reuse ? request.reuse : last_;
    job->cancel = pendingCancel_;
    job->map = mapApplies(request) && !reusableMap(request, job->base.get());
    pendingMotion_ = job->motion.get_future();
    if (job->map) pendingMap_ = job->mapDone.get_future();
    sideQueue_.push_back(std::move(job));
    sideWake_.wakeOne();
    if (inFlightCancel_) {
        const qint64 ran = inFlightClock_.elapsed();
        if (ran >= keepInFlightMs) {
            inFlightCancel_->store(true);
        } else {
            // Still young: it may finish; if it runs on past keepInFlightMs while a newer request
            // waits, it is cancelled then.
            std::weak_ptr<std::atomic<bool>> flight = inFlightCancel_;
            QTimer::singleShot(int(keepInFlightMs - ran), this, [this, flight] {
                QMutexLocker lock(&mutex_);
                const auto flag = flight.lock();
                if (flag && flag == inFlightCancel_ && pending_) flag->store(true);
            });
        }
    }
    wake_.wakeOne();
}

void ComputeWorker::cancelAll() {
    QMutexLocker lock(&mutex_);
    pending_.reset();
    if (pendingCancel_) pendingCancel_->store(true);
    pendingCancel_.reset();
    pendingMotion_ = {};
    pendingMap_ = {};
    if (inFlightCancel_) inFlightCancel_->store(true);
}

void ComputeWorker::runSide() {
    for (;;) {
        std::shared_ptr<SideJob> job;
        {
            QMutexLocker lock(&mutex_);
            while (!quit_ && sideQueue_.empty()) sideWake_.wait(&mutex_);
            if (sideQueue_.empty()) return;  // quitting, nothing left that the worker may wait for
            job = std::move(sideQueue_.front());
            sideQueue_.pop_front();
            if (quit_) job->cancel->store(true);
        }
        const CancelToken cancel(job->cancel.get());
        try {
            auto scene = std::make_shared<Scene>();
            const bool ok = computeMotion(job->request, cancel, job->base.get(), *scene);
            job->motion.set_value(ok ? std::move(scene) : nullptr);
        } catch (...) {
            const std::exception_ptr e = std::current_exception();
            job->motion.set_exception(e);
            if (job->map) job->mapDone.set_exception(e);
            continue;
        }
        if (!job->map) continue;
        try {
            // The wide scan is left to the worker, after the complete scene (scanPending).
            ComputedMap done;
            done.map = iterationMap(job->request.parameters, mapOptionsFor(job->request), cancel);
            job->mapDone.set_value(std::move(done));
        } catch (...) {
            job->mapDone.set_exception(std::current_exception());
        }
    }
}

void ComputeWorker::run() {
    // The last scene this thread delivered complete: its results are reused where a request
    // shares inputs with it (a click that launches one more trajectory recomputes only that one).
    ScenePtr last;
    for (;;) {
        ComputeRequest request;
        std::shared_ptr<std::atomic<bool>> cancelFlag;
        std::future<std::shared_ptr<Scene>> motionJob;  // the side thread's trajectories
        std::future<ComputedMap> mapJob;  // and its map, when submit() asked for one
        {
            QMutexLocker lock(&mutex_);
            while (!quit_ && !pending_) wake_.wait(&mutex_);
            if (quit_) return;
            request = std::move(*pending_);
            pending_.reset();
            cancelFlag = std::move(pendingCancel_);
            motionJob = std::move(pendingMotion_);
            mapJob = std::move(pendingMap_);
            inFlightCancel_ = cancelFlag;
            inFlightClock_.start();
        }
        ++started_;
        const CancelToken cancel(cancelFlag.get());
        // The requester's scene, when it has one, is what a change is made from.
        if (request.reuse) last = std::move(request.reuse);
        QElapsedTimer clock;
        clock.start();
        try {
            // The side thread computes the trajectories and then the map (when submit() found
            // none to reuse) meanwhile; this one the limit-cycle report, which needs only the
            // parameters and the initial state.
            const bool mapToCompute = mapJob.valid();
            Scene cycle;
            bool ok = computeCycleReport(request, cancel, last.get(), cycle);
            // Waited for even when cancelled (it is cancelled with the request).
            std::shared_ptr<Scene> scene = motionJob.get();
            if (!scene) {
                ok = false;
                scene = std::make_shared<Scene>();
            }
            if (ok) {
                scene->cycle = std::move(cycle.cycle);
                scene->cycleStatus = cycle.cycleStatus;
                cycleSpan(*scene->main, *scene);
            }
            const int mapWait = mapWaitMs_.load();
            if (ok && mapToCompute &&
                (mapWait < 0 ||
                 mapJob.wait_for(std::chrono::milliseconds(mapWait)) != std::future_status::ready)) {
                // The map is late: the trajectories go first, with the previous map marked
                // Stale, and the GUI thread draws them while the map is finished. The copy shares
                // the trajectories.
                auto partial = std::make_shared<Scene>(*scene);
                markMapPending(last.get(), *partial);
                computeOriginSection(request, cancel, last.get(), *partial, false);
                if (!cancel.cancelled())
                    emit sceneReady(partial, false, double(clock.nsecsElapsed()) / 1e6);
            }
            if (mapToCompute) {
                // Waited for even when the rest was cancelled (it is cancelled with the request).
                ComputedMap map = mapJob.get();
                if (ok) ok = computeMapSection(request, cancel, last.get(), *scene, &map.map, std::move(map.scan));
            } else if (ok) {
                ok = computeMapSection(request, cancel, last.get(), *scene, false);
            }
            if (ok) ok = computeOriginSection(request, cancel, last.get(), *scene, false);
            if (ok && !cancel.cancelled()) {
                const ScenePtr previous = last;
                last = scene;
                {
                    QMutexLocker lock(&mutex_);
                    last_ = last;
                }
                ++delivered_;
                emit sceneReady(scene, true, double(clock.nsecsElapsed()) / 1e6);
                // The slower "real or the band's?" goes out after the complete scene, once the
                // requests pause: while a slider is dragged it would only take the CPU from the
                // GUI thread's drawing and be cancelled by the next request.
                // The wide scan of the map (every fixed point) likewise: it takes several times
                // the map's own time, so a drag's scenes go out without it and the scene the
                // drag ends on gets it.
                bool newer = false;
                if (originPending(*scene) || scanPending(*scene)) {
                    QMutexLocker lock(&mutex_);
                    if (!pending_ && !quit_) wake_.wait(&mutex_, originDelayMs);
                    newer = pending_.has_value() || quit_;
                }
                if ((originPending(*scene) || scanPending(*scene)) && !newer && !cancel.cancelled()) {
                    auto withOrigin = std::make_shared<Scene>(*scene);
                    const bool scanned = scanPending(*withOrigin);
                    if (computeScanSection(request, cancel, *withOrigin) &&
                        computeOriginSection(request, cancel, previous.get(), *withOrigin) &&
                        !cancel.cancelled()) {
                        // Only the origin added: the views need not redraw; with the scan, those
                        // that show the map do.
                        withOrigin->originUpdate = true;
                        withOrigin->mapScanUpdate = scanned;
                        last = withOrigin;
                        {
                            QMutexLocker lock(&mutex_);
                            last_ = last;
                        }
                        emit sceneReady(withOrigin, true, double(clock.nsecsElapsed()) / 1e6);
                    }
                }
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
