#include "ui/mainwindow.h"

#include "ui/analysispanel.h"
#include "ui/computeworker.h"
#include "ui/explorermodel.h"
#include "ui/export.h"
#include "ui/exportdialog.h"
#include "ui/parameterpanel.h"
#include "ui/settings.h"
#include "ui/style.h"
#include "ui/undo.h"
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
#include <QToolButton>
#include <QVBoxLayout>

#include <functional>
#include <tuple>

namespace stickslip::ui {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

// The colour key every view shares (style.h), for the toolbar: two compact rows, the modes of
// motion above, the geometry below.
QString legendHtml() {
    auto swatch = [](const QColor& c, const QString& text, const QString& glyph) {
        return QStringLiteral("<td style='padding-right:10px'><span style='color:%1'>%2</span>"
                              "&nbsp;%3</td>")
            .arg(c.name(), glyph, text.toHtmlEscaped());
    };
    const QString square = QStringLiteral("\u25A0");
    const QString line = QStringLiteral("\u2501");
    return QStringLiteral("<table cellspacing='0' cellpadding='0'><tr>") +
           swatch(style::modeColor(Mode::Stick), style::modeLabel(Mode::Stick), square) +
           swatch(style::modeColor(Mode::SlipPositive), style::modeLabel(Mode::SlipPositive), square) +
           swatch(style::modeColor(Mode::SlipNegative), style::modeLabel(Mode::SlipNegative), square) +
           QStringLiteral("</tr><tr>") +
           swatch(style::stickingBandBorder(), QObject::tr("sticking band S"), square) +
           swatch(style::equilibriumSet(), QObject::tr("equilibrium set E"), line) +
           swatch(style::launchedAccent(), QObject::tr("launched"), line) +
           QStringLiteral("</tr></table>");
}

// A dock's title bar: the title in bold, tinted while its view is the current one (the one
// export and copy act on), and buttons to show the view alone, float it or hide it. Mouse events
// it does not use go on to the QDockWidget, which drags and docks as usual.
class DockTitleBar : public QWidget {
public:
    DockTitleBar(QDockWidget* dock, const std::function<void()>& showAlone) : QWidget(dock) {
        setObjectName(QStringLiteral("titlebar_") + dock->objectName());
        setAutoFillBackground(true);
        auto* row = new QHBoxLayout(this);
        row->setContentsMargins(8, 2, 2, 2);
        row->setSpacing(2);
        title_ = new QLabel(dock->windowTitle(), this);
        title_->setObjectName(QStringLiteral("title"));
        QFont f = title_->font();
        f.setBold(true);
        title_->setFont(f);
        title_->setTextFormat(Qt::PlainText);
        title_->setMinimumWidth(40);
        row->addWidget(title_, 1);
        auto button = [this, row](QStyle::StandardPixmap icon, const QString& tip,
                                  const QString& name) {
            auto* b = new QToolButton(this);
            b->setObjectName(name);
            b->setIcon(style()->standardIcon(icon, nullptr, this));
            b->setToolTip(tip);
            b->setAutoRaise(true);
            b->setFocusPolicy(Qt::NoFocus);
            b->setIconSize(QSize(14, 14));
            row->addWidget(b);
            return b;
        };
        if (showAlone) {
            QToolButton* alone = button(QStyle::SP_TitleBarMaxButton,
                                        QObject::tr("Show this view alone; again to go back "
                                                    "(Ctrl+M, or double-click the title)"),
                                        QStringLiteral("button_alone"));
            connect(alone, &QToolButton::clicked, this, showAlone);
        }
        QToolButton* floating = button(QStyle::SP_TitleBarNormalButton,
                                       QObject::tr("Float this panel in its own window, or dock it again"),
                                       QStringLiteral("button_float"));
        connect(floating, &QToolButton::clicked, dock, [dock] { dock->setFloating(!dock->isFloating()); });
        QToolButton* close = button(QStyle::SP_TitleBarCloseButton,
                                    QObject::tr("Hide this panel (the View menu shows it again)"),
                                    QStringLiteral("button_close"));
        connect(close, &QToolButton::clicked, dock, &QDockWidget::close);
        connect(dock, &QWidget::windowTitleChanged, title_, &QLabel::setText);
        setCurrent(false);
    }

    void setCurrent(bool current) {
        QPalette p = palette();
        p.setColor(QPalette::Window, current ? QColor(0xCC, 0xE0, 0xF2) : QColor(0xE6, 0xE6, 0xE6));
        setPalette(p);
        title_->setToolTip(current ? QObject::tr("The current view: Export and Copy act on it")
                                   : QObject::tr("Click into the view to make it the current one"));
    }

private:
    QLabel* title_ = nullptr;
};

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
    : QMainWindow(parent), model_(model ? model : new ExplorerModel(this)) {
    setObjectName(QStringLiteral("mainWindow"));
    // The icon is a resource of the executable (tests link the library alone).
    if (QFile::exists(QStringLiteral(":/stickslip/icons/stickslip-explorer.svg")))
        setWindowIcon(QIcon(QStringLiteral(":/stickslip/icons/stickslip-explorer.svg")));
    setDockNestingEnabled(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks |
                   QMainWindow::AllowTabbedDocks | QMainWindow::GroupedDragging);

    buildDocks();
    undo_ = new UndoController(model_, this);
    connect(panel_, &ParameterPanel::editStarted, undo_, &UndoController::beginGesture);
    connect(panel_, &ParameterPanel::editFinished, undo_, &UndoController::endGesture);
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
    shown_.clear();
    current_.clear();
    qDeleteAll(docks);
}

void MainWindow::buildDocks() {
    auto makeDock = [this](const QString& key, const QString& title, QWidget* content,
                           bool isView) {
        auto* dock = new QDockWidget(title, this);
        dock->setObjectName(QStringLiteral("dock_") + key);
        dock->setWidget(content);
        dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                          QDockWidget::DockWidgetFloatable);
        std::function<void()> alone;
        if (isView) alone = [this, key] { maximiseView(maximised_ == key ? QString() : key); };
        dock->setTitleBarWidget(new DockTitleBar(dock, alone));
        dock->installEventFilter(this);
        docks_.insert(key, dock);
        return dock;
    };

    panel_ = new ParameterPanel(model_, this);
    // The panel is as wide as its controls need (its own minimum size hint); nothing less.
    makeDock(QStringLiteral("parameters"), tr("Parameters"), panel_, false);
    analysis_ = new AnalysisPanel(this);
    analysis_->setMinimumSize(260, 200);
    makeDock(QStringLiteral("analysis"), tr("Analysis"), analysis_, false);

    for (const QString& name : viewNames()) {
        View* v = createView(name, this);
        if (!v) continue;
        v->setObjectName(QStringLiteral("view_") + name);
        // The views' own minimum size hints (legends, titles) would add up to more than a
        // 1920x1080 screen; let the layout shrink them.
        v->setMinimumSize(260, 200);
        views_ << v;
        dockVisible_.insert(v, true);
        makeDock(name, v->viewTitle(), v, true);
        connect(v, &View::launchRequested, model_, &ExplorerModel::launch);
        // `this` as context: disconnected (and the docks deleted) in ~MainWindow before any
        // member goes; the guard covers anything that still gets through.
        connect(docks_.value(name), &QDockWidget::visibilityChanged, this,
                [this, view = QPointer<View>(v)](bool visible) {
                    if (tearingDown_ || !view) return;
                    auto it = dockVisible_.find(view.data());
                    if (it == dockVisible_.end()) return;
                    *it = visible;
                    if (visible) pushScene(view);
                    updateMapWanted();
                });
    }
}

void MainWindow::applyDefaultLayout() {
    for (QDockWidget* d : std::as_const(docks_)) {
        d->setFloating(false);
        d->show();
    }
    // Parameters | phase plane (x, v) over the time series | iteration map over the sticking
    // plane | a narrow analysis column. The two pictures a lesson is about, the phase plane and
    // the iteration map, get the most room; the other views share tab groups below them.
    auto d = [this](const char* name) { return docks_.value(QLatin1String(name)); };
    QDockWidget* params = d("parameters");
    QDockWidget* analysis = d("analysis");
    QDockWidget* xv = d("phase-xv");
    QDockWidget* map = d("iteration-map");
    QDockWidget* time = d("time");
    QDockWidget* law = d("friction-law");
    QDockWidget* stick = d("sticking-plane");
    QDockWidget* yv = d("phase-yv");
    QDockWidget* p3d = d("phase-3d");

    addDockWidget(Qt::LeftDockWidgetArea, params);
    QDockWidget* previous = params;
    for (QDockWidget* dock : {xv, map, analysis}) {
        if (!dock) continue;
        addDockWidget(Qt::LeftDockWidgetArea, dock);
        splitDockWidget(previous, dock, Qt::Horizontal);
        previous = dock;
    }
    const std::pair<QDockWidget*, QDockWidget*> below[] = {{xv, time}, {map, stick}};
    for (auto [upper, lower] : below) {
        if (!upper || !lower) continue;
        addDockWidget(Qt::LeftDockWidgetArea, lower);
        splitDockWidget(upper, lower, Qt::Vertical);
    }
    if (time && law) tabifyDockWidget(time, law);
    if (stick && yv) tabifyDockWidget(stick, yv);
    if (stick && p3d) tabifyDockWidget(stick, p3d);
    // A view not placed above (a new one) joins the time series' tab group.
    for (View* v : std::as_const(views_)) {
        QDockWidget* dock = docks_.value(v->viewName());
        if (!dock || dock == xv || dock == map || dock == time || dock == law || dock == stick ||
            dock == yv || dock == p3d)
            continue;
        if (time) tabifyDockWidget(time, dock);
        else addDockWidget(Qt::LeftDockWidgetArea, dock);
    }
    for (QDockWidget* dock : std::as_const(docks_)) dock->show();
    if (stick) stick->raise();
    if (time) time->raise();
    applyDefaultSizes();
}

void MainWindow::applyDefaultSizes() {
    // For 1920 px: the panel about 380, the analysis 330, the two view columns share the rest
    // (about 600 px each); the upper row (phase plane, iteration map) takes 60 % of the height.
    // Only effective once the window has its size.
    auto d = [this](const char* name) { return docks_.value(QLatin1String(name)); };
    auto placed = [](QDockWidget* dock) { return dock && !dock->isHidden() && !dock->isFloating(); };
    const int w = width() > 0 ? width() : 1920;
    QDockWidget* params = d("parameters");
    QDockWidget* analysis = d("analysis");
    const int side = placed(params) ? std::max(params->minimumSizeHint().width(), 380) : 0;
    const int right = placed(analysis) ? std::max(analysis->minimumSizeHint().width(), 330) : 0;
    QList<QDockWidget*> row;
    QList<int> widths;
    QList<QDockWidget*> columns;
    for (QDockWidget* dock : {d("phase-xv"), d("iteration-map")})
        if (placed(dock)) columns << dock;
    const int column = columns.isEmpty()
                           ? 0
                           : std::max(300, (w - side - right - 12) / int(columns.size()));
    if (side > 0) {
        row << params;
        widths << side;
    }
    for (QDockWidget* dock : columns) {
        row << dock;
        widths << column;
    }
    if (right > 0) {
        row << analysis;
        widths << right;
    }
    resizeDocks(row, widths, Qt::Horizontal);
    const int h = std::max(400, height() - 120);
    const int top = int(h * 0.6);
    const std::pair<const char*, const char*> stacks[] = {{"phase-xv", "time"},
                                                          {"iteration-map", "sticking-plane"}};
    for (auto [upper, lower] : stacks) {
        QDockWidget* a = d(upper);
        QDockWidget* b = d(lower);
        if (placed(a) && placed(b)) resizeDocks({a, b}, {top, h - top}, Qt::Vertical);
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
            if (settings_) settings_->restoreDockState(*this);  // the layout the user left
        });
    }
}

void MainWindow::restoreDefaultLayout() {
    maximised_.clear();
    presentation_ = false;
    for (QAction* a : maximiseMenu_->actions()) a->setChecked(false);
    if (QAction* a = action(QStringLiteral("action_presentation"))) {
        const QSignalBlocker block(a);
        a->setChecked(false);
    }
    applyDefaultLayout();
    updateMapWanted();
}

QAction* MainWindow::action(const QString& objectName) const {
    return findChild<QAction*>(objectName);
}

void MainWindow::buildActions() {
    QStyle* st = style();
    // Every action has a shortcut where it makes sense, and a tooltip that says what it does and
    // names the shortcut (Qt shows tooltips of toolbar buttons, not of menu items; the status tip
    // shows the same text in the status bar while a menu item is hovered).
    auto make = [this](const QString& name, const QString& text, const QKeySequence& key,
                       const QIcon& icon = {}, const QString& tip = {}) {
        auto* a = new QAction(icon, text, this);
        a->setObjectName(name);
        if (!key.isEmpty()) a->setShortcut(key);
        QString tooltip = tip;
        if (tooltip.isEmpty()) {
            tooltip = text;
            tooltip.remove(QLatin1Char('&'));
            tooltip.remove(QChar(0x2026));
        }
        a->setStatusTip(tooltip);
        if (!key.isEmpty())
            tooltip += QStringLiteral(" (%1)").arg(key.toString(QKeySequence::NativeText));
        a->setToolTip(tooltip);
        a->setShortcutContext(Qt::WindowShortcut);
        addAction(a);  // shortcuts work while the menu bar is hidden (full screen) too
        return a;
    };

    QAction* save = make(QStringLiteral("action_save"), tr("&Save session\u2026"), QKeySequence(Qt::CTRL | Qt::Key_S),
                         st->standardIcon(QStyle::SP_DialogSaveButton),
                         tr("Save parameters, initial state and launched trajectories to a file"));
    connect(save, &QAction::triggered, this, &MainWindow::saveInteractive);
    QAction* load = make(QStringLiteral("action_load"), tr("&Load session\u2026"), QKeySequence(Qt::CTRL | Qt::Key_O),
                         st->standardIcon(QStyle::SP_DialogOpenButton),
                         tr("Load a saved session"));
    connect(load, &QAction::triggered, this, &MainWindow::loadInteractive);
    QAction* exportAct = make(QStringLiteral("action_export"), tr("&Export view\u2026"),
                              QKeySequence(Qt::CTRL | Qt::Key_E),
                              st->standardIcon(QStyle::SP_DriveFDIcon),
                              tr("Export the current view as PNG, SVG or PDF"));
    connect(exportAct, &QAction::triggered, this, &MainWindow::exportInteractive);
    QAction* copy = make(QStringLiteral("action_copy"), tr("&Copy view"),
                         QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C),
                         st->standardIcon(QStyle::SP_FileDialogContentsView),
                         tr("Copy the current view to the clipboard as a picture"));
    connect(copy, &QAction::triggered, this, [this] { copyViewToClipboard(); });
    QAction* quit = make(QStringLiteral("action_quit"), tr("&Quit"), QKeySequence(Qt::CTRL | Qt::Key_Q), {},
                         tr("Close the explorer"));
    connect(quit, &QAction::triggered, this, &QWidget::close);

    QAction* resetZoom = make(QStringLiteral("action_resetZoom"), tr("&Reset zoom"),
                              QKeySequence(Qt::CTRL | Qt::Key_0),
                              st->standardIcon(QStyle::SP_BrowserReload),
                              tr("Show the whole picture in every view"));
    connect(resetZoom, &QAction::triggered, this, [this] {
        for (View* v : std::as_const(views_)) v->resetZoom();
    });
    QAction* clear = make(QStringLiteral("action_clearLaunched"), tr("C&lear launched"),
                          QKeySequence(Qt::CTRL | Qt::Key_L),
                          st->standardIcon(QStyle::SP_DialogResetButton),
                          tr("Remove the trajectories launched by clicking into a phase plane"));
    connect(clear, &QAction::triggered, model_, &ExplorerModel::clearLaunched);
    QAction* resetPreset = make(QStringLiteral("action_resetPreset"), tr("Reset to &preset"),
                                QKeySequence(Qt::CTRL | Qt::Key_R), {},
                                tr("Back to every value of the chosen preset"));
    connect(resetPreset, &QAction::triggered, model_, &ExplorerModel::resetToPreset);

    QAction* maximise = make(QStringLiteral("action_maximise"), tr("&Maximise current view"),
                             QKeySequence(Qt::CTRL | Qt::Key_M), {},
                             tr("Show the current view alone; again to go back"));
    connect(maximise, &QAction::triggered, this, [this] {
        View* v = currentView();
        maximiseView(maximised_.isEmpty() && v ? v->viewName() : QString());
    });
    QAction* presentation = make(QStringLiteral("action_presentation"), tr("&Presentation layout"),
                                 QKeySequence(Qt::Key_F5),
                                 st->standardIcon(QStyle::SP_DesktopIcon),
                                 tr("For a projector: the phase plane (x, v) and the iteration map "
                                    "side by side, large, beside the parameters; again to go back"));
    presentation->setCheckable(true);
    connect(presentation, &QAction::triggered, this, [this](bool on) { setPresentationLayout(on); });
    QAction* resetLayout = make(QStringLiteral("action_resetLayout"), tr("Reset &layout"),
                                QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R), {},
                                tr("Put every panel and view back where it started"));
    connect(resetLayout, &QAction::triggered, this, &MainWindow::restoreDefaultLayout);
    QAction* fullScreen = make(QStringLiteral("action_fullScreen"), tr("&Full screen"),
                               QKeySequence(Qt::Key_F11), {},
                               tr("Use the whole screen; again to go back"));
    fullScreen->setCheckable(true);
    connect(fullScreen, &QAction::toggled, this, [this](bool on) {
        if (on) showFullScreen();
        else showNormal();
    });
    QAction* help = make(QStringLiteral("action_help"), tr("&What to try\u2026"),
                         QKeySequence(Qt::Key_F1), st->standardIcon(QStyle::SP_DialogHelpButton),
                         tr("A lesson in five steps, the colours, mouse and keys"));
    connect(help, &QAction::triggered, this, &MainWindow::showHelp);

    const auto [undo, redo] = undo_->createActions(this);

    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(load);
    recentMenu_ = addRecentSessionsMenu(file, [this] { return settings_; }, [this](const QString& f) {
        loadSessionFrom(f, nullptr, true);
    });
    file->addAction(save);
    file->addSeparator();
    file->addAction(exportAct);
    file->addAction(copy);
    file->addSeparator();
    file->addAction(quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* presetMenu = menuBar()->addMenu(tr("&Presets"));
    presetMenu->setToolTipsVisible(true);
    auto* presetGroup = new QActionGroup(this);
    presetGroup->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
    for (const Preset& p : presets()) {
        const QString name = qs(p.name);
        QAction* a = presetMenu->addAction(QStringLiteral("%1 \u2014 %2").arg(name, qs(p.description)));
        a->setObjectName(QStringLiteral("preset_") + name);
        a->setCheckable(true);
        a->setActionGroup(presetGroup);
        presetActions_ << a;
        a->setStatusTip(tr("Apply preset \"%1\" (--preset %1)").arg(name));
        connect(a, &QAction::triggered, this, [this, name] { model_->applyPreset(name); });
    }
    presetMenu->addSeparator();
    QAction* next = make(QStringLiteral("action_nextPreset"), tr("&Next preset"),
                         QKeySequence(Qt::CTRL | Qt::Key_PageDown), {},
                         tr("Step to the next preset of the list"));
    connect(next, &QAction::triggered, this, [this] { stepPreset(+1); });
    QAction* previousPreset = make(QStringLiteral("action_previousPreset"), tr("P&revious preset"),
                                   QKeySequence(Qt::CTRL | Qt::Key_PageUp), {},
                                   tr("Step to the previous preset of the list"));
    connect(previousPreset, &QAction::triggered, this, [this] { stepPreset(-1); });
    presetMenu->addAction(next);
    presetMenu->addAction(previousPreset);
    presetMenu->addAction(resetPreset);

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    viewMenu_->addAction(presentation);
    viewMenu_->addAction(maximise);
    maximiseMenu_ = viewMenu_->addMenu(tr("Show &alone"));
    for (View* v : std::as_const(views_)) {
        const QString name = v->viewName();
        QAction* a = maximiseMenu_->addAction(v->viewTitle());
        a->setObjectName(QStringLiteral("maximise_") + name);
        a->setCheckable(true);
        connect(a, &QAction::triggered, this, [this, name] { maximiseView(maximised_ == name ? QString() : name); });
    }
    viewMenu_->addAction(resetLayout);
    viewMenu_->addAction(fullScreen);
    viewMenu_->addSeparator();
    viewMenu_->addAction(resetZoom);
    viewMenu_->addAction(clear);
    viewMenu_->addSeparator();
    QMenu* panels = viewMenu_->addMenu(tr("&Panels and views"));
    for (const QString& key : {QStringLiteral("parameters"), QStringLiteral("analysis")})
        if (QDockWidget* d = docks_.value(key)) panels->addAction(d->toggleViewAction());
    panels->addSeparator();
    for (View* v : std::as_const(views_)) panels->addAction(docks_.value(v->viewName())->toggleViewAction());

    QMenu* helpMenu = menuBar()->addMenu(tr("&Help"));
    helpMenu->addAction(help);
}

void MainWindow::stepPreset(int direction) {
    const std::vector<Preset>& all = presets();
    if (all.empty()) return;
    int index = -1;
    for (std::size_t i = 0; i < all.size(); ++i)
        if (qs(all[i].name) == model_->presetName()) index = int(i);
    const int n = int(all.size());
    index = index < 0 ? (direction > 0 ? 0 : n - 1) : ((index + direction) % n + n) % n;
    model_->applyPreset(qs(all[std::size_t(index)].name));
    statusBar()->showMessage(tr("Preset %1: %2").arg(qs(all[std::size_t(index)].name),
                                                      qs(all[std::size_t(index)].description)),
                             5000);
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
    presetCombo_->setToolTip(tr("Choose a starting point: the paper's cases and figures "
                                "(Ctrl+PgDown / Ctrl+PgUp step through them)"));
    presetLabel->setBuddy(presetCombo_);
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
    bar->addAction(action(QStringLiteral("action_presentation")));
    bar->addAction(action(QStringLiteral("action_help")));

    // The colour key every view shares, at the toolbar's right end: always in view, out of the
    // menu bar (where it read as a menu).
    auto* spacer = new QWidget(bar);
    spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    bar->addWidget(spacer);
    auto* legend = new QLabel(legendHtml(), bar);
    legend->setObjectName(QStringLiteral("modeLegend"));
    legend->setTextFormat(Qt::RichText);
    legend->setContentsMargins(6, 0, 10, 0);
    QFont small = legend->font();
    small.setPointSizeF(small.pointSizeF() * 0.9);
    legend->setFont(small);
    legend->setToolTip(tr("Colours mean the same in every view"));
    bar->addWidget(legend);
}

void MainWindow::buildStatusBar() {
    QStatusBar* bar = statusBar();
    // The stop reason is a normal widget: a temporary message ("Not applied: ...", "Exported to
    // ...") covers it for a few seconds. The permanent ones stay at the right.
    stopLabel_ = new QLabel(bar);
    stopLabel_->setObjectName(QStringLiteral("status_stop"));
    stopLabel_->setToolTip(tr("Why the main trajectory's simulation stopped"));
    bar->addWidget(stopLabel_, 1);
    currentLabel_ = new QLabel(bar);
    currentLabel_->setObjectName(QStringLiteral("status_current"));
    currentLabel_->setToolTip(tr("Export and Copy act on this view: click into another to change it"));
    timeLabel_ = new QLabel(bar);
    timeLabel_->setObjectName(QStringLiteral("status_time"));
    timeLabel_->setToolTip(tr("How long the last complete computation took (trajectories and map)"));
    busyLabel_ = new QLabel(bar);
    busyLabel_->setObjectName(QStringLiteral("status_busy"));
    busyLabel_->setMinimumWidth(120);
    setBusyShown(false);
    auto separator = [bar] {
        auto* line = new QFrame(bar);
        line->setFrameShape(QFrame::VLine);
        line->setFrameShadow(QFrame::Sunken);
        return line;
    };
    bar->addPermanentWidget(currentLabel_);
    bar->addPermanentWidget(separator());
    bar->addPermanentWidget(timeLabel_);
    bar->addPermanentWidget(separator());
    bar->addPermanentWidget(busyLabel_);

    // Only computations longer than this show "computing…", so that a dragged slider does not
    // make the status bar flicker.
    busyDelay_ = new QTimer(this);
    busyDelay_->setSingleShot(true);
    busyDelay_->setInterval(150);
    connect(busyDelay_, &QTimer::timeout, this, [this] {
        if (model_->busy()) setBusyShown(true);
    });
}

void MainWindow::setBusyShown(bool busy) {
    // A palette, not a style sheet: this runs after every computation, and a style sheet would
    // re-polish the label each time.
    QPalette p = busyLabel_->palette();
    p.setColor(QPalette::WindowText, busy ? QColor(0xB3, 0x6B, 0x00) : QColor(0x00, 0x7A, 0x4D));
    busyLabel_->setPalette(p);
    QFont f = busyLabel_->font();
    f.setBold(busy);
    busyLabel_->setFont(f);
    busyLabel_->setText(busy ? tr("\u25CC computing\u2026") : tr("\u25CF ready"));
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

void MainWindow::setPresentationLayout(bool on) {
    QAction* toggle = action(QStringLiteral("action_presentation"));
    auto check = [toggle](bool checked) {
        if (!toggle) return;
        const QSignalBlocker block(toggle);
        toggle->setChecked(checked);
    };
    if (on == presentation_) {
        check(on);
        return;
    }
    QDockWidget* params = docks_.value(QStringLiteral("parameters"));
    QDockWidget* xv = docks_.value(QStringLiteral("phase-xv"));
    QDockWidget* map = docks_.value(QStringLiteral("iteration-map"));
    // Animated docks would still be moving when the sizes are set, and keep theirs.
    const bool animated = isAnimated();
    setAnimated(false);
    if (on) {
        // From the layout the user had (not from a view shown alone).
        if (!maximised_.isEmpty()) {
            maximised_.clear();
            restoreState(stateBeforeMaximise_);
        }
        stateBeforePresentation_ = saveState();
        presentation_ = true;
        for (QDockWidget* d : std::as_const(docks_))
            if (d != params && d != xv && d != map) d->hide();
        // Parameters | phase plane | iteration map, each out of its tab group.
        QDockWidget* previous = params;
        if (params) {
            params->setFloating(false);
            params->show();
            addDockWidget(Qt::LeftDockWidgetArea, params);
        }
        for (QDockWidget* d : {xv, map}) {
            if (!d) continue;
            d->setFloating(false);
            addDockWidget(Qt::LeftDockWidgetArea, d);
            if (previous) splitDockWidget(previous, d, Qt::Horizontal);
            d->show();
            d->raise();
            previous = d;
        }
        QTimer::singleShot(0, this, [this, params, xv, map, animated] {
            setAnimated(animated);
            if (!presentation_) return;
            // The panel as narrow as its controls allow: the room goes to the two views.
            const int side = params ? params->minimumSizeHint().width() : 0;
            const int rest = std::max(600, width() - side - 12);
            QList<QDockWidget*> row;
            QList<int> widths;
            if (params) {
                row << params;
                widths << side;
            }
            for (QDockWidget* d : {xv, map}) {
                if (!d) continue;
                row << d;
                widths << rest / ((xv && map) ? 2 : 1);
            }
            resizeDocks(row, widths, Qt::Horizontal);
        });
        if (xv)
            if (View* v = view(QStringLiteral("phase-xv"))) setCurrentView(v);
    } else {
        presentation_ = false;
        maximised_.clear();
        restoreState(stateBeforePresentation_);
        setAnimated(animated);
    }
    for (QAction* a : maximiseMenu_->actions())
        a->setChecked(a->objectName() == QStringLiteral("maximise_") + maximised_);
    check(on);
    updateMapWanted();
}

void MainWindow::showScene(const ScenePtr& scene) {
    if (!scene) return;
    const bool windowShown = isVisible();
    for (View* v : std::as_const(views_))
        if (!windowShown || dockVisible_.value(v, true)) pushScene(v);
    // The panel's numbers follow the complete scene (its map section needs the map), or the
    // partial one when the map is slow to come.
    if (model_->sceneComplete() || model_->lastComputeMilliseconds() >= ComputeWorker::slowMapMs)
        analysis_->setScene(scene);
    ++scenesShown_;
    emit sceneShown(scene);
}

void MainWindow::pushScene(View* v, bool force) {
    const ScenePtr scene = model_->scene();
    if (!scene) return;
    const bool complete = model_->sceneComplete();
    Shown& shown = shown_[v];
    if (shown.scene == scene) return;
    if (!force && shown.scene) {
        if (!v->needsMap()) {
            // A complete scene differs from the partial one of its request only in the map: a
            // view without the map already shows it.
            if (complete && !shown.complete && shown.scene->generation == scene->generation) {
                shown.complete = true;
                return;
            }
        } else if (!complete && model_->lastComputeMilliseconds() < ComputeWorker::slowMapMs) {
            return;  // the new map is moments away: one redraw, with it
        }
    }
    shown.scene = scene;
    shown.complete = complete;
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
    pushScene(v, true);  // a hidden view may hold an older scene
    return exportView(*v, fileName, sizePx, dpi, error);
}

void MainWindow::copyViewToClipboard(const QString& viewName) {
    View* v = viewName.isEmpty() ? currentView() : view(viewName);
    if (!v) return;
    pushScene(v, true);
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
    const bool ok = model_->saveSession(fileName, error);
    if (ok) rememberSession(fileName);
    return ok;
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
        if (settings_ && !QFileInfo::exists(fileName)) settings_->removeRecentSession(fileName);
    } else {
        rememberSession(fileName);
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
    else
        QMessageBox::warning(this, tr("Export failed"), error);
}

void MainWindow::saveInteractive() {
    const QString dir = lastDirectory_.isEmpty() ? QDir::homePath() : lastDirectory_;
    const QString f = QFileDialog::getSaveFileName(this, tr("Save session"),
                                                   QDir(dir).filePath(QStringLiteral("session.json")),
                                                   tr("Session (*.json)"));
    if (f.isEmpty()) return;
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
    if (tearingDown_) return QMainWindow::eventFilter(watched, event);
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
