// ComputeWorker: runs core off the GUI thread and hands Scenes back by queued signals.
//
// The pattern of Qt's Mandelbrot example (examples/corelib/threads/mandelbrot/renderthread.cpp):
// one long-lived thread, the newest request copied under a mutex, a std::atomic<bool> cancel flag
// that core checks inside its loops (CancelToken). Requests that arrive while one runs replace
// each other, so after the one in flight only the newest pending is ever started. The one in
// flight is let finish when it is quick (a slider drag then shows a scene every compute, not
// only when the pointer stops): a newer request cancels it once it has run keepInFlightMs.
//
// A request is delivered in up to two steps, both carrying the request's generation:
//   1. sceneReady(scene, complete = false): main and launched trajectories and the linear analysis,
//      with the previous iteration map carried over, so that the phase planes follow a dragged
//      slider live: the trajectories take a fraction of the map's time (docs/performance.md),
//      and the GUI thread draws them while this thread computes the map;
//   2. sceneReady(scene, complete = true): everything, including the map when wanted;
//   3. when the request wants it (the analysis panel is shown) and the run has a cycle on the
//      Karnopp band, "real or the band's?" (core bandOrigin) is computed after that, once no newer
//      request has come for originDelayMs, and sent as
//      one more sceneReady(scene, complete = true) with Scene::originUpdate set: the complete
//      scene with the origin added, which the views need not redraw; in the same pause the wide
//      scan of the map (Scene::mapScan, several times the map's cost) is added when the scene
//      lacks it, and then the views redraw (originUpdate false).
// Two threads share a request. submit() queues its trajectories and then its map (which need only
// the request) for the side thread, so that they start at once, while the worker thread, once it
// has woken, computes the limit-cycle report (core limitCycle, which needs only the parameters and
// the initial state): the views highlight its period, so it goes out with the trajectories (one
// redraw, not two). Step 1 is sent when the map is not done waitForMapMs after the trajectories
// and the report (else the request goes out once, complete). The window gives
// step 1 to the views that do not show the map; those that do (and the analysis panel) wait for step 2
// unless the map is slow (slowMapMs), and a view that got step 1 is not redrawn for step 2.
// Cancelled work sends nothing.
#pragma once

#include "ui/scene/scene.h"

#include <QElapsedTimer>
#include <QMutex>
#include <QObject>
#include <QThread>
#include <QWaitCondition>

#include <atomic>
#include <deque>
#include <future>
#include <memory>
#include <optional>
#include <vector>

namespace stickslip::ui {

// Everything a Scene is computed from; a copy of the model's state at the time of the request.
struct ComputeRequest {
    Parameters parameters;
    SimulationOptions simulation;
    State initialState = State(0.0, 0.2, 0.0);
    std::vector<State> launchedStarts;
    double cobwebStart = 0.3;           // m
    bool wantMap = false;               // compute the iteration map (a visible view needs it)
    int mapPoints = 0;                  // 0: defaultMapOptions' count (36)
    int mapThreads = 1;                 // threads for the map's grid (1 or 2 keep the GUI fluid)
    std::optional<PaperCase> paperCase;
    bool wantOrigin = false;            // "real or the band's?" (the analysis panel is shown)
    ScenePtr reference;                 // the pinned reference run (ui/scene/compare.h), or null
    std::string referenceSummary;
    bool showCycle = true;              // highlight the limit cycle in the views
    // The scene the requester shows (may be null): its results are reused where the inputs are
    // the same, like those of the worker's own last scene (a scene computed with computeScene
    // in the GUI thread is not the worker's).
    ScenePtr reuse;
    unsigned long generation = 0;
};

// The cycle analysis a request implies: core's defaults for the parameters with the request's
// integrator and step (the report describes the run the views show).
CycleOptions cycleOptionsFor(const ComputeRequest& request);

// The map options a request implies: defaultMapOptions(p) with the request's integrator, step,
// point count and threads (falls back to the defaults where that combination is invalid).
MapOptions mapOptionsFor(const ComputeRequest& request);

// Memberwise equality, used to reuse results that a request shares with the previous one.
bool sameParameters(const Parameters& a, const Parameters& b);
bool sameSimulation(const SimulationOptions& a, const SimulationOptions& b);
bool sameMapOptions(const MapOptions& a, const MapOptions& b);

// Computes a whole Scene in the calling thread (the worker, the headless exporter, tests).
// `previous` (may be null) is a scene whose results are reused where the inputs are identical
// (trajectories are shared, not copied). Returns nullptr when cancelled. Throws std::exception on
// invalid input (the model validates before it asks, so this only guards against programming
// errors).
ScenePtr computeScene(const ComputeRequest& request, const CancelToken& cancel = {},
                      const Scene* previous = nullptr);

// The stages of computeScene, for the worker's two deliveries and for tests.
// 1. Trajectories (decimated for display, core/display_trajectory.h) and everything derived from
//    them and the parameters: geometry, linear analysis, friction curve, direction field, bounds.
//    False when cancelled.
bool computeMotion(const ComputeRequest& request, const CancelToken& cancel, const Scene* previous,
                   Scene& out);
// 2. The iteration map with its status, reason, cobweb and bounds. False when cancelled.
bool computeMapSection(const ComputeRequest& request, const CancelToken& cancel,
                       const Scene* previous, Scene& out, bool scanNow = true);
// The same with the map already computed for `request` (moved into `out`; false when it was
// cancelled), and its wide scan when computed with it. The wide scan (Scene::mapScan) is reused
// from `previous` with its map; otherwise computed here when scanNow (computeScene), or left
// null (the worker adds it with computeScanSection once requests pause).
bool computeMapSection(const ComputeRequest& request, const CancelToken& cancel,
                       const Scene* previous, Scene& out, MapResult* computed,
                       std::shared_ptr<const AttractorScan> computedScan = nullptr, bool scanNow = false);
// Whether `s` has a map without its wide scan (which these parameters can have).
bool scanPending(const Scene& s);
// Adds the wide scan to a scene that lacks it (and fits the map's bounds to its fixed points).
// False when cancelled.
bool computeScanSection(const ComputeRequest& request, const CancelToken& cancel, Scene& out);
// Every fixed point of the paper's map over the wide range (Scene::mapScan): scanAttractors with
// SectionMap::Paper on the map's engine and per-return time limit, on the calling thread. Null
// when cancelled or when the parameters have no map.
std::shared_ptr<const AttractorScan> mapScanFor(const ComputeRequest& request, const CancelToken& cancel = {});
// The map and its scan, computed together on the worker's side thread.
struct ComputedMap {
    MapResult map;
    std::shared_ptr<const AttractorScan> scan;
};
// 3. The limit-cycle report of the initial state and its span on the main run (reused from
//    `previous` when parameters, options and initial state are the same). False when cancelled.
bool computeCycleSection(const ComputeRequest& request, const CancelToken& cancel,
                         const Scene* previous, Scene& out);
// 4. "Real or the band's?": whether it applies (a limit cycle on the Karnopp band) and, when the
//    request wants it, bandOrigin itself (reused from `previous` where it can be). With
//    `compute` false only the status is set (Computing when it will be computed). False when
//    cancelled.
bool computeOriginSection(const ComputeRequest& request, const CancelToken& cancel,
                          const Scene* previous, Scene& out, bool compute = true);
// Whether the origin section of `out` is still to be computed (Computing after a status-only
// computeOriginSection).
inline bool originPending(const Scene& s) { return s.originStatus == OriginStatus::Computing; }
// The map section of a partial delivery: the previous map marked Stale (or Computing when there
// is none), with its cobweb.
void markMapPending(const Scene* previous, Scene& out);
// Why the request has no map (empty when it has one, or does not want one).
std::string mapUnavailableReason(const ComputeRequest& request);

// The direction field's grid (columns x rows over the (x, v) bounds).
constexpr int directionFieldColumns = 21;
constexpr int directionFieldRows = 15;

class ComputeWorker : public QObject {
    Q_OBJECT
public:
    // A computation at least this long is slow: the window then also shows the partial scene in
    // the views of the map (the previous map, marked as such) and the analysis panel.
    static constexpr double slowMapMs = 40.0;
    // A request in flight is cancelled for a newer one once it has run this long (two frames);
    // before that it runs to the end and is delivered.
    static constexpr int keepInFlightMs = 32;
    // The map is computed beside the trajectories; when it is not done this long after them,
    // they are delivered first (step 1), else the request is delivered once, complete.
    static constexpr int waitForMapMs = 6;
    // "Real or the band's?" starts this long after the complete scene, unless a newer request
    // came meanwhile (then that request computes it, or its successor).
    static constexpr unsigned long originDelayMs = 250;

    explicit ComputeWorker(QObject* parent = nullptr);
    ~ComputeWorker() override;

    // Queue a request: replaces any not yet started; the one in flight is cancelled now if it has
    // run keepInFlightMs, else when it reaches that age still running.
    void submit(const ComputeRequest& request);
    // Cancel everything (in flight and pending); nothing more is delivered until the next submit.
    void cancelAll();

    // Counters for tests and the status bar.
    unsigned long startedCount() const { return started_.load(); }
    // How long the trajectories wait for a map computed beside them (waitForMapMs by default);
    // negative: they never wait, step 1 goes out whenever a map is computed (tests of that step).
    void setMapWait(int ms) { mapWaitMs_ = ms; }
    unsigned long cancelledCount() const { return cancelled_.load(); }
    unsigned long deliveredCount() const { return delivered_.load(); }

signals:
    // Emitted from the worker thread; connections to GUI objects are queued.
    void sceneReady(const stickslip::ui::ScenePtr& scene, bool complete, double milliseconds);
    void failed(unsigned long generation, const QString& message);

private:
    struct SideJob;
    void run();      // the worker thread's loop
    void runSide();  // the side thread's loop

    QMutex mutex_;
    QWaitCondition wake_;
    std::optional<ComputeRequest> pending_;  // guarded by mutex_
    // The pending request's cancel flag and what the side thread computes for it (guarded by
    // mutex_).
    std::shared_ptr<std::atomic<bool>> pendingCancel_;
    std::future<std::shared_ptr<Scene>> pendingMotion_;
    std::future<ComputedMap> pendingMap_;
    std::deque<std::shared_ptr<SideJob>> sideQueue_;  // guarded by mutex_
    QWaitCondition sideWake_;
    ScenePtr last_;  // the worker's last complete scene, guarded by mutex_
    std::unique_ptr<QThread> sideThread_;
    std::shared_ptr<std::atomic<bool>> inFlightCancel_;  // guarded by mutex_
    QElapsedTimer inFlightClock_;                        // guarded by mutex_: since it started
    bool quit_ = false;                                  // guarded by mutex_
    std::unique_ptr<QThread> thread_;

    std::atomic<unsigned long> started_{0}, cancelled_{0}, delivered_{0};
    std::atomic<int> mapWaitMs_{waitForMapMs};
};

}  // namespace stickslip::ui
