// MainWindow: the docks, the default layout and its sizes, a view shown alone, the presentation
// layout.
#include "ui/window/main_window.h"
#include "ui/window/scene_presenter.h"

#include "ui/window/analysis_controller.h"
#include "ui/window/analysis_panel.h"
#include "ui/compute/compute_worker.h"
#include "ui/window/dock_title_bar.h"
#include "ui/model/explorer_model.h"
#include "ui/output/export.h"
#include "ui/window/export_dialog.h"
#include "ui/window/parameter_panel.h"
#include "ui/persist/settings.h"
#include "ui/style/style.h"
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
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include <functional>
#include <tuple>


namespace stickslip::ui {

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
        wireView(v);
        // `this` as context: disconnected (and the docks deleted) in ~MainWindow before any
        // member goes; the guard covers anything that still gets through.
        connect(docks_.value(name), &QDockWidget::visibilityChanged, this,
                [this, name](bool visible) {
                    // By name: the view in the dock is replaced when the theme changes.
                    View* view = tearingDown_ ? nullptr : this->view(name);
                    if (!view) return;
                    auto it = dockVisible_.find(view);
                    if (it == dockVisible_.end()) return;
                    *it = visible;
                    if (visible) view->setPlayhead(model_->playback()->time());
                    if (visible) presenter_->push(view);
                    updateMapWanted();
                });
    }
}

void MainWindow::wireView(View* v) {
    connect(v, &View::launchRequested, model_, &ExplorerModel::launch);
    analysisController_->attach(v);  // the sweep and the atlas: their jobs, and clicks that set parameters
}

bool MainWindow::isCompactSize(QSize size) {
    return size.width() < compactBelow.width() || size.height() < compactBelow.height();
}

void MainWindow::applyDefaultLayout() {
    compact_ = isCompactSize(size());
    for (QDockWidget* d : std::as_const(docks_)) {
        d->setFloating(false);
        d->show();
    }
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

    if (compact_) {
        // A small screen (a 1280x720 projector): two views, large, side by side right of the
        // parameters; everything else a tab away. The analysis shares the parameters' column,
        // the other views the tab groups of the two.
        addDockWidget(Qt::LeftDockWidgetArea, params);
        QDockWidget* previous = params;
        for (QDockWidget* dock : {xv, map}) {
            if (!dock) continue;
            addDockWidget(Qt::LeftDockWidgetArea, dock);
            splitDockWidget(previous, dock, Qt::Horizontal);
            previous = dock;
        }
        if (params && analysis) tabifyDockWidget(params, analysis);
        for (QDockWidget* dock : {time, stick, yv, p3d})
            if (xv && dock) tabifyDockWidget(xv, dock);
        if (map && law) tabifyDockWidget(map, law);
        for (View* v : std::as_const(views_)) {
            QDockWidget* dock = docks_.value(v->viewName());
            if (!dock || dock == xv || dock == map || dock == time || dock == law || dock == stick ||
                dock == yv || dock == p3d)
                continue;
            if (map) tabifyDockWidget(map, dock);
        }
        for (QDockWidget* dock : std::as_const(docks_)) dock->show();
        for (QDockWidget* dock : {params, xv, map})
            if (dock) dock->raise();
        applyDefaultSizes();
        return;
    }

    // Parameters | phase plane (x, v) over the time series | iteration map over the sticking
    // plane | a narrow analysis column. The two pictures a lesson is about, the phase plane and
    // the iteration map, get the most room; the other views share tab groups below them.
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
    // A view not placed above (a new one) joins the time series' tab group; the sweep and the
    // atlas, which answer questions about the map, the iteration map's.
    for (View* v : std::as_const(views_)) {
        QDockWidget* dock = docks_.value(v->viewName());
        if (!dock || dock == xv || dock == map || dock == time || dock == law || dock == stick ||
            dock == yv || dock == p3d)
            continue;
        const bool beside = v->viewName() == QLatin1String("sweep") || v->viewName() == QLatin1String("atlas");
        if (beside && map) tabifyDockWidget(map, dock);
        else if (time) tabifyDockWidget(time, dock);
        else addDockWidget(Qt::LeftDockWidgetArea, dock);
    }
    for (QDockWidget* dock : std::as_const(docks_)) dock->show();
    if (stick) stick->raise();
    if (time) time->raise();
    if (map) map->raise();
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
    // Compact: the panel as narrow as its controls allow, the analysis in its tab group.
    const int side = !placed(params) ? 0
                     : compact_     ? params->minimumSizeHint().width()
                                    : std::max(params->minimumSizeHint().width(), 380);
    const int right = placed(analysis) && !compact_ ? std::max(analysis->minimumSizeHint().width(), 330) : 0;
    const int lesson = lessonColumnWidth();  // a running lesson at the right edge
    QList<QDockWidget*> row;
    QList<int> widths;
    QList<QDockWidget*> columns;
    for (QDockWidget* dock : {d("phase-xv"), d("iteration-map")})
        if (placed(dock)) columns << dock;
    const int column = columns.isEmpty()
                           ? 0
                           : std::max(300, (w - side - right - lesson - 12) / int(columns.size()));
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
    if (lesson > 0) {
        row << lessonDock_;
        widths << lesson;
    }
    resizeDocks(row, widths, Qt::Horizontal);
    if (compact_) return;  // the views below share the upper ones' tab groups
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
            // The layout suits the size the window was shown at (compact below 1600 x 900).
            if (isCompactSize(size()) != compact_ && maximised_.isEmpty() && !presentation_)
                applyDefaultLayout();
            else
                applyDefaultSizes();
            defaultState_ = saveState();
            if (settings_) settings_->restoreDockState(*this);  // the layout the user left
            keepLessonDock();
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
    if (lessonRunning_) placeLessonDock();  // beside the views again
    updateMapWanted();
}

void MainWindow::maximiseView(const QString& name) {
    if (name.isEmpty() || name == maximised_) {
        if (!maximised_.isEmpty()) {
            maximised_.clear();
            restoreState(stateBeforeMaximise_);
            keepLessonDock();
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
        if (lessonRunning_) placeLessonDock();  // above the panel again, beside the view
        // The panel keeps its width; the view takes the rest (once the layout has settled).
        if (params && !params->isHidden()) {
            QTimer::singleShot(0, this, [this, params, target, panelWidth] {
                if (maximised_.isEmpty()) return;
                const int lesson = lessonColumnWidth();
                QList<QDockWidget*> row{params, target};
                QList<int> widths{panelWidth, std::max(400, width() - panelWidth - lesson)};
                if (lesson > 0) {
                    row << lessonDock_;
                    widths << lesson;
                }
                resizeDocks(row, widths, Qt::Horizontal);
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
            keepLessonDock();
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
        if (lessonRunning_) placeLessonDock();  // above the panel, beside the two views
        QTimer::singleShot(0, this, [this, animated] {
            setAnimated(animated);
            if (presentation_) applyPresentationSizes();
        });
        if (xv)
            if (View* v = view(QStringLiteral("phase-xv"))) setCurrentView(v);
    } else {
        presentation_ = false;
        maximised_.clear();
        restoreState(stateBeforePresentation_);
        keepLessonDock();
        setAnimated(animated);
    }
    for (QAction* a : maximiseMenu_->actions())
        a->setChecked(a->objectName() == QStringLiteral("maximise_") + maximised_);
    check(on);
    updateMapWanted();
}

void MainWindow::applyPresentationSizes() {
    QDockWidget* params = docks_.value(QStringLiteral("parameters"));
    QDockWidget* xv = docks_.value(QStringLiteral("phase-xv"));
    QDockWidget* map = docks_.value(QStringLiteral("iteration-map"));
    // The panel as narrow as its controls allow, a running lesson as narrow as its column: the
    // room goes to the two views.
    const int side = params ? params->minimumSizeHint().width() : 0;
    const int lesson = lessonColumnWidth();
    const int rest = std::max(600, width() - side - lesson - 12);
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
    if (lesson > 0) {
        row << lessonDock_;
        widths << lesson;
    }
    resizeDocks(row, widths, Qt::Horizontal);
}

}  // namespace stickslip::ui
