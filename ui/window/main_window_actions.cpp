// MainWindow: the action set, the menus, the toolbar and the status bar.
#include "ui/window/main_window.h"

#include "ui/window/analysis_panel.h"
#include "ui/scene/compare.h"
#include "ui/compute/compute_worker.h"
#include "ui/model/explorer_model.h"
#include "ui/output/export.h"
#include "ui/window/export_dialog.h"
#include "ui/window/lessons.h"
#include "ui/window/parameter_panel.h"
#include "ui/persist/settings.h"
#include "ui/style/style.h"
#include "ui/model/undo.h"
#include "ui/views/frame/view.h"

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

}  // namespace

// The colour key every view shares (style.h), for the toolbar: two compact rows, the modes of
// motion above, the geometry below. The swatches are made legible on the toolbar's colour of the
// application's palette (the black of E is light grey in a dark theme).
QString legendHtml() {
    const QColor window = QApplication::palette().color(QPalette::Window);
    auto swatch = [window](const QColor& c, const QString& text, const QString& glyph) {
        return QStringLiteral("<td style='padding-right:10px'><span style='color:%1'>%2</span>"
                              "&nbsp;%3</td>")
            .arg(style::legibleOn(window, c, 3.0).name(), glyph, text.toHtmlEscaped());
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
    QAction* presentationMode = make(QStringLiteral("action_presentationMode"), tr("Presentation &mode"),
                                     QKeySequence(Qt::SHIFT | Qt::Key_F5), {},
                                     tr("Full screen, the two views large; the orbit and the map's fixed point "
                                        "hidden until R reveals them; Esc leaves"));
    presentationMode->setCheckable(true);
    connect(presentationMode, &QAction::triggered, this, [this](bool on) { setPresentationMode(on); });
    // A plain R wherever the focus is: a window shortcut gives way only to a field that takes typed
    // text (a line edit or spin box accepts the key's ShortcutOverride), so "r" still types there.
    QAction* reveal = make(QStringLiteral("action_reveal"), tr("&Reveal"), QKeySequence(Qt::Key_R), {},
                           tr("Show the lesson's answer, and in presentation mode the orbit and the map's "
                              "fixed point; again to hide them"));
    reveal->setCheckable(true);
    reveal->setEnabled(false);
    connect(reveal, &QAction::triggered, this, [this](bool on) {
        if (lessonRunning_) lessonPanel_->setRevealed(on);  // and the views in presentation mode
        else setRevealed(on);
    });
    QAction* leave = make(QStringLiteral("action_leavePresentation"), tr("&Leave presentation"),
                          QKeySequence(Qt::Key_Escape), {}, tr("Back to the normal window"));
    leave->setEnabled(false);
    connect(leave, &QAction::triggered, this, [this] { setPresentationMode(false); });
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
    QAction* lessonsAction =
        make(QStringLiteral("action_lessons"), tr("&Lessons"), QKeySequence(Qt::Key_F2), {},
             tr("%1 short lessons beside the views: a preset, a question for the class, what to change, "
                "the answer behind Reveal (R)")
                 .arg(int(lessons().size())));
    // The running lesson comes to the front; otherwise the last one shown starts again.
    connect(lessonsAction, &QAction::triggered, this, [this] {
        if (lessonRunning_) lessonDock_->raise();
        else startLesson(lessonPanel_ ? lessonPanel_->currentLesson() : 0);
    });
    QAction* theory = make(QStringLiteral("action_theory"), tr("&Theory\u2026"), {}, {},
                           tr("The equations of the model in the paper's notation"));
    connect(theory, &QAction::triggered, this, [this] {
        showHtmlPage(tr("Theory"), QStringLiteral(":/stickslip/theory.html"));
    });

    const auto [undo, redo] = undo_->createActions(this);

    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(load);
    recentMenu_ = addRecentSessionsMenu(file, [this] { return settings_; }, [this](const QString& f) {
        loadSessionFrom(f, nullptr, true);
    });
    file->addAction(save);
    file->addSeparator();
    file->addAction(exportAct);
    QAction* exportAnimation = make(QStringLiteral("action_exportAnimation"), tr("Export &animation…"),
                                    QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A), QIcon(),
                                    tr("The current view (or the mechanism beside it) as an animated GIF or PNG frames"));
    connect(exportAnimation, &QAction::triggered, this, &MainWindow::exportAnimationInteractive);
    file->addAction(exportAnimation);
    file->addAction(copy);
    file->addSeparator();
    file->addAction(quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    buildCompareActions(edit, make);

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
    viewMenu_->addAction(presentationMode);
    viewMenu_->addAction(reveal);
    viewMenu_->addAction(leave);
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
    // View ▸ Theme: light, dark, projector (remembered in the settings; --theme for one run).
    QMenu* themeMenu = viewMenu_->addMenu(tr("&Theme"));
    themeMenu->setObjectName(QStringLiteral("menu_theme"));
    auto* themeGroup = new QActionGroup(this);
    const std::pair<ThemeName, QString> themes[] = {
        {ThemeName::Light, tr("&Light")}, {ThemeName::Dark, tr("&Dark")},
        {ThemeName::Projector, tr("&Projector (high contrast, thick lines)")}};
    for (const auto& [name, text] : themes) {
        QAction* a = themeMenu->addAction(text);
        a->setObjectName(QStringLiteral("theme_") + themeKey(name));
        a->setCheckable(true);
        a->setChecked(name == currentTheme().name);
        a->setActionGroup(themeGroup);
        connect(a, &QAction::triggered, this, [this, n = name] { setTheme(n); });
        addAction(a);  // found by action()
    }
    viewMenu_->addSeparator();
    viewMenu_->addAction(action(QStringLiteral("action_highlightCycle")));
    viewMenu_->addAction(action(QStringLiteral("action_pinReference")));
    viewMenu_->addAction(action(QStringLiteral("action_clearReference")));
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
    helpMenu->addAction(lessonsAction);
    // Every lesson by its whole title.
    QMenu* lessonMenu = helpMenu->addMenu(tr("Lesson &by title"));
    lessonMenu->setObjectName(QStringLiteral("menu_lessons"));
    for (int i = 0; i < int(lessons().size()); ++i) {
        QAction* a = lessonMenu->addAction(lessons()[std::size_t(i)].title);
        a->setObjectName(QStringLiteral("action_lesson_%1").arg(i + 1));
        connect(a, &QAction::triggered, this, [this, i] { startLesson(i); });
    }
    helpMenu->addAction(theory);
}

// Compare (ui/scene/compare.h) and the cycle highlight: Edit ▸ Pin as reference, Clear reference,
// Compare with ▸ …; View ▸ Highlight the limit cycle.
void MainWindow::buildCompareActions(
    QMenu* edit, const std::function<QAction*(const QString&, const QString&, const QKeySequence&,
                                              const QIcon&, const QString&)>& make) {
    // A push pin (a resource of the executable; the tests link the library alone, without it).
    const QString pinIcon = QStringLiteral(":/stickslip/icons/pin.svg");
    QAction* pin = make(QStringLiteral("action_pinReference"), tr("&Pin as reference"),
                        QKeySequence(Qt::CTRL | Qt::Key_P), QFile::exists(pinIcon) ? QIcon(pinIcon) : QIcon(),
                        tr("Keep the current runs as a reference: the next runs are drawn over it, muted "
                           "and dashed, and the analysis states the differences"));
    pin->setIconText(tr("Pin reference"));
    connect(pin, &QAction::triggered, model_, &ExplorerModel::pinReference);
    QAction* clear = make(QStringLiteral("action_clearReference"), tr("Clear re&ference"),
                          QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P), {},
                          tr("Remove the pinned reference run from every view"));
    clear->setEnabled(false);
    connect(clear, &QAction::triggered, model_, &ExplorerModel::clearReference);
    connect(model_, &ExplorerModel::referenceChanged, clear, &QAction::setEnabled);
    QAction* highlight = make(QStringLiteral("action_highlightCycle"), tr("&Highlight the limit cycle"),
                              QKeySequence(Qt::CTRL | Qt::Key_H), {},
                              tr("Draw one period of the limit cycle as a wide band under the orbit in "
                                 "every view, its span in the time series and its fixed point on the map"));
    highlight->setCheckable(true);
    highlight->setChecked(model_->cycleHighlight());
    connect(highlight, &QAction::toggled, model_, &ExplorerModel::setCycleHighlight);

    edit->addAction(pin);
    edit->addAction(clear);
    QMenu* with = edit->addMenu(tr("&Compare with"));
    with->setObjectName(QStringLiteral("menu_compareWith"));
    with->setToolTipsVisible(true);
    auto pair = [this](QAction* a, ComparePair kind, SlipLaw law) {
        connect(a, &QAction::triggered, this, [this, kind, law] {
            if (model_->comparePair(kind, law))
                statusBar()->showMessage(
                    tr("Reference pinned: %1 — now: %2")
                        .arg(QString::fromStdString(model_->reference() ? referenceSummary(model_->reference()->parameters)
                                                                        : std::string()),
                             QString::fromStdString(referenceSummary(model_->parameters()))),
                    6000);
        });
    };
    QAction* band = with->addAction(tr("Karnopp band ↔ ideal stick-slip"));
    band->setObjectName(QStringLiteral("action_compareFormulation"));
    band->setToolTip(tr("Pin this run, then switch between the Karnopp band and the ideal formulation"));
    pair(band, ComparePair::BandAgainstIdeal, SlipLaw::Coulomb);
    QMenu* laws = with->addMenu(tr("Another slip &law"));
    std::vector<std::pair<QAction*, SlipLaw>> lawActions;
    for (SlipLaw law : {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential}) {
        QAction* a = laws->addAction(qs(std::string(title(law))));
        a->setObjectName(QStringLiteral("action_compareLaw_") + qs(std::string(name(law))));
        pair(a, ComparePair::OtherLaw, law);
        lawActions.emplace_back(a, law);
    }
    QAction* alpha = with->addAction(tr("α against α/10"));
    alpha->setObjectName(QStringLiteral("action_compareAlpha"));
    alpha->setToolTip(tr("Pin this run, then divide the Karnopp band's α by ten"));
    pair(alpha, ComparePair::AlphaTenth, SlipLaw::Coulomb);
    // What applies to the current parameters.
    connect(with, &QMenu::aboutToShow, this, [this, lawActions, alpha] {
        for (const auto& [a, law] : lawActions) a->setEnabled(law != model_->parameters().law);
        alpha->setEnabled(model_->parameters().formulation == Formulation::KarnoppBand);
    });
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
    // Not as wide as the longest description: on a 1280-pixel screen the actions after it
    // would fall into the toolbar's overflow menu.
    presetCombo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    presetCombo_->setMinimumContentsLength(30);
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
    // The presentation layout first: it is what a projector needs, and the last actions are the
    // ones a narrow window puts into the overflow menu.
    bar->addSeparator();
    bar->addAction(action(QStringLiteral("action_presentation")));
    bar->addSeparator();
    bar->addAction(action(QStringLiteral("action_resetZoom")));
    bar->addAction(action(QStringLiteral("action_clearLaunched")));
    bar->addAction(action(QStringLiteral("action_pinReference")));
    bar->addSeparator();
    bar->addAction(action(QStringLiteral("action_export")));
    bar->addAction(action(QStringLiteral("action_copy")));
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
    currentLabel_->setToolTip(tr("Export and Copy act on this view: click into another, or on its tab, to change it"));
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

}  // namespace stickslip::ui
