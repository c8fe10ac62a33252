#include "ui/model/explorer_model.h"

#include "ui/persist/session_file.h"

#include "core/parameter_table.h"
#include "core/trajectory.h"

#include <QCoreApplication>
#include <QEvent>

#include <cmath>

namespace stickslip::ui {

namespace {

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

bool finite(const State& z) { return z.allFinite(); }

const ParameterRow* rowOf(const QString& key) {
    return findParameterRow(std::string_view(key.toUtf8().constData()));
}

int stateIndex(const QString& key) {
    if (key == QLatin1String("y0")) return 0;
    if (key == QLatin1String("x0")) return 1;
    if (key == QLatin1String("vInit")) return 2;
    return -1;
}

}  // namespace

QStringList ExplorerModel::valueKeys() {
    QStringList keys;
    for (const ParameterRow& row : parameterRows()) keys << qs(row.key);
    keys << QStringLiteral("y0") << QStringLiteral("x0") << QStringLiteral("vInit")
         << QStringLiteral("cobweb");
    return keys;
}

ExplorerModel::ExplorerModel(QObject* parent) : QObject(parent) {
    qRegisterMetaType<stickslip::ui::ScenePtr>("stickslip::ui::ScenePtr");
    qRegisterMetaType<stickslip::State>("stickslip::State");
    playback_ = new PlaybackClock(this);
    worker_ = new ComputeWorker(this);
    connect(worker_, &ComputeWorker::sceneReady, this, &ExplorerModel::onSceneReady,
            Qt::QueuedConnection);
    connect(worker_, &ComputeWorker::failed, this, &ExplorerModel::onFailed, Qt::QueuedConnection);

    // Two threads for the map's grid would take both cores of a small machine from the GUI.
    const int cores = QThread::idealThreadCount();
    mapThreads_ = cores >= 4 ? 2 : 1;

    if (!applyPreset(QStringLiteral("table2"))) scheduleCompute();
}

ExplorerModel::~ExplorerModel() { worker_->cancelAll(); }

std::optional<PaperCase> ExplorerModel::paperCase() const {
    if (presetPaperCase_ && presetPaperCase_->parameters() == parameters_)
        return presetPaperCase_;
    return std::nullopt;
}

double ExplorerModel::value(const QString& key) const {
    if (const ParameterRow* row = rowOf(key)) return row->value(parameters_, simulation_);
    if (int i = stateIndex(key); i >= 0) return initialState_[i];
    if (key == QLatin1String("cobweb")) return cobwebStart_;
    return std::nan("");
}

bool ExplorerModel::check(const Parameters& p, const SimulationOptions& o,
                          const QString& changedKey) {
    std::optional<ValidationError> e = validate(p);
    if (!e) e = validate(p, o);
    if (e) {
        QString parameter = qs(e->parameter);
        if (parameter.isEmpty()) parameter = changedKey;
        emit rejected(parameter, qs(e->message));
        return false;
    }
    return true;
}

void ExplorerModel::markModified() {
    if (presetModified_ || presetName_.isEmpty()) return;
    const Preset* preset = findPreset(presetName_.toStdString());
    if (!preset) return;
    if (preset->parameters != parameters_ || preset->simulation != simulation_ ||
        preset->initialState != initialState_) {
        presetModified_ = true;
        emit presetChanged(presetName_);
    }
}

bool ExplorerModel::setAll(const Parameters& p, const SimulationOptions& o, const State& z0,
                           const QString& changedKey) {
    if (!finite(z0)) {
        emit rejected(changedKey.isEmpty() ? QStringLiteral("x0") : changedKey,
                      QStringLiteral("the initial state must be finite"));
        return false;
    }
    if (!check(p, o, changedKey)) return false;
    const bool changed = p != parameters_ || o != simulation_ || z0 != initialState_;
    lastChange_ = Change::Values;
    parameters_ = p;
    simulation_ = o;
    initialState_ = z0;
    emit accepted();
    if (changed) {
        markModified();
        emit stateChanged();  // the panel follows programmatic setters (it ignores its own echo)
        scheduleCompute();
    }
    return true;
}

bool ExplorerModel::setValue(const QString& key, double v) {
    Parameters p = parameters_;
    SimulationOptions o = simulation_;
    State z = initialState_;
    if (key == QLatin1String("cobweb")) return setCobwebStart(v);
    if (const ParameterRow* row = rowOf(key)) {
        row->set(p, o, v);
    } else if (int i = stateIndex(key); i >= 0) {
        z[i] = v;
    } else {
        emit rejected(key, QStringLiteral("unknown quantity '%1'").arg(key));
        return false;
    }
    if (!std::isfinite(v)) {
        emit rejected(key, QStringLiteral("%1 must be a finite number").arg(key));
        return false;
    }
    return setAll(p, o, z, key);
}

bool ExplorerModel::setParameters(const Parameters& p) {
    return setAll(p, simulation_, initialState_);
}

bool ExplorerModel::setSimulation(const SimulationOptions& o) {
    return setAll(parameters_, o, initialState_);
}

bool ExplorerModel::setLaw(SlipLaw law) {
    Parameters p = parameters_;
    p.law = law;
    return setAll(p, simulation_, initialState_, QStringLiteral("law"));
}

bool ExplorerModel::setControl(Control control) {
    Parameters p = parameters_;
    p.control = control;
    return setAll(p, simulation_, initialState_, QStringLiteral("control"));
}

bool ExplorerModel::setFormulation(Formulation formulation) {
    Parameters p = parameters_;
    p.formulation = formulation;
    return setAll(p, simulation_, initialState_, QStringLiteral("formulation"));
}

bool ExplorerModel::setIntegrator(Integrator integrator) {
    SimulationOptions o = simulation_;
    o.integrator = integrator;
    return setAll(parameters_, o, initialState_, QStringLiteral("integrator"));
}

bool ExplorerModel::setStep(double step) { return setValue(QStringLiteral("step"), step); }

bool ExplorerModel::setInitialState(const State& z0) {
    return setAll(parameters_, simulation_, z0, QStringLiteral("x0"));
}

bool ExplorerModel::setCobwebStart(double x) {
    if (!std::isfinite(x) || x <= 0.0 || x > 10.0) {
        emit rejected(QStringLiteral("cobweb"),
                      QStringLiteral("cobweb x0 = %1 m must lie in (0, 10] m").arg(x));
        return false;
    }
    emit accepted();
    if (x != cobwebStart_) {
        lastChange_ = Change::Values;
        cobwebStart_ = x;
        emit stateChanged();
        scheduleCompute();
    }
    return true;
}

void ExplorerModel::launch(const stickslip::State& z0) {
    if (!finite(z0)) return;
    launched_.push_back(z0);
    if (int(launched_.size()) > maxLaunched) launched_.erase(launched_.begin());
    emit launchedCountChanged(int(launched_.size()));
    scheduleCompute();
}

void ExplorerModel::clearLaunched() {
    if (launched_.empty()) return;
    launched_.clear();
    emit launchedCountChanged(0);
    scheduleCompute();
}

bool ExplorerModel::applyPreset(const QString& name) {
    const Preset* preset = findPreset(name.toStdString());
    if (!preset) return false;
    if (validate(preset->parameters) || validate(preset->parameters, preset->simulation))
        return false;
    lastChange_ = Change::Preset;
    parameters_ = preset->parameters;
    simulation_ = preset->simulation;
    initialState_ = preset->initialState;
    const bool hadLaunched = !launched_.empty();
    launched_.clear();
    presetName_ = name;
    presetModified_ = false;
    presetPaperCase_.reset();
    if (!preset->paperCase.empty())
        if (const PaperCase* c = findPaperCase(preset->paperCase)) presetPaperCase_ = *c;
    emit accepted();
    emit presetChanged(presetName_);
    emit stateChanged();
    if (hadLaunched) emit launchedCountChanged(0);
    scheduleCompute();
    return true;
}

void ExplorerModel::resetToPreset() {
    if (presetName_.isEmpty() || !applyPreset(presetName_)) {
        lastChange_ = Change::Preset;
        parameters_ = Parameters{};
        simulation_ = SimulationOptions{};
        initialState_ = State(0.0, 0.2, 0.0);
        emit accepted();
        emit stateChanged();
        scheduleCompute();
    }
}

ModelSnapshot ExplorerModel::snapshot() const {
    return ModelSnapshot{parameters_, simulation_,  initialState_,  launched_,
                         cobwebStart_, presetName_, presetModified_};
}

void ExplorerModel::restore(const ModelSnapshot& s, bool withLaunched) {
    parameters_ = s.parameters;
    simulation_ = s.simulation;
    initialState_ = s.initialState;
    cobwebStart_ = s.cobwebStart;
    const bool launchedChanged = withLaunched && launched_ != s.launched;
    if (withLaunched) launched_ = s.launched;
    presetName_ = s.preset;
    presetModified_ = s.presetModified;
    presetPaperCase_.reset();
    if (const Preset* pr = presetName_.isEmpty() ? nullptr : findPreset(presetName_.toStdString()))
        if (!pr->paperCase.empty())
            if (const PaperCase* c = findPaperCase(pr->paperCase)) presetPaperCase_ = *c;
    emit accepted();
    emit presetChanged(presetName_);
    emit stateChanged();
    if (launchedChanged) emit launchedCountChanged(int(launched_.size()));
    scheduleCompute();
}

void ExplorerModel::setMapWanted(bool wanted) {
    if (wanted == mapWanted_) return;
    mapWanted_ = wanted;
    // A map to compute: none was asked for, or the one shown is the previous parameters'. A scene
    // whose parameters have no map (PD, K_i = 0) says so already: nothing to compute.
    if (wanted && (!scene_ || scene_->mapStatus == MapStatus::NotWanted ||
                   scene_->mapStatus == MapStatus::Stale ||
                   (scene_->mapStatus == MapStatus::Computing && sceneComplete_)))
        scheduleCompute();
}

void ExplorerModel::setMapPoints(int points) {
    points = points < 3 ? 0 : points;
    if (points == mapPoints_) return;
    mapPoints_ = points;
    if (mapWanted_) scheduleCompute();
}

void ExplorerModel::setOriginWanted(bool wanted) {
    if (wanted == originWanted_) return;
    originWanted_ = wanted;
    if (wanted && scene_ && scene_->originStatus == OriginStatus::NotWanted) scheduleCompute();
}

void ExplorerModel::setCycleHighlight(bool on) {
    if (on == showCycle_) return;
    showCycle_ = on;
    if (scene_) deliver(decorated(scene_));  // nothing to compute: the scene has the cycle
}

void ExplorerModel::pinReference() {
    if (!scene_) return;
    reference_ = asReference(scene_);
    referenceSummary_ = referenceSummary(reference_->parameters);
    deliver(decorated(scene_));
    emit referenceChanged(true);
}

void ExplorerModel::clearReference() {
    if (!reference_) return;
    reference_.reset();
    referenceSummary_.clear();
    if (scene_) deliver(decorated(scene_));
    emit referenceChanged(false);
}

bool ExplorerModel::comparePair(ComparePair pair, SlipLaw otherLaw) {
    const std::optional<PairTarget> t = pairTarget(parameters_, simulation_, pair, otherLaw);
    if (!t) {
        emit rejected(pair == ComparePair::AlphaTenth ? QStringLiteral("alpha") : QStringLiteral("law"),
                      pair == ComparePair::AlphaTenth
                          ? QStringLiteral("alpha/10 needs the Karnopp band and alpha/10 >= 1e-6 m/s")
                          : QStringLiteral("that comparison does not apply to these parameters"));
        return false;
    }
    pinReference();
    const QString key = pair == ComparePair::BandAgainstIdeal ? QStringLiteral("formulation")
                        : pair == ComparePair::OtherLaw       ? QStringLiteral("law")
                                                              : QStringLiteral("alpha");
    return setAll(t->parameters, t->simulation, initialState_, key);
}

ScenePtr ExplorerModel::decorated(const ScenePtr& scene) const {
    if (!scene || (scene->reference == reference_ && scene->showCycle == showCycle_)) return scene;
    auto copy = std::make_shared<Scene>(*scene);
    copy->reference = reference_;
    copy->referenceSummary = referenceSummary_;
    copy->showCycle = showCycle_;
    copy->originUpdate = false;  // drawn differently: every view redraws
    return copy;
}

void ExplorerModel::setMapThreads(int threads) { mapThreads_ = threads < 1 ? 1 : threads; }

ComputeRequest ExplorerModel::currentRequest() const {
    ComputeRequest r;
    r.parameters = parameters_;
    r.simulation = simulation_;
    r.initialState = initialState_;
    r.launchedStarts = launched_;
    r.cobwebStart = cobwebStart_;
    r.wantMap = mapWanted_;
    r.mapPoints = mapPoints_;
    r.mapThreads = mapThreads_;
    r.paperCase = paperCase();
    r.wantOrigin = originWanted_;
    r.reference = reference_;
    r.referenceSummary = referenceSummary_;
    r.showCycle = showCycle_;
    if (sceneComplete_) r.reuse = scene_;
    r.generation = requested_;
    return r;
}

namespace {
const QEvent::Type mergedSubmitEvent = QEvent::Type(QEvent::registerEventType());
}

void ExplorerModel::scheduleCompute() {
    // One posted event merges every change of this pass of the event loop into one request. It
    // is posted with high priority: it goes out before the paint and layout events already
    // waiting (the previous scene's), so that the worker computes while the GUI thread paints.
    if (submitPosted_) return;
    submitPosted_ = true;
    QCoreApplication::postEvent(this, new QEvent(mergedSubmitEvent), Qt::HighEventPriority);
}

bool ExplorerModel::event(QEvent* e) {
    if (e->type() == mergedSubmitEvent) {
        if (submitPosted_) {  // not flushed or computed meanwhile
            submitPosted_ = false;
            submitNow();
        }
        return true;
    }
    return QObject::event(e);
}

void ExplorerModel::flush() {
    submitPosted_ = false;
    submitNow();
}

void ExplorerModel::submitNow() {
    ++requested_;
    worker_->submit(currentRequest());
    setBusy(true);
}

ScenePtr ExplorerModel::computeNow() {
    submitPosted_ = false;
    worker_->cancelAll();
    ++requested_;
    ScenePtr scene = decorated(computeScene(currentRequest(), {}, scene_.get()));
    lastComputeMs_ = 0.0;
    sceneComplete_ = true;
    deliver(scene);
    completedGeneration_ = requested_;
    setBusy(false);
    return scene;
}

void ExplorerModel::deliver(const ScenePtr& scene) {
    if (!scene) return;
    scene_ = scene;
    if (scene_->main->size() > 0) playback_->setSpan(scene_->main->t.front(), scene_->main->t.back());
    const QString reason = QString::fromStdString(describeStop(*scene->main));
    if (reason != stopReason_) {
        stopReason_ = reason;
        emit stopReasonChanged(stopReason_);
    }
    emit sceneChanged(scene_);
}

void ExplorerModel::onSceneReady(const ScenePtr& scene, bool complete, double ms) {
    // Scenes go out in the order of their requests: one older than the scene shown (or its
    // partial delivery once the complete one is shown) is stale. A scene of a request that newer
    // ones have overtaken is still shown (during a drag the views follow every compute), and the
    // model stays busy until the newest request is complete.
    if (!scene || scene->generation > requested_) return;
    // "Real or the band's?" after the complete scene: only for the newest request once its
    // complete scene is shown, and not part of the request's compute time (which tells the window
    // whether the map is slow to come).
    if (scene->originUpdate) {
        if (scene->generation == requested_ && scene_ && scene_->generation == scene->generation && sceneComplete_)
            deliver(decorated(scene));
        return;
    }
    if (scene_) {
        const unsigned long shown = scene_->generation;
        if (scene->generation < shown) return;
        if (scene->generation == shown && (sceneComplete_ || !complete)) return;
    }
    if (complete) {
        lastComputeMs_ = ms;
        completedGeneration_ = scene->generation;
    }
    sceneComplete_ = complete;
    deliver(decorated(scene));
    if (complete && scene->generation == requested_) setBusy(false);
}

void ExplorerModel::onFailed(unsigned long generation, const QString& message) {
    if (generation != requested_) return;
    setBusy(false);
    emit computeFailed(message);
}

void ExplorerModel::setBusy(bool busy) {
    if (busy == busy_) return;
    busy_ = busy;
    emit busyChanged(busy_);
}

// ---------------------------------------------------------------------------------------------
// Sessions

// The file format and its checks are in ui/persist/session_file.h (QtCore only).
static_assert(ExplorerModel::maxLaunched == sessionMaxLaunched,
              "a session holds as many launched states as the model keeps");

Session ExplorerModel::currentSession() const {
    Session s;
    s.parameters = parameters_;
    s.simulation = simulation_;
    s.initialState = initialState_;
    s.launched = launched_;
    s.cobwebStart = cobwebStart_;
    s.preset = presetName_;
    return s;
}

QJsonObject ExplorerModel::toJson() const { return sessionToJson(currentSession()); }

bool ExplorerModel::fromJson(const QJsonObject& json, QString* error) {
    std::optional<Session> s = sessionFromJson(json, error);
    if (!s) return false;
    applySession(std::move(*s));
    return true;
}

void ExplorerModel::applySession(Session s) {
    // Everything checked: apply.
    lastChange_ = Change::Session;
    parameters_ = s.parameters;
    simulation_ = s.simulation;
    initialState_ = s.initialState;
    launched_ = std::move(s.launched);
    cobwebStart_ = s.cobwebStart;
    presetName_ = s.preset;
    presetPaperCase_.reset();
    presetModified_ = false;
    if (const Preset* pr = presetName_.isEmpty() ? nullptr : findPreset(presetName_.toStdString())) {
        if (!pr->paperCase.empty())
            if (const PaperCase* c = findPaperCase(pr->paperCase)) presetPaperCase_ = *c;
        presetModified_ = pr->parameters != parameters_ || pr->simulation != simulation_ ||
                          pr->initialState != initialState_;
    }
    emit accepted();
    emit presetChanged(presetName_);
    emit stateChanged();
    emit launchedCountChanged(int(launched_.size()));
    scheduleCompute();
}

bool ExplorerModel::saveSession(const QString& fileName, QString* error, files::SpecialFiles special) const {
    return saveSessionFile(currentSession(), fileName, error, special);
}

bool ExplorerModel::loadSession(const QString& fileName, QString* error) {
    std::optional<Session> s = loadSessionFile(fileName, error);
    if (!s) return false;
    applySession(std::move(*s));
    return true;
}

}  // namespace stickslip::ui
