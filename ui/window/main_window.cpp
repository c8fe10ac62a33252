#include "ui/window/main_window.h"

#include "ui/window/analysis_controller.h"
#include "ui/window/analysis_panel.h"
#include "ui/model/autosave.h"
#include "ui/compute/compute_worker.h"
#include "ui/window/dock_title_bar.h"
#include "ui/model/explorer_model.h"
#include "ui/output/export.h"
#include "ui/window/export_dialog.h"
#include "ui/window/lessons.h"
#include "ui/window/parameter_panel.h"
#include "ui/window/playback_bar.h"
#include "ui/window/scene_presenter.h"
#include "ui/scene/reveal.h"
#include "ui/persist/settings.h"
#include "ui/style/style.h"
#include "ui/model/undo.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"

#include "core/presets.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QScreen>
#include <QShowEvent>
#include <QShortcut>
#include <QStatusBar>
#include <QStyle>
#include <QTabBar>
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QToolBar>
#include <QVBoxLayout>

#include <functional>
#include <tuple>


namespace stickslip::ui {

QString legendHtml();  // mainwindow_actions.cpp

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

const char* builtinHelp =
    "<h2>Stick-slip explorer</h2>"
    "<p>A servo (mass <i>m</i>) under PD or PID control with stick-slip friction. The question of "
    "the paper: which friction laws make the controller <b>hunt in a limit cycle</b> instead of "
    "settling?</p>"
    "<ol>"
    "<li><b>Fig. 4 (PD)</b>: choose the preset <i>fig4-pd</i>. Every trajectory spirals clockwise "
    "and stops on the black segment E<sub>PD</sub>: a steady-state error, never a limit cycle.</li>"
    "<li><b>Table 2 (PID, stiction)</b>: drag <b>K<sub>i</sub></b>. The mass sticks on both sides of "
    "the origin (orange) and the orbit grows into a limit cycle; the iteration map shows its "
    "amplitude as the fixed point where the curve crosses the diagonal.</li>"
    "<li><b>Table 3 (Coulomb)</b>: the same controller with Coulomb friction settles: the map's "
    "curve lies below the diagonal and its fixed point is (numerically) zero.</li>"
    "<li><b>Karnopp band vs. ideal</b>: switch the zero-velocity treatment. The band "
    "&alpha; enlarges the limit cycles; as &alpha; &rarr; 0 they approach the ideal ones.</li>"
    "</ol>"
    "<p><b>Mouse</b>: click in a phase plane to launch a trajectory from there; drag a rectangle "
    "to zoom, wheel to zoom, right-drag to pan, Esc to reset. Double-click a view's title bar (or "
    "Ctrl+M) to show it alone; F5 gives the presentation layout (phase plane and iteration map "
    "large).</p>";

}  // namespace

MainWindow::MainWindow(ExplorerModel* model, QWidget* parent)
    : QMainWindow(parent),
      model_(model ? model : new ExplorerModel(this)),
      presenter_(std::make_unique<ScenePresenter>(model_, [this] { return revealed(); })) {
    setObjectName(QStringLiteral("mainWindow"));
    // The icon is a resource of the executable (tests link the library alone).
    if (QFile::exists(QStringLiteral(":/stickslip/icons/stickslip-explorer.svg")))
        setWindowIcon(QIcon(QStringLiteral(":/stickslip/icons/stickslip-explorer.svg")));
    setDockNestingEnabled(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks |
                   QMainWindow::AllowTabbedDocks | QMainWindow::GroupedDragging);

    applyWindowPalette();  // the panels and menus in the theme too
    analysisController_ = new AnalysisController(model_, this);  // before the views it runs
    buildDocks();
    if (QDockWidget* analysis = docks_.value(QStringLiteral("analysis")))
        connect(analysis, &QDockWidget::visibilityChanged, this, [this] {
            if (!tearingDown_) updateMapWanted();
        });
    undo_ = new UndoController(model_, this);
    connect(panel_, &ParameterPanel::editStarted, undo_, &UndoController::beginGesture);
    connect(panel_, &ParameterPanel::editFinished, undo_, &UndoController::endGesture);
    buildActions();
    buildToolBar();
    buildStatusBar();
    buildPlayback();
    buildLessons();
    applyWindowPalette();  // again: the transport bar now exists
    applyDefaultLayout();
    defaultState_ = saveState();

    connect(model_, &ExplorerModel::sceneChanged, this, &MainWindow::showScene);
    connect(model_, &ExplorerModel::presetChanged, this, [this] {
        updatePresetCombo();
        updateTitle();
    });
    // The title's unsaved mark follows every change.
    connect(model_, &ExplorerModel::stateChanged, this, &MainWindow::updateTitle);
    connect(model_, &ExplorerModel::launchedCountChanged, this, &MainWindow::updateTitle);
    connect(model_, &ExplorerModel::rejected, this, &MainWindow::onRejected);
    connect(model_, &ExplorerModel::computeFailed, this, [this](const QString& message) {
        stopLabel_->setText(tr("computation failed: %1").arg(message));
    });
    connect(model_, &ExplorerModel::busyChanged, this, [this](bool busy) {
        if (busy) {
            if (!busyDelay_->isActive()) busyDelay_->start();
        } else {
            busyDelay_->stop();
            setBusyShown(false);
            timeLabel_->setText(
                tr("last compute %1 ms").arg(QString::number(model_->lastComputeMilliseconds(), 'f', 1)));
            analysis_->setComputeTime(model_->lastComputeMilliseconds());
        }
    });
    connect(model_, &ExplorerModel::stopReasonChanged, this,
            [this](const QString& text) { stopLabel_->setText(tr("stop: %1").arg(text)); });

    qApp->installEventFilter(this);
    updatePresetCombo();
    updateTitle();
    updateMapWanted();
    if (!views_.isEmpty()) setCurrentView(views_.first());
    if (model_->scene()) showScene(model_->scene());

    // Fit the screen (a 1920x1080 projector by default).
    QSize size(1920, 1080);
    if (QScreen* s = screen()) size = size.boundedTo(s->availableGeometry().size());
    resize(size);
}

MainWindow::~MainWindow() {
    // Left to QWidget, the docks would be deleted after this object's members (QWidget deletes
    // its children last) and report their hiding to lambdas that read docks_ and dockVisible_,
    // freed by then (heap corruption, seen as malloc_consolidate aborts). So: nothing of this
    // window hears the docks, the views or the model any more, and the docks (with the views and
    // panels in them) go now, while every member is still alive.
    tearingDown_ = true;
    qApp->removeEventFilter(this);
    if (model_) disconnect(model_, nullptr, this, nullptr);
    const QList<QDockWidget*> docks = docks_.values();
    for (QDockWidget* d : docks) {
        d->removeEventFilter(this);
        disconnect(d, nullptr, this, nullptr);
        if (QWidget* content = d->widget()) disconnect(content, nullptr, this, nullptr);
    }
    docks_.clear();
    views_.clear();
    dockVisible_.clear();
    presenter_->clear();
    current_.clear();
    qDeleteAll(docks);
    // The lesson's dock too, with nothing of this window listening.
    if (lessonDock_) {
        lessonDock_->removeEventFilter(this);
        disconnect(lessonDock_, nullptr, this, nullptr);
        disconnect(lessonPanel_, nullptr, this, nullptr);
        delete lessonDock_;
        lessonDock_ = nullptr;
        lessonPanel_ = nullptr;
    }
}

View* MainWindow::view(const QString& name) const {
    for (View* v : views_)
        if (v->viewName() == name) return v;
    return nullptr;
}

bool MainWindow::isViewShown(const QString& name) const {
    View* v = view(name);
    QDockWidget* d = dock(name);
    return v && d && !d->isHidden() && isVisible() && dockVisible_.value(v, true);
}

QDockWidget* MainWindow::dock(const QString& name) const { return docks_.value(name, nullptr); }

View* MainWindow::currentView() const {
    if (current_) return current_;
    return views_.isEmpty() ? nullptr : views_.first();
}

void MainWindow::setCurrentView(View* v) {
    if (!v || current_ == v) return;
    auto mark = [this](View* view, bool current) {
        QDockWidget* d = view ? docks_.value(view->viewName()) : nullptr;
        if (!d) return;
        // The tab of a tab group shows the marker, the title bar its tint.
        d->setWindowTitle(current ? QStringLiteral("\u25B8 ") + view->viewTitle() : view->viewTitle());
        if (auto* bar = dynamic_cast<DockTitleBar*>(d->titleBarWidget())) bar->setCurrent(current);
    };
    mark(current_, false);
    current_ = v;
    mark(v, true);
    currentLabel_->setText(tr("current view: %1").arg(v->viewTitle()));
}

void MainWindow::showScene(const ScenePtr& scene) {
    if (!scene) return;
    // The complete scene again with "real or the band's?": only the panel shows it (the views
    // keep what they drew; it is not another scene shown).
    if (scene->originUpdate && !scene->mapScanUpdate) {
        if (model_->sceneComplete()) analysis_->setScene(scene);
        return;
    }
    const bool windowShown = isVisible();
    std::vector<View*> shown;
    for (View* v : std::as_const(views_))
        if (!windowShown || dockVisible_.value(v, true)) shown.push_back(v);
    presenter_->present(shown);
    if (presenter_->panelFollows()) analysis_->setScene(scene, model_->lastComputeMilliseconds());
    ++scenesShown_;
    emit sceneShown(scene);
}

void MainWindow::setRevealed(bool revealed) {
    if (revealed_ == revealed) return;
    revealed_ = revealed;
    updateRevealAction();
    for (View* v : std::as_const(views_)) {
        presenter_->forget(v);  // redrawn with or without the answer
        if (!isVisible() || dockVisible_.value(v, true)) presenter_->push(v, true);
    }
    statusBar()->showMessage(revealed_ ? tr("Revealed") : tr("Hidden: let the class predict, then press R"), 4000);
}

void MainWindow::setPresentationMode(bool on) {
    if (on == presentationMode_) return;
    // The lesson keys of the playback clock: Space, Left and Right, only in presentation mode (in
    // the normal window they belong to the panel's fields; there the bar's own keys work).
    if (on && !action(QStringLiteral("action_presentationPlay")) && playbackBar_) {
        auto add = [this](const char* name, const QString& text, const QKeySequence& key, QAction* target) {
            auto* a = new QAction(text, this);
            a->setObjectName(QLatin1String(name));
            a->setShortcut(key);
            a->setShortcutContext(Qt::WindowShortcut);
            connect(a, &QAction::triggered, target, &QAction::trigger);
            addAction(a);
        };
        add("action_presentationPlay", tr("Play or pause"), QKeySequence(Qt::Key_Space), playbackBar_->playAction());
        add("action_presentationBack", tr("Step back"), QKeySequence(Qt::Key_Left), playbackBar_->stepBackAction());
        add("action_presentationForward", tr("Step forward"), QKeySequence(Qt::Key_Right),
            playbackBar_->stepForwardAction());
    }
    // Text, pens and markers of the views at the projector's scale (style::textScale()); the panel
    // reduced to the lesson's controls, the lesson's buttons large.
    setCurrentTextScale(on ? style::presentationScale : 1.0);
    rebuildViews();
    panel_->setPresentationMode(on);
    if (lessonPanel_) lessonPanel_->setPresentationMode(on);
    if (on) {
        fullScreenBeforePresentation_ = isFullScreen();
        presentationMode_ = true;
        revealed_ = true;
        setPresentationLayout(true);
        setRevealed(false);
        // A running lesson stays, above the lesson's controls, its answer hidden with the views'.
        if (lessonRunning_) lessonPanel_->setRevealed(false);
        if (!fullScreenBeforePresentation_) showFullScreen();
    } else {
        presentationMode_ = false;
        revealed_ = false;
        setRevealed(true);
        setPresentationLayout(false);
        if (!fullScreenBeforePresentation_) showNormal();
    }
    showPresentationBar(on);  // after the layout: leaving it restores the toolbars it had
    for (const char* name : {"action_leavePresentation", "action_presentationPlay", "action_presentationBack",
                             "action_presentationForward"})
        if (QAction* a = action(QLatin1String(name))) a->setEnabled(on);
    updateRevealAction();
    if (QAction* a = action(QStringLiteral("action_presentationMode"))) {
        const QSignalBlocker block(a);
        a->setChecked(on);
    }
}

void MainWindow::showPresentationBar(bool on) {
    if (on && !presentationBar_) {
        // The lesson's buttons, large enough to hit on a touch screen or from the lectern
        // (>= presentationHitTarget pixels): go to start, step back, play or pause, step forward,
        // reveal, leave.
        presentationBar_ = new QToolBar(tr("Presentation"), this);
        presentationBar_->setObjectName(QStringLiteral("toolbar_presentation"));
        presentationBar_->setMovable(false);
        presentationBar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
        presentationBar_->setIconSize(QSize(32, 32));
        QFont f = presentationBar_->font();
        f.setPointSizeF(f.pointSizeF() * 1.4);
        presentationBar_->setFont(f);
        const QList<QAction*> actions{playbackBar_ ? playbackBar_->goToStartAction() : nullptr,
                                      playbackBar_ ? playbackBar_->stepBackAction() : nullptr,
                                      playbackBar_ ? playbackBar_->playAction() : nullptr,
                                      playbackBar_ ? playbackBar_->stepForwardAction() : nullptr,
                                      action(QStringLiteral("action_reveal")),
                                      action(QStringLiteral("action_leavePresentation"))};
        for (QAction* a : actions) {
            if (!a) continue;
            presentationBar_->addAction(a);
            if (QWidget* w = presentationBar_->widgetForAction(a))
                w->setMinimumSize(presentationHitTarget, presentationHitTarget);
        }
        addToolBarBreak(Qt::TopToolBarArea);
        addToolBar(Qt::TopToolBarArea, presentationBar_);
    }
    if (presentationBar_) {
        // The standard transport icons are dark glyphs: on the dark theme's panels, words alone.
        presentationBar_->setToolButtonStyle(style::darkBackground() ? Qt::ToolButtonTextOnly
                                                                     : Qt::ToolButtonTextBesideIcon);
        presentationBar_->setVisible(on);
    }
    // The main toolbar (presets, export, the colour key) is not what a lesson needs.
    if (auto* main = findChild<QToolBar*>(QStringLiteral("toolbar_main"))) main->setVisible(!on);
}

void MainWindow::setTheme(ThemeName theme, bool remember) {
    setCurrentTheme(theme);
    applyWindowPalette();
    if (remember && settings_) settings_->setTheme(theme);
    if (QAction* a = action(QStringLiteral("theme_") + themeKey(theme))) {
        const QSignalBlocker block(a);
        a->setChecked(true);
    }
    rebuildViews();
    // The colour key and the analysis panel's coloured verdicts in the theme's colours.
    if (auto* key = findChild<QLabel*>(QStringLiteral("modeLegend"))) key->setText(legendHtml());
    if (model_->scene()) analysis_->setScene(model_->scene());
    statusBar()->showMessage(tr("Theme: %1").arg(themeKey(theme)), 3000);
}

void MainWindow::applyWindowPalette() {
    const ThemeName theme = currentTheme().name;
    applyApplicationPalette(theme);
    if (theme == ThemeName::Dark) {
        // The window's own too: its panels, docks and dialogs inherit it whatever the platform
        // theme does with the application's.
        setPalette(QApplication::palette());
    } else if (testAttribute(Qt::WA_SetPalette)) {
        // Back to the desktop's, following it again.
        setPalette(QPalette());
        setAttribute(Qt::WA_SetPalette, false);
        QEvent change(QEvent::ApplicationPaletteChange);
        QApplication::sendEvent(this, &change);
    }
    // The standard transport icons are dark glyphs: on the dark theme's panels, words instead.
    if (playbackBar_)
        playbackBar_->setToolButtonStyle(theme == ThemeName::Dark ? Qt::ToolButtonTextOnly : Qt::ToolButtonIconOnly);
}

void MainWindow::rebuildViews() {
    const QString currentName = current_ ? current_->viewName() : QString();
    current_.clear();
    for (int i = 0; i < views_.size(); ++i) {
        View* old = views_[i];
        const QString name = old->viewName();
        View* v = createView(name, this);
        if (!v) continue;
        v->setObjectName(old->objectName());
        v->setMinimumSize(old->minimumSize());
        wireView(v);  // as a view made with the window: launches; the sweep's and atlas's jobs and clicks
        dockVisible_.insert(v, dockVisible_.value(old, true));
        dockVisible_.remove(old);
        presenter_->forget(old);
        views_[i] = v;
        if (QDockWidget* d = docks_.value(name)) d->setWidget(v);
        disconnect(old, nullptr, this, nullptr);
        disconnect(old, nullptr, model_, nullptr);
        analysisController_->detach(old);  // its job cancelled: the new view runs its own
        old->hide();
        old->deleteLater();  // it may be on the stack (a key event in it)
    }
    for (View* v : std::as_const(views_)) {
        v->setPlayhead(model_->playback()->time());
        if (!isVisible() || dockVisible_.value(v, true)) presenter_->push(v, true);
    }
    if (View* v = view(currentName)) setCurrentView(v);
    else if (!views_.isEmpty()) setCurrentView(views_.first());
    updateMapWanted();
}

void MainWindow::updateMapWanted() {
    bool wanted = false;
    for (View* v : std::as_const(views_)) {
        if (!v->needsMap()) continue;
        QDockWidget* d = docks_.value(v->viewName());
        const bool shown = isVisible() ? (dockVisible_.value(v, true) && d && !d->isHidden())
                                       : (d && !d->isHidden());
        wanted = wanted || shown;
    }
    model_->setMapWanted(wanted);
    // "Real or the band's?" only for the analysis panel, while it is on screen.
    QDockWidget* analysis = docks_.value(QStringLiteral("analysis"));
    model_->setOriginWanted(analysis && (isVisible() ? analysis->isVisible() : !analysis->isHidden()));
}

void MainWindow::updateTitle() {
    // As desktop programs name their document: the session file (when there is one) with "*"
    // while the model holds changes not saved (hasUnsavedChanges: since the last save or load,
    // or since the window started), the preset it started from, then the program. Whether the
    // values still are the preset's is said by the preset box ("(modified)").
    QString preset = model_->presetName();
    preset = preset.isEmpty() ? tr("custom values") : tr("preset %1").arg(preset);
    // "[*]" is where Qt shows the "*" of setWindowModified.
    setWindowTitle(sessionFile_.isEmpty()
                       ? tr("%1[*] \u2014 Stick-slip explorer").arg(preset)
                       : tr("%1[*] \u2014 %2 \u2014 Stick-slip explorer").arg(QFileInfo(sessionFile_).fileName(), preset));
    setWindowModified(hasUnsavedChanges());
}

void MainWindow::updatePresetCombo() {
    for (QAction* a : presetActions_)
        a->setChecked(a->objectName() == QStringLiteral("preset_") + model_->presetName());
    const QSignalBlocker block(presetCombo_);
    const int i = presetCombo_->findData(model_->presetName());
    presetCombo_->setCurrentIndex(i);
    if (i >= 0) {
        const Preset* p = findPreset(model_->presetName().toStdString());
        QString text = p ? qs(p->description) : model_->presetName();
        if (model_->presetModified()) text += tr(" (modified)");
        presetCombo_->setItemText(i, text);
    }
    // Other items keep their plain descriptions.
    for (int k = 0; k < presetCombo_->count(); ++k) {
        if (k == i) continue;
        if (const Preset* p = findPreset(presetCombo_->itemData(k).toString().toStdString()))
            presetCombo_->setItemText(k, qs(p->description));
    }
}

void MainWindow::onRejected(const QString&, const QString& message) {
    statusBar()->showMessage(tr("Not applied: %1").arg(message), 6000);
}

bool MainWindow::exportViewTo(const QString& viewName, const QString& fileName, QSize sizePx,
                              int dpi, QString* error) {
    View* v = view(viewName);
    if (!v) {
        if (error) *error = tr("unknown view '%1'").arg(viewName);
        return false;
    }
    presenter_->push(v, true);  // a hidden view may hold an older scene
    return exportView(*v, fileName, sizePx, dpi, error);
}

void MainWindow::copyViewToClipboard(const QString& viewName) {
    View* v = viewName.isEmpty() ? currentView() : view(viewName);
    if (!v) return;
    presenter_->push(v, true);
    QSize size = v->size();
    if (size.width() < 1200 && size.width() > 0) size = size * (1200.0 / size.width());
    if (size.isEmpty()) size = QSize(1200, 900);
    const QImage image = renderViewImage(*v, size);
    QApplication::clipboard()->setImage(image);
    statusBar()->showMessage(tr("Copied \u201C%1\u201D to the clipboard (%2 \u00D7 %3)")
                                 .arg(v->viewTitle())
                                 .arg(image.width())
                                 .arg(image.height()),
                             4000);
}

bool MainWindow::saveSessionTo(const QString& fileName, QString* error) {
    QString why;
    const bool ok = model_->saveSession(fileName, &why);
    if (error) *error = why;
    if (!ok) statusBar()->showMessage(tr("Session not saved: %1").arg(why), 10000);
    if (ok) {
        rememberSession(fileName);
        sessionFile_ = fileName;
        if (autosave_) autosave_->setBaseline();  // saved: nothing unsaved any more
        updateTitle();
    }
    return ok;
}

void MainWindow::adoptSessionFile(const QString& fileName) {
    rememberSession(fileName);
    sessionFile_ = fileName;
    if (autosave_) autosave_->setBaseline();
    updateTitle();
}

bool MainWindow::loadSessionFrom(const QString& fileName, QString* error, bool interactive) {
    if (interactive &&
        !confirmLeaving(tr("The parameters differ from the last saved session. Save them before loading %1?")
                            .arg(QFileInfo(fileName).fileName()),
                        tr("The session was not saved; %1 was not loaded.").arg(QFileInfo(fileName).fileName()))) {
        if (error) *error = tr("not loaded: the unsaved changes were kept");
        return false;
    }
    QString why;
    const bool ok = model_->loadSession(fileName, &why);
    if (!ok) {
        if (error) *error = why;
        if (interactive)
            QMessageBox::warning(this, tr("Session not loaded"),
                                 tr("The session was not loaded; the current one is kept.\n\n%1")
                                     .arg(why));
        statusBar()->showMessage(tr("Session not loaded: %1").arg(why), 8000);
        if (settings_ && !QFileInfo::exists(fileName)) settings_->removeRecentSession(fileName);
    } else {
        rememberSession(fileName);
        sessionFile_ = fileName;
        if (autosave_) autosave_->setBaseline();
        updateTitle();
        statusBar()->showMessage(tr("Loaded %1").arg(QDir::toNativeSeparators(fileName)), 4000);
    }
    return ok;
}

void MainWindow::exportInteractive() {
    QStringList names, titles;
    for (View* v : std::as_const(views_)) {
        names << v->viewName();
        titles << v->viewTitle();
    }
    View* cur = currentView();
    ExportDialog dialog(names, titles, cur ? cur->viewName() : QString(), this);
    const QString dir = lastDirectory_.isEmpty() ? QDir::homePath() : lastDirectory_;
    dialog.setFileName(QDir(dir).filePath((cur ? cur->viewName() : QStringLiteral("view")) +
                                          QStringLiteral(".png")));
    if (dialog.exec() != QDialog::Accepted) return;
    rememberDirectory(dialog.fileName());
    QString error;
    if (exportViewTo(dialog.viewName(), dialog.fileName(), dialog.sizePx(), dialog.dpi(), &error))
        statusBar()->showMessage(tr("Exported to %1").arg(QDir::toNativeSeparators(dialog.fileName())), 5000);
    else {
        statusBar()->showMessage(tr("Export failed: %1").arg(error), 10000);
        ask(tr("Export failed"), error, QMessageBox::Ok);
    }
}

void MainWindow::saveInteractive() {
    const QString dir = lastDirectory_.isEmpty() ? QDir::homePath() : lastDirectory_;
    const QString f = saveFileChooser_ ? saveFileChooser_()
                                       : QFileDialog::getSaveFileName(this, tr("Save session"),
                                                                      QDir(dir).filePath(QStringLiteral("session.json")),
                                                                      tr("Session (*.json)"));
    if (f.isEmpty()) return;
    QString error;
    if (saveSessionTo(f, &error))
        statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(f)), 4000);
    else  // the status bar says it too (saveSessionTo)
        ask(tr("Session not saved"), tr("The session was not saved; the file is as it was.\n\n%1").arg(error),
            QMessageBox::Ok);
}

void MainWindow::loadInteractive() {
    const QString dir = lastDirectory_.isEmpty() ? QDir::homePath() : lastDirectory_;
    const QString f = QFileDialog::getOpenFileName(this, tr("Load session"), dir,
                                                   tr("Session (*.json);;All files (*)"));
    if (f.isEmpty()) return;
    loadSessionFrom(f, nullptr, true);
}

void MainWindow::showHelp() {
    QString html = QString::fromUtf8(builtinHelp);
    QFile file(QStringLiteral(":/stickslip/help.html"));
    if (file.open(QIODevice::ReadOnly)) html = QString::fromUtf8(file.readAll());
    QDialog dialog(this);
    dialog.setWindowTitle(tr("What to try"));
    auto* layout = new QVBoxLayout(&dialog);
    auto* text = new QTextBrowser(&dialog);
    text->setHtml(html);
    text->setOpenExternalLinks(false);
    layout->addWidget(text);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    layout->addWidget(buttons);
    dialog.resize(760, 640);
    dialog.exec();
}

void MainWindow::showHtmlPage(const QString& title, const QString& resource) {
    QFile file(resource);
    if (!file.open(QIODevice::ReadOnly)) return;
    QDialog dialog(this);
    dialog.setWindowTitle(title);
    auto* layout = new QVBoxLayout(&dialog);
    auto* text = new QTextBrowser(&dialog);
    text->setHtml(QString::fromUtf8(file.readAll()));
    layout->addWidget(text);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    layout->addWidget(buttons);
    dialog.resize(820, 700);
    dialog.exec();
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    if (tearingDown_) return QMainWindow::eventFilter(watched, event);
    if (event->type() == QEvent::ApplicationPaletteChange && watched == this) {
        // The colour key's swatches follow the desktop theme.
        if (auto* key = findChild<QLabel*>(QStringLiteral("modeLegend"))) key->setText(legendHtml());
    }
    if (watched == lessonDock_ && event->type() == QEvent::Close) {
        // The dock's close button ends the lesson.
        QTimer::singleShot(0, this, [this] {
            if (!tearingDown_ && lessonDock_->isHidden()) endLesson();
        });
    }
    if (event->type() == QEvent::MouseButtonPress) {
        // A click on the tab of a view's dock in a tab group makes that view the current one,
        // as a click into the view does (also on the tab already in front).
        if (auto* bar = qobject_cast<QTabBar*>(watched)) {
            bool ours = false;
            for (QWidget* w = bar->parentWidget(); w && !ours; w = w->parentWidget()) ours = w == this;
            const int tab = ours ? bar->tabAt(static_cast<QMouseEvent*>(event)->position().toPoint()) : -1;
            if (tab >= 0) {
                const QString title = bar->tabText(tab);
                for (View* v : std::as_const(views_)) {
                    QDockWidget* d = docks_.value(v->viewName());
                    if (d && d->windowTitle() == title) {
                        setCurrentView(v);
                        break;
                    }
                }
            }
        }
    }
    if (event->type() == QEvent::MouseButtonDblClick) {
        if (auto* d = qobject_cast<QDockWidget*>(watched); d && d->widget()) {
            auto* me = static_cast<QMouseEvent*>(event);
            // Only the title bar: above the content widget.
            if (me->position().y() < d->widget()->geometry().top()) {
                for (View* v : std::as_const(views_)) {
                    if (docks_.value(v->viewName()) == d) {
                        if (d->isFloating()) break;  // floating: keep Qt's re-dock
                        maximiseView(maximised_ == v->viewName() ? QString() : v->viewName());
                        return true;
                    }
                }
            }
        }
    } else if (event->type() == QEvent::MouseButtonPress && watched->isWidgetType()) {
        for (auto* w = static_cast<QWidget*>(watched); w; w = w->parentWidget()) {
            if (auto* v = qobject_cast<View*>(w)) {
                if (views_.contains(v)) setCurrentView(v);
                break;
            }
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

}  // namespace stickslip::ui
