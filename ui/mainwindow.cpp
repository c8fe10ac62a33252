#include "ui/mainwindow.h"

#include "ui/analysispanel.h"
#include "ui/explorermodel.h"
#include "ui/export.h"
#include "ui/exportdialog.h"
#include "ui/parameterpanel.h"
#include "ui/style.h"
#include "ui/view.h"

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
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <tuple>

namespace stickslip::ui {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

// The colour key every view shares (style.h), for the toolbar.
QString legendHtml() {
    auto swatch = [](const QColor& c, const QString& text, const QString& glyph) {
        return QStringLiteral("<span style='color:%1; font-size:16pt'>%2</span>&nbsp;%3")
            .arg(c.name(), glyph, text.toHtmlEscaped());
    };
    const QString square = QStringLiteral("\u25A0");
    const QString line = QStringLiteral("\u2501");
    QStringList parts{
        swatch(style::modeColor(Mode::Stick), style::modeLabel(Mode::Stick), square),
        swatch(style::modeColor(Mode::SlipPositive), style::modeLabel(Mode::SlipPositive), square),
        swatch(style::modeColor(Mode::SlipNegative), style::modeLabel(Mode::SlipNegative), square),
        swatch(style::stickingBandBorder(), QObject::tr("sticking band S"), square),
        swatch(style::equilibriumSet(), QObject::tr("equilibrium set E"), line),
        swatch(style::launchedAccent(), QObject::tr("launched"), line),
    };
    return parts.join(QStringLiteral("&nbsp;&nbsp;&nbsp;"));
}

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
    "Ctrl+M) to show it alone.</p>";

}  // namespace

MainWindow::MainWindow(ExplorerModel* model, QWidget* parent)
    : QMainWindow(parent), model_(model ? model : new ExplorerModel(this)) {
    setObjectName(QStringLiteral("mainWindow"));
    // The icon is a resource of the executable (tests link the library alone).
    if (QFile::exists(QStringLiteral(":/stickslip/icons/stickslip-explorer.svg")))
        setWindowIcon(QIcon(QStringLiteral(":/stickslip/icons/stickslip-explorer.svg")));
    setDockNestingEnabled(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks |
                   QMainWindow::AllowTabbedDocks | QMainWindow::GroupedDragging);

    buildDocks();
    buildActions();
    buildToolBar();
    buildStatusBar();
    applyDefaultLayout();
    defaultState_ = saveState();

    connect(model_, &ExplorerModel::sceneChanged, this, &MainWindow::showScene);
    connect(model_, &ExplorerModel::presetChanged, this, [this] {
        updatePresetCombo();
        updateTitle();
    });
    connect(model_, &ExplorerModel::rejected, this, &MainWindow::onRejected);
    connect(model_, &ExplorerModel::computeFailed, this, [this](const QString& message) {
        stopLabel_->setText(tr("computation failed: %1").arg(message));
    });
    connect(model_, &ExplorerModel::busyChanged, this, [this](bool busy) {
        if (busy) {
            if (!busyDelay_->isActive()) busyDelay_->start();
        } else {
            busyDelay_->stop();
            busyLabel_->setText(tr("\u25CF ready"));
            busyLabel_->setStyleSheet(QStringLiteral("color: #007A4D;"));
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
    qApp->removeEventFilter(this);
    // The docks outlive this object's members (QWidget deletes its children last) and report
    // their hiding: nothing may reach the lambdas that use those members.
    for (QDockWidget* d : std::as_const(docks_)) disconnect(d, nullptr, this, nullptr);
    disconnect(model_, nullptr, this, nullptr);
}

void MainWindow::buildDocks() {
    auto makeDock = [this](const QString& key, const QString& title, QWidget* content) {
        auto* dock = new QDockWidget(title, this);
        dock->setObjectName(QStringLiteral("dock_") + key);
        dock->setWidget(content);
        dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                          QDockWidget::DockWidgetFloatable);
        dock->installEventFilter(this);
        docks_.insert(key, dock);
        return dock;
    };

    panel_ = new ParameterPanel(model_, this);
    panel_->setMinimumWidth(360);
    makeDock(QStringLiteral("parameters"), tr("Parameters"), panel_);
    analysis_ = new AnalysisPanel(this);
    analysis_->setMinimumSize(300, 200);
    makeDock(QStringLiteral("analysis"), tr("Analysis"), analysis_);

    for (const QString& name : viewNames()) {
        View* v = createView(name, this);
        if (!v) continue;
        v->setObjectName(QStringLiteral("view_") + name);
        // The views' own minimum size hints (legends, titles) would add up to more than a
        // 1920x1080 screen; let the layout shrink them.
        v->setMinimumSize(260, 200);
        views_ << v;
        dockVisible_.insert(v, true);
        QDockWidget* dock = makeDock(name, v->viewTitle(), v);
        dock->setToolTip(tr("Double-click the title bar to show this view alone"));
        connect(v, &View::launchRequested, model_, &ExplorerModel::launch);
        connect(dock, &QDockWidget::visibilityChanged, this, [this, v](bool visible) {
            dockVisible_[v] = visible;
            if (visible) pushScene(v);
            updateMapWanted();
        });
    }
}

void MainWindow::applyDefaultLayout() {
    for (QDockWidget* d : std::as_const(docks_)) {
        d->setFloating(false);
        d->show();
    }
    QDockWidget* params = docks_.value(QStringLiteral("parameters"));
    QDockWidget* analysis = docks_.value(QStringLiteral("analysis"));
    addDockWidget(Qt::LeftDockWidgetArea, params);
    addDockWidget(Qt::LeftDockWidgetArea, analysis);

    // Parameters | two columns of views | the 3-D view above the analysis. The views a lesson uses
    // most are in front; the others share their tab group.
    auto d = [this](const char* name) { return docks_.value(QLatin1String(name)); };
    QDockWidget* xv = d("phase-xv");
    QDockWidget* stick = d("sticking-plane");
    QDockWidget* p3d = d("phase-3d");
    QDockWidget* time = d("time");
    QDockWidget* map = d("iteration-map");
    QDockWidget* law = d("friction-law");
    QDockWidget* yv = d("phase-yv");
    QDockWidget* previous = params;
    for (QDockWidget* dock : {xv, stick, p3d}) {
        if (!dock) continue;
        addDockWidget(Qt::LeftDockWidgetArea, dock);
        splitDockWidget(previous, dock, Qt::Horizontal);
        previous = dock;
    }
    const std::pair<QDockWidget*, QDockWidget*> below[] = {{xv, time}, {stick, map}, {p3d, analysis}};
    for (auto [upper, lower] : below) {
        if (!upper || !lower) continue;
        addDockWidget(Qt::LeftDockWidgetArea, lower);
        splitDockWidget(upper, lower, Qt::Vertical);
    }
    if (stick && yv) tabifyDockWidget(stick, yv);
    if (time && law) tabifyDockWidget(time, law);
    if (stick) stick->raise();
    if (time) time->raise();
    // A view not placed above (a new one) joins the phase-xv tab group.
    for (View* v : std::as_const(views_)) {
        QDockWidget* dock = docks_.value(v->viewName());
        if (!dock || dock == xv || dock == stick || dock == p3d || dock == time || dock == map ||
            dock == law || dock == yv)
            continue;
        if (xv) tabifyDockWidget(xv, dock);
    }
    if (xv) xv->raise();
    for (QDockWidget* dock : std::as_const(docks_)) dock->show();
    if (stick) stick->raise();
    if (time) time->raise();
    applyDefaultSizes();
}

void MainWindow::applyDefaultSizes() {
    // For 1920 px: the panel 400, two columns of views, the right column (3-D view above the
    // analysis) 420; heights split evenly. Only effective once the window has its size.
    auto d = [this](const char* name) { return docks_.value(QLatin1String(name)); };
    QList<QDockWidget*> row;
    QList<int> widths;
    const int w = width() > 0 ? width() : 1920;
    const int side = 400, right = 420;
    const int column = std::max(300, (w - side - right) / 2);
    for (auto [name, width] : {std::pair{"parameters", side}, std::pair{"phase-xv", column},
                               std::pair{"sticking-plane", column}, std::pair{"phase-3d", right}}) {
        if (QDockWidget* dock = d(name); dock && !dock->isHidden() && !dock->isFloating()) {
            row << dock;
            widths << width;
        }
    }
    resizeDocks(row, widths, Qt::Horizontal);
    const int h = std::max(400, height() - 120);
    const std::tuple<const char*, const char*, double> columns[] = {
        {"phase-xv", "time", 0.5}, {"sticking-plane", "iteration-map", 0.5},
        // The analysis needs more height than the 3-D view needs.
        {"phase-3d", "analysis", 0.4}};
    for (auto [upper, lower, share] : columns) {
        QDockWidget* a = d(upper);
        QDockWidget* b = d(lower);
        const int top = int(h * share);
        if (a && b && !a->isHidden() && !b->isHidden()) resizeDocks({a, b}, {top, h - top}, Qt::Vertical);
    }
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (!shownOnce_) {
        shownOnce_ = true;
        // The dock sizes need the window's final geometry.
        QTimer::singleShot(0, this, [this] {
            applyDefaultSizes();
            defaultState_ = saveState();
        });
    }
}

void MainWindow::restoreDefaultLayout() {
    maximised_.clear();
    for (QAction* a : maximiseMenu_->actions()) a->setChecked(false);
    applyDefaultLayout();
}

QAction* MainWindow::action(const QString& objectName) const {
    return findChild<QAction*>(objectName);
}

void MainWindow::buildActions() {
    QStyle* st = style();
    auto make = [this](const QString& name, const QString& text, const QKeySequence& key,
                       const QIcon& icon = {}) {
        auto* a = new QAction(icon, text, this);
        a->setObjectName(name);
        if (!key.isEmpty()) a->setShortcut(key);
        return a;
    };

    QAction* save = make(QStringLiteral("action_save"), tr("&Save session\u2026"), QKeySequence::Save,
                         st->standardIcon(QStyle::SP_DialogSaveButton));
    connect(save, &QAction::triggered, this, &MainWindow::saveInteractive);
    QAction* load = make(QStringLiteral("action_load"), tr("&Load session\u2026"), QKeySequence::Open,
                         st->standardIcon(QStyle::SP_DialogOpenButton));
    connect(load, &QAction::triggered, this, &MainWindow::loadInteractive);
    QAction* exportAct = make(QStringLiteral("action_export"), tr("&Export view\u2026"),
                              QKeySequence(Qt::CTRL | Qt::Key_E),
                              st->standardIcon(QStyle::SP_DriveFDIcon));
    connect(exportAct, &QAction::triggered, this, &MainWindow::exportInteractive);
    QAction* copy = make(QStringLiteral("action_copy"), tr("&Copy view"),
                         QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C),
                         st->standardIcon(QStyle::SP_FileDialogContentsView));
    connect(copy, &QAction::triggered, this, [this] { copyViewToClipboard(); });
    QAction* quit = make(QStringLiteral("action_quit"), tr("&Quit"), QKeySequence::Quit);
    connect(quit, &QAction::triggered, this, &QWidget::close);

    QAction* resetZoom = make(QStringLiteral("action_resetZoom"), tr("&Reset zoom"),
                              QKeySequence(Qt::CTRL | Qt::Key_0),
                              st->standardIcon(QStyle::SP_BrowserReload));
    resetZoom->setToolTip(tr("Show the whole picture in every view (Ctrl+0)"));
    connect(resetZoom, &QAction::triggered, this, [this] {
        for (View* v : std::as_const(views_)) v->resetZoom();
    });
    QAction* clear = make(QStringLiteral("action_clearLaunched"), tr("C&lear launched"),
                          QKeySequence(Qt::CTRL | Qt::Key_L),
                          st->standardIcon(QStyle::SP_DialogResetButton));
    clear->setToolTip(tr("Remove the trajectories launched by clicking (Ctrl+L)"));
    connect(clear, &QAction::triggered, model_, &ExplorerModel::clearLaunched);

    QAction* maximise = make(QStringLiteral("action_maximise"), tr("&Maximise current view"),
                             QKeySequence(Qt::CTRL | Qt::Key_M));
    maximise->setToolTip(tr("Show the current view alone; again to go back (Ctrl+M)"));
    connect(maximise, &QAction::triggered, this, [this] {
        View* v = currentView();
        maximiseView(maximised_.isEmpty() && v ? v->viewName() : QString());
    });
    QAction* resetLayout = make(QStringLiteral("action_resetLayout"), tr("Reset &layout"), {});
    connect(resetLayout, &QAction::triggered, this, &MainWindow::restoreDefaultLayout);
    QAction* fullScreen = make(QStringLiteral("action_fullScreen"), tr("&Full screen"),
                               QKeySequence::FullScreen);
    fullScreen->setCheckable(true);
    connect(fullScreen, &QAction::toggled, this, [this](bool on) {
        if (on) showFullScreen();
        else showNormal();
    });
    QAction* help = make(QStringLiteral("action_help"), tr("&What to try\u2026"),
                         QKeySequence::HelpContents);
    connect(help, &QAction::triggered, this, &MainWindow::showHelp);

    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(load);
    file->addAction(save);
    file->addSeparator();
    file->addAction(exportAct);
    file->addAction(copy);
    file->addSeparator();
    file->addAction(quit);

    QMenu* presetMenu = menuBar()->addMenu(tr("&Presets"));
    for (const Preset& p : presets()) {
        const QString name = qs(p.name);
        QAction* a = presetMenu->addAction(QStringLiteral("%1 \u2014 %2").arg(name, qs(p.description)));
        a->setObjectName(QStringLiteral("preset_") + name);
        connect(a, &QAction::triggered, this, [this, name] { model_->applyPreset(name); });
    }

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    for (const QString& key : {QStringLiteral("parameters"), QStringLiteral("analysis")})
        if (QDockWidget* d = docks_.value(key)) viewMenu_->addAction(d->toggleViewAction());
    viewMenu_->addSeparator();
    for (View* v : std::as_const(views_)) viewMenu_->addAction(docks_.value(v->viewName())->toggleViewAction());
    viewMenu_->addSeparator();
    maximiseMenu_ = viewMenu_->addMenu(tr("Show &alone"));
    for (View* v : std::as_const(views_)) {
        const QString name = v->viewName();
        QAction* a = maximiseMenu_->addAction(v->viewTitle());
        a->setObjectName(QStringLiteral("maximise_") + name);
        a->setCheckable(true);
        connect(a, &QAction::triggered, this, [this, name] { maximiseView(maximised_ == name ? QString() : name); });
    }
    viewMenu_->addAction(maximise);
    viewMenu_->addAction(resetLayout);
    viewMenu_->addAction(fullScreen);
    viewMenu_->addSeparator();
    viewMenu_->addAction(resetZoom);
    viewMenu_->addAction(clear);

    QMenu* helpMenu = menuBar()->addMenu(tr("&Help"));
    helpMenu->addAction(help);
}

void MainWindow::buildToolBar() {
    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("toolbar_main"));
    bar->setMovable(false);
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    bar->setIconSize(QSize(20, 20));

    auto* presetLabel = new QLabel(tr(" Preset: "), bar);
    bar->addWidget(presetLabel);
    presetCombo_ = new QComboBox(bar);
    presetCombo_->setObjectName(QStringLiteral("combo_preset"));
    presetCombo_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    for (const Preset& p : presets()) {
        presetCombo_->addItem(qs(p.description), qs(p.name));
        presetCombo_->setItemData(presetCombo_->count() - 1,
                                  tr("preset \"%1\" (--preset %1)").arg(qs(p.name)), Qt::ToolTipRole);
    }
    presetCombo_->setToolTip(tr("Choose a starting point: the paper's cases and figures"));
    bar->addWidget(presetCombo_);
    connect(presetCombo_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
        model_->applyPreset(presetCombo_->itemData(index).toString());
    });
    bar->addSeparator();
    bar->addAction(action(QStringLiteral("action_resetZoom")));
    bar->addAction(action(QStringLiteral("action_clearLaunched")));
    bar->addSeparator();
    bar->addAction(action(QStringLiteral("action_export")));
    bar->addAction(action(QStringLiteral("action_copy")));
    bar->addSeparator();
    bar->addAction(action(QStringLiteral("action_load")));
    bar->addAction(action(QStringLiteral("action_save")));


    // The colour key sits in the menu bar's free space, always in view.
    auto* legend = new QLabel(legendHtml(), menuBar());
    legend->setObjectName(QStringLiteral("modeLegend"));
    legend->setTextFormat(Qt::RichText);
    legend->setContentsMargins(0, 0, 10, 0);
    legend->setToolTip(tr("Colours mean the same in every view"));
    menuBar()->setCornerWidget(legend, Qt::TopRightCorner);
}

void MainWindow::buildStatusBar() {
    QStatusBar* bar = statusBar();
    busyLabel_ = new QLabel(tr("\u25CF ready"), bar);
    busyLabel_->setObjectName(QStringLiteral("status_busy"));
    busyLabel_->setMinimumWidth(130);
    busyLabel_->setStyleSheet(QStringLiteral("color: #007A4D;"));
    timeLabel_ = new QLabel(bar);
    timeLabel_->setObjectName(QStringLiteral("status_time"));
    timeLabel_->setMinimumWidth(170);
    stopLabel_ = new QLabel(bar);
    stopLabel_->setObjectName(QStringLiteral("status_stop"));
    currentLabel_ = new QLabel(bar);
    currentLabel_->setObjectName(QStringLiteral("status_current"));
    bar->addPermanentWidget(stopLabel_, 1);
    bar->addPermanentWidget(currentLabel_);
    bar->addPermanentWidget(timeLabel_);
    bar->addPermanentWidget(busyLabel_);

    // Only computations longer than this show "computing…", so that a dragged slider does not
    // make the status bar flicker.
    busyDelay_ = new QTimer(this);
    busyDelay_->setSingleShot(true);
    busyDelay_->setInterval(150);
    connect(busyDelay_, &QTimer::timeout, this, [this] {
        if (!model_->busy()) return;
        busyLabel_->setText(tr("\u25CC computing\u2026"));
        busyLabel_->setStyleSheet(QStringLiteral("color: #B36B00; font-weight: bold;"));
    });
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
    if (current_)
        if (QDockWidget* d = docks_.value(current_->viewName())) d->setWindowTitle(current_->viewTitle());
    current_ = v;
    if (QDockWidget* d = docks_.value(v->viewName()))
        d->setWindowTitle(QStringLiteral("\u25B8 ") + v->viewTitle());
    currentLabel_->setText(tr("current view: %1").arg(v->viewTitle()));
}

void MainWindow::maximiseView(const QString& name) {
    if (name.isEmpty() || name == maximised_) {
        if (!maximised_.isEmpty()) {
            maximised_.clear();
            restoreState(stateBeforeMaximise_);
        }
    } else {
        QDockWidget* target = docks_.value(name);
        if (!target) return;
        if (maximised_.isEmpty()) stateBeforeMaximise_ = saveState();
        QDockWidget* params = docks_.value(QStringLiteral("parameters"));
        const int panelWidth = params ? params->width() : 0;  // before the layout changes
        maximised_ = name;
        for (View* v : std::as_const(views_)) {
            QDockWidget* d = docks_.value(v->viewName());
            if (d != target) d->hide();
        }
        if (QDockWidget* a = docks_.value(QStringLiteral("analysis"))) a->hide();
        target->setFloating(false);
        // Out of its column and tab group, right of the panel: the tree is then simple enough
        // for resizeDocks (restoreState puts it back).
        if (params && !params->isHidden() && !params->isFloating()) {
            addDockWidget(Qt::LeftDockWidgetArea, target);
            splitDockWidget(params, target, Qt::Horizontal);
        }
        target->show();
        target->raise();
        // The panel keeps its width; the view takes the rest (once the layout has settled).
        if (params && !params->isHidden()) {
            QTimer::singleShot(0, this, [this, params, target, panelWidth] {
                if (maximised_.isEmpty()) return;
                resizeDocks({params, target}, {panelWidth, std::max(400, width() - panelWidth)},
                            Qt::Horizontal);
            });
        }
        if (View* v = view(name)) setCurrentView(v);
    }
    for (QAction* a : maximiseMenu_->actions())
        a->setChecked(a->objectName() == QStringLiteral("maximise_") + maximised_);
    updateMapWanted();
}

void MainWindow::showScene(const ScenePtr& scene) {
    if (!scene) return;
    const bool windowShown = isVisible();
    for (View* v : std::as_const(views_))
        if (!windowShown || dockVisible_.value(v, true)) pushScene(v);
    analysis_->setScene(scene);
    ++scenesShown_;
    emit sceneShown(scene);
}

void MainWindow::pushScene(View* v) {
    const ScenePtr scene = model_->scene();
    if (!scene) return;
    auto it = shownGeneration_.find(v);
    // Track by scene identity: a partial and a complete scene share a generation.
    const auto id = reinterpret_cast<quintptr>(scene.get()) ^ scene->generation;
    if (it != shownGeneration_.end() && *it == id) return;
    shownGeneration_[v] = id;
    v->setScene(scene);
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
}

void MainWindow::updateTitle() {
    QString preset = model_->presetName();
    if (preset.isEmpty()) preset = tr("custom");
    else if (model_->presetModified()) preset += tr(" (modified)");
    setWindowTitle(tr("Stick-slip explorer \u2014 %1").arg(preset));
}

void MainWindow::updatePresetCombo() {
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
    pushScene(v);  // a hidden view may hold an older scene
    return exportView(*v, fileName, sizePx, dpi, error);
}

void MainWindow::copyViewToClipboard(const QString& viewName) {
    View* v = viewName.isEmpty() ? currentView() : view(viewName);
    if (!v) return;
    pushScene(v);
    QSize size = v->size();
    if (size.width() < 1200 && size.width() > 0) size = size * (1200.0 / size.width());
    if (size.isEmpty()) size = QSize(1200, 900);
    const QImage image = v->renderImage(size);
    QApplication::clipboard()->setImage(image);
    statusBar()->showMessage(tr("Copied \u201C%1\u201D to the clipboard (%2 \u00D7 %3)")
                                 .arg(v->viewTitle())
                                 .arg(image.width())
                                 .arg(image.height()),
                             4000);
}

bool MainWindow::saveSessionTo(const QString& fileName, QString* error) {
    return model_->saveSession(fileName, error);
}

bool MainWindow::loadSessionFrom(const QString& fileName, QString* error, bool interactive) {
    QString why;
    const bool ok = model_->loadSession(fileName, &why);
    if (!ok) {
        if (error) *error = why;
        if (interactive)
            QMessageBox::warning(this, tr("Session not loaded"),
                                 tr("The session was not loaded; the current one is kept.\n\n%1")
                                     .arg(why));
        statusBar()->showMessage(tr("Session not loaded: %1").arg(why), 8000);
    } else {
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
    lastDirectory_ = QFileInfo(dialog.fileName()).absolutePath();
    QString error;
    if (exportViewTo(dialog.viewName(), dialog.fileName(), dialog.sizePx(), dialog.dpi(), &error))
        statusBar()->showMessage(tr("Exported to %1").arg(QDir::toNativeSeparators(dialog.fileName())), 5000);
    else
        QMessageBox::warning(this, tr("Export failed"), error);
}

void MainWindow::saveInteractive() {
    const QString dir = lastDirectory_.isEmpty() ? QDir::homePath() : lastDirectory_;
    const QString f = QFileDialog::getSaveFileName(this, tr("Save session"),
                                                   QDir(dir).filePath(QStringLiteral("session.json")),
                                                   tr("Session (*.json)"));
    if (f.isEmpty()) return;
    lastDirectory_ = QFileInfo(f).absolutePath();
    QString error;
    if (saveSessionTo(f, &error))
        statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(f)), 4000);
    else
        QMessageBox::warning(this, tr("Session not saved"), error);
}

void MainWindow::loadInteractive() {
    const QString dir = lastDirectory_.isEmpty() ? QDir::homePath() : lastDirectory_;
    const QString f = QFileDialog::getOpenFileName(this, tr("Load session"), dir,
                                                   tr("Session (*.json);;All files (*)"));
    if (f.isEmpty()) return;
    lastDirectory_ = QFileInfo(f).absolutePath();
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

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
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
