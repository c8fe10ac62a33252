// ExplorerModel: the one object between the widgets and core (the pattern of KDE Step's
// step/worldmodel.h). It holds the current parameters, simulation options, initial state, the
// click-launched initial states, the cobweb start and the active preset; every setter validates
// with core validate() and refuses what core would reject (emitting `rejected`, keeping the last
// good scene). Accepted changes are merged by one posted event (high priority: ahead of pending
// paints) into one request to the ComputeWorker; the newest request's result is emitted as `sceneChanged`, stale ones are
// dropped.
#pragma once

#include "ui/scene/compare.h"
#include "ui/compute/compute_worker.h"
#include "ui/model/playback_clock.h"
#include "ui/scene/scene.h"
#include "ui/persist/session_file.h"

#include "core/presets.h"

#include <QJsonObject>
#include <QObject>
#include <QString>
#include <QTimer>

#include <optional>
#include <vector>

namespace stickslip::ui {

// Everything an undo step puts back: what the panel shows, the launched states and the preset.
struct ModelSnapshot {
    Parameters parameters;
    SimulationOptions simulation;
    State initialState = State(0.0, 0.2, 0.0);
    std::vector<State> launched;
    double cobwebStart = 0.3;
    QString preset;
    bool presetModified = false;

    bool operator==(const ModelSnapshot& o) const {
        return parameters == o.parameters && simulation == o.simulation &&
               initialState == o.initialState && launched == o.launched &&
               cobwebStart == o.cobwebStart && preset == o.preset &&
               presetModified == o.presetModified;
    }
    bool operator!=(const ModelSnapshot& o) const { return !(*this == o); }
};

class ExplorerModel : public QObject {
    Q_OBJECT
public:
    // Keys of the numeric quantities, as used by setValue()/value(), the panel's object names and
    // the session file: the keys of the parameter table's number rows (core/parameter_table.h:
    // "m", "Fs", ..., "step", "tEnd"), then the initial state "y0", "x0", "vInit" (v(0); distinct
    // from the law's constant v0) and "cobweb".
    static QStringList valueKeys();

    // Launched trajectories beyond this many drop the oldest (a class can click a lot).
    static constexpr int maxLaunched = 64;

    explicit ExplorerModel(QObject* parent = nullptr);
    ~ExplorerModel() override;

    const Parameters& parameters() const { return parameters_; }
    const SimulationOptions& simulation() const { return simulation_; }
    const State& initialState() const { return initialState_; }
    const std::vector<State>& launchedStarts() const { return launched_; }
    double cobwebStart() const { return cobwebStart_; }
    QString presetName() const { return presetName_; }
    // True once a parameter was changed after the preset was applied.
    bool presetModified() const { return presetModified_; }
    // The paper case the Scene carries: the active preset's, while the parameters still match it.
    std::optional<PaperCase> paperCase() const;

    double value(const QString& key) const;

    // All setters return false (and emit `rejected`) when core refuses the result; the model is
    // then unchanged. Each accepted change schedules one merged compute.
    bool setValue(const QString& key, double value);
    bool setParameters(const Parameters& p);
    bool setSimulation(const SimulationOptions& o);
    // The panel's way: the whole state its controls show, validated as one combination.
    bool setAll(const Parameters& p, const SimulationOptions& o, const State& z0,
                const QString& changedKey = {});
    bool setLaw(SlipLaw law);
    bool setControl(Control control);
    bool setFormulation(Formulation formulation);
    bool setIntegrator(Integrator integrator);
    bool setStep(double step);
    bool setInitialState(const State& z0);
    bool setCobwebStart(double x);

    // Launch one more trajectory (trajectories accumulate until cleared).
    void launch(const stickslip::State& z0);
    void clearLaunched();

    // Presets of core presets(): sets everything (parameters, options, initial state), clears the
    // launched trajectories. False for an unknown name.
    bool applyPreset(const QString& name);
    // Back to the active preset (or Table 2 when none).
    void resetToPreset();

    // The iteration map is computed only while some visible view wants it.
    void setMapWanted(bool wanted);
    bool mapWanted() const { return mapWanted_; }
    void setMapPoints(int points);  // 0: the default (36)
    int mapPoints() const { return mapPoints_; }
    void setMapThreads(int threads);
    int mapThreads() const { return mapThreads_; }

    // "Real or the band's?" is computed only while the analysis panel is shown.
    void setOriginWanted(bool wanted);
    bool originWanted() const { return originWanted_; }
    // The limit cycle's period highlighted in every view (on by default).
    void setCycleHighlight(bool on);
    bool cycleHighlight() const { return showCycle_; }

    // Compare (ui/scene/compare.h). The current scene becomes the reference: every later scene carries
    // it, and the views draw it under the current runs. Not part of undo or of the session file.
    void pinReference();
    void clearReference();
    ScenePtr reference() const { return reference_; }
    // One-click pair: pins the current run, then loads the pair's other parameters as one change
    // (one undo step). False, with `rejected`, when the pair does not apply to these parameters.
    bool comparePair(ComparePair pair, SlipLaw otherLaw = SlipLaw::Coulomb);

    // Sessions: parameters, options, initial state, launched states, cobweb start, preset.
    QJsonObject toJson() const;
    // Validates everything first; on any problem returns false with *error set, model unchanged.
    bool fromJson(const QJsonObject& json, QString* error);
    bool saveSession(const QString& fileName, QString* error,
                     files::SpecialFiles special = files::SpecialFiles::WriteInPlace) const;
    bool loadSession(const QString& fileName, QString* error);

    // The last good scene (never null after construction's first compute has been delivered or
    // computeNow() was called).
    ScenePtr scene() const { return scene_; }
    // Whether scene() is complete: false for the trajectories-first delivery of a request whose
    // map is still being computed (ComputeWorker).
    bool sceneComplete() const { return sceneComplete_; }
    bool busy() const { return busy_; }
    QString stopReasonText() const { return stopReason_; }
    double lastComputeMilliseconds() const { return lastComputeMs_; }
    unsigned long requestedGeneration() const { return requested_; }

    // The request the current state implies (what the worker would be asked).
    ComputeRequest currentRequest() const;
    // Computes synchronously in the calling thread, makes it the current scene and emits
    // sceneChanged (headless export, tests). Pending asynchronous work is cancelled.
    ScenePtr computeNow();
    // Ask for a compute now instead of after the merging event (normally not needed).
    void flush();

    const ComputeWorker& worker() const { return *worker_; }
    ComputeWorker& worker() { return *worker_; }

    // The animation's one clock (ui/model/playback_clock.h); its span follows the scene's main trajectory.
    PlaybackClock* playback() const { return playback_; }

    // Undo and redo (ui/model/undo.h): the state as one value, and what the last accepted change was.
    enum class Change { Values, Preset, Session };
    ModelSnapshot snapshot() const;
    Change lastChange() const { return lastChange_; }
    // Puts a snapshot back (it was an accepted state, so it is not validated again); the launched
    // states only when `withLaunched`. Emits what a session load emits.
    void restore(const ModelSnapshot& snapshot, bool withLaunched);

signals:
    // Something the panel shows changed (any accepted setter, preset, session).
    void stateChanged();
    void presetChanged(const QString& name);
    // A change core refused; `parameter` is core's name for it ("Fk"), `message` its one line.
    void rejected(const QString& parameter, const QString& message);
    // A change was accepted: any earlier rejection no longer applies.
    void accepted();
    void sceneChanged(const stickslip::ui::ScenePtr& scene);
    void busyChanged(bool busy);
    void stopReasonChanged(const QString& text);
    void computeFailed(const QString& message);
    void launchedCountChanged(int count);
    void referenceChanged(bool pinned);

protected:
    bool event(QEvent* event) override;

public:
    // The session file's view of the state (ui/persist/session_file.h): what saveSession writes
    // (--save-session - writes its text to standard output).
    Session currentSession() const;

private:
    // Applying a checked session.
    void applySession(Session s);
    void scheduleCompute();
    void submitNow();
    void onSceneReady(const ScenePtr& scene, bool complete, double ms);
    void onFailed(unsigned long generation, const QString& message);
    void setBusy(bool busy);
    void deliver(const ScenePtr& scene);
    // `scene` with the model's reference and highlight (a copy only when they differ).
    ScenePtr decorated(const ScenePtr& scene) const;
    bool check(const Parameters& p, const SimulationOptions& o, const QString& changedKey);
    void markModified();

    Parameters parameters_;
    SimulationOptions simulation_;
    State initialState_ = State(0.0, 0.2, 0.0);
    std::vector<State> launched_;
    double cobwebStart_ = 0.3;
    QString presetName_;
    bool presetModified_ = false;
    std::optional<PaperCase> presetPaperCase_;

    bool mapWanted_ = false;
    int mapPoints_ = 0;
    int mapThreads_ = 1;
    bool originWanted_ = false;
    bool showCycle_ = true;
    ScenePtr reference_;
    std::string referenceSummary_;

    ComputeWorker* worker_ = nullptr;
    PlaybackClock* playback_ = nullptr;
    bool submitPosted_ = false;  // a merged request is on its way (see scheduleCompute)
    unsigned long requested_ = 0;         // generation of the newest request
    unsigned long completedGeneration_ = 0;
    ScenePtr scene_;
    bool sceneComplete_ = true;
    bool busy_ = false;
    QString stopReason_;
    double lastComputeMs_ = 0.0;
    Change lastChange_ = Change::Values;
};

}  // namespace stickslip::ui
