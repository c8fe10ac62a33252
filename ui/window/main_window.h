// MainWindow: every view of viewNames() in a QDockWidget (rearrangeable, floatable, and each can be
// shown alone: the button in its title bar, a double-click on the title, the View ▸ Show alone
// menu or Ctrl+M for the current view), the parameter panel on the left, a narrow analysis panel
// on the right, a toolbar (preset, reset zoom, clear launched trajectories, export, copy,
// presentation layout, help, the colour key) and a status bar (stop reason and messages, current
// view, last compute time, busy indicator). The default layout fits a 1920x1080 projector and
// gives the phase plane (x, v) and the iteration map the most room; below 1600x900 (a 1280x720
// projector) it shows those two alone beside the parameters, the rest a tab away. View ▸
// Presentation layout (F5) shows the two without the panels' other tabs.
//
// The window never computes: it forwards the model's scenes to the visible views and the views'
// launch requests to the model; its analysis controller runs the sweep's and the atlas's jobs and
// sets their clicks on the model. Views hidden behind others get the newest scene when shown.
#pragma once

#include "ui/output/animation.h"
#include "ui/scene/scene.h"
#include "ui/style/theme.h"

#include <QHash>
#include <QMainWindow>
#include <QMessageBox>
#include <QPointer>
#include <QSize>

#include <functional>
#include <memory>

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QTimer;
class QToolBar;

namespace stickslip::ui {

class AnalysisController;
class AnalysisPanel;
class Autosave;
class ExplorerModel;
class ExplorerSettings;
class LessonPanel;
class UndoController;
class ParameterPanel;
class PlaybackBar;
class ScenePresenter;
class View;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // Uses `model` when given (not owned), otherwise creates its own.
    explicit MainWindow(ExplorerModel* model = nullptr, QWidget* parent = nullptr);
    ~MainWindow() override;

    ExplorerModel* model() const { return model_; }
    ParameterPanel* parameterPanel() const { return panel_; }
    AnalysisPanel* analysisPanel() const { return analysis_; }
    QList<View*> views() const { return views_; }
    View* view(const QString& name) const;
    QDockWidget* dock(const QString& name) const;  // view docks by view name; "parameters", "analysis"
    QComboBox* presetCombo() const { return presetCombo_; }
    QAction* action(const QString& objectName) const;

    // The view that export and copy act on: the last one clicked, or whose tab was clicked
    // (phase-xv at first).
    View* currentView() const;
    void setCurrentView(View* view);

    // Shows the named view alone (with the parameter panel); calling it again, or for another
    // name while maximised, restores/switches. Empty name restores.
    void maximiseView(const QString& name);
    QString maximisedView() const { return maximised_; }
    void restoreDefaultLayout();
    // For a projector: only the parameters, the phase plane (x, v) and the iteration map, the two
    // views side by side and large (View ▸ Presentation layout, F5). Off restores the layout from
    // before.
    void setPresentationLayout(bool on);
    bool presentationLayout() const { return presentation_; }
    // Presentation mode: the presentation layout full screen, and predict-then-reveal: the views
    // show the scene without its orbit and the map's fixed point (ui/scene/reveal.h) until revealed
    // (R); Esc leaves. Outside it everything is always revealed.
    void setPresentationMode(bool on);
    bool presentationMode() const { return presentationMode_; }
    void setRevealed(bool revealed);
    bool revealed() const { return !presentationMode_ || revealed_; }
    // The smallest side of a button or control of presentation mode, in pixels.
    static constexpr int presentationHitTarget = 44;

    // Lessons (Help ▸ Lessons, F2; ui/window/lessons.h): the running lesson is a dock beside the
    // views, above the parameters in their column (at the right edge when the parameters are not
    // docked), shown until the lesson ends; the views keep their room. startLesson shows lesson
    // `index` from its starting point; R (action_reveal) reveals its answer wherever the keyboard
    // focus is, except in a field that takes typed text. In presentation mode revealing the answer
    // reveals the views too.
    void startLesson(int index);
    void endLesson();
    bool lessonRunning() const { return lessonRunning_; }
    QDockWidget* lessonDock() const { return lessonDock_; }
    LessonPanel* lessonPanel() const { return lessonPanel_; }

    // Themes (ui/style/theme.h, View ▸ Theme): makes `theme` current, gives the window its palette and
    // rebuilds the views (they take their colours when built; their zoom starts afresh).
    // `remember`: kept in the settings for the next start.
    void setTheme(ThemeName theme, bool remember = true);

    // Sessions that survive (ui/model/autosave.h). With an autosave file the window writes unsaved work
    // there a few seconds after each change and removes it on a clean exit; closing with unsaved
    // changes asks Save / Discard / Cancel. Without one (tests, scripted screenshots) it asks
    // nothing. "Unsaved": the model differs from the session last saved or opened, or from the
    // state when useAutosave was called.
    void useAutosave(const QString& fileName);
    Autosave* autosave() const { return autosave_; }
    bool hasUnsavedChanges() const;
    // At start: if the autosave file exists and is newer than the last saved session, asks
    // "Restore unsaved work from <time>?" (Restore / Discard). A damaged file is ignored with a
    // message (and removed). True when work was restored.
    bool offerRestore();
    // The session file last saved or opened (empty when none).
    QString sessionFile() const { return sessionFile_; }
    // The model was loaded from this session file before the window existed (--session): Save
    // writes back to it, and it is a recent session.
    void adoptSessionFile(const QString& fileName);
    // How the window asks (a QMessageBox by default): title, text and the buttons offered, the
    // answer returned. Restore / Discard is QMessageBox::Yes (shown as "Restore") / Discard; a
    // notice offers Ok alone. Tests give their own answers here, so that no dialog blocks.
    using Asker = std::function<QMessageBox::StandardButton(const QString& title, const QString& text,
                                                            QMessageBox::StandardButtons buttons)>;
    void setAsker(Asker asker) { asker_ = std::move(asker); }
    // Where Save (when closing) writes when no session file is known: a file dialog by default; an
    // empty name cancels the close.
    void setSaveFileChooser(std::function<QString()> chooser) { saveFileChooser_ = std::move(chooser); }

    // Toolbar actions without dialogs (tests and scripting use these).
    bool exportViewTo(const QString& viewName, const QString& fileName, QSize sizePx, int dpi,
                      QString* error);
    void copyViewToClipboard(const QString& viewName = {});
    bool saveSessionTo(const QString& fileName, QString* error);
    // On failure the current session stays and, when `interactive`, a message box says why;
    // `interactive` also asks first whether to save unsaved changes (Cancel loads nothing).
    bool loadSessionFrom(const QString& fileName, QString* error, bool interactive = false);

    // Whether the view is on screen: its dock shown and, in a tab group, the current tab.
    bool isViewShown(const QString& name) const;

    // Below this size the default layout is compact: the parameters (with the analysis a tab
    // away), and the phase plane (x, v) and the iteration map side by side with the other views
    // in their tab groups.
    static constexpr QSize compactBelow{1600, 900};
    static bool isCompactSize(QSize size);
    bool compactLayout() const { return compact_; }
    // Undo and redo of every parameter change, preset and session load (Edit menu).
    UndoController* undoController() const { return undo_; }
    // Runs the jobs of the sweep and atlas views (those made with the window and those rebuilt).
    AnalysisController* analysisController() const { return analysisController_; }
    // Remember geometry, dock layout, last directory and recent sessions in `settings` (not
    // owned; it must outlive the window). Without it the window remembers nothing. Call before
    // the window is first shown: the geometry now, the dock layout once the default is laid out.
    void useSettings(ExplorerSettings* settings);
    ExplorerSettings* settings() const { return settings_; }
    QMenu* recentSessionsMenu() const { return recentMenu_; }

    // The animation's transport (ui/window/playback_bar.h), bound to the model's clock.
    PlaybackBar* playbackBar() const { return playbackBar_; }
    // File ▸ Export animation without its dialogs: `viewSpec` as --view ("mechanism+phase-xv"),
    // drawn by fresh views of the model's scene (the docked ones are not disturbed).
    bool exportAnimationTo(const QString& viewSpec, const QString& target, const AnimationSettings& settings,
                           QString* error, const AnimationProgress& progress = {}, bool* cancelled = nullptr);

    // Number of scenes pushed to views (benchmark, tests).
    unsigned long scenesShown() const { return scenesShown_; }

signals:
    // All visible views have been given the scene (after their setScene returned).
    void sceneShown(const stickslip::ui::ScenePtr& scene);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

private:
    void buildDocks();
    void buildActions();
    void buildToolBar();
    void buildCompareActions(QMenu* edit,
                             const std::function<QAction*(const QString&, const QString&, const QKeySequence&,
                                                          const QIcon&, const QString&)>& make);
    void buildStatusBar();
    void buildPlayback();  // the transport bar, the clock to the views, File ▸ Export animation
    void buildLessons();   // the lesson's dock (hidden until a lesson starts)
    void placeLessonDock();
    // After a layout is restored: the lesson's dock shown while a lesson runs, hidden otherwise.
    void keepLessonDock();
    // The width the lesson's dock takes in a column of its own beside the views; 0 when it is
    // hidden, floating or in the parameters' column.
    int lessonColumnWidth() const;
    void updateRevealAction();  // R: enabled in presentation mode and while a lesson runs
    void applyPresentationSizes();
    // New views in place of the old ones (a theme or the presentation scale changed).
    void rebuildViews();
    // The view's requests to the model (launch a trajectory) and, for the sweep and the atlas, to
    // the analysis controller (their jobs; their clicks set parameters): every view, made with the
    // window or rebuilt for a theme or presentation mode, is wired here.
    void wireView(View* v);
    void showPresentationBar(bool on);
    void applyWindowPalette();  // the theme's palette (dark), or the desktop's
    QMessageBox::StandardButton ask(const QString& title, const QString& text, QMessageBox::StandardButtons buttons);
    // Closing with unsaved changes: false when the user cancelled (or Save failed).
    bool confirmClose();
    // Unsaved changes about to be replaced (closing, loading another session): asks whether to
    // save them first; false when the user cancelled or the save failed (`notSaved` says what
    // stays then).
    bool confirmLeaving(const QString& question, const QString& notSaved);
    void exportAnimationInteractive();
    void applyDefaultLayout();
    void applyDefaultSizes();
    void showScene(const ScenePtr& scene);
    void updateMapWanted();
    void updateTitle();
    void updatePresetCombo();
    void onRejected(const QString& parameter, const QString& message);
    void exportInteractive();
    void saveInteractive();
    void loadInteractive();
    void showHelp();
    void showHtmlPage(const QString& title, const QString& resource);  // Help ▸ Theory
    void stepPreset(int direction);  // Presets ▸ Next / Previous
    void setBusyShown(bool busy);    // the status bar's "computing…" / "ready"
    void rememberDirectory(const QString& fileName);  // its directory: the next dialog's start
    void rememberSession(const QString& fileName);    // File ▸ Recent sessions

    ExplorerModel* model_ = nullptr;
    // Which scene each view draws, in which order they render (ui/window/scene_presenter.h).
    std::unique_ptr<ScenePresenter> presenter_;
    ParameterPanel* panel_ = nullptr;
    AnalysisPanel* analysis_ = nullptr;
    QList<View*> views_;
    QHash<QString, QDockWidget*> docks_;
    QHash<View*, bool> dockVisible_;
    QPointer<View> current_;
    QString maximised_;
    QByteArray stateBeforeMaximise_;
    bool presentation_ = false;
    bool presentationMode_ = false;
    bool revealed_ = true;
    bool fullScreenBeforePresentation_ = false;
    bool compact_ = false;  // the default layout applied last was the compact one
    QByteArray stateBeforePresentation_;
    QList<QAction*> presetActions_;
    QByteArray defaultState_;

    QComboBox* presetCombo_ = nullptr;
    QLabel* busyLabel_ = nullptr;
    QLabel* timeLabel_ = nullptr;
    QLabel* stopLabel_ = nullptr;
    QLabel* currentLabel_ = nullptr;
    QTimer* busyDelay_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QMenu* maximiseMenu_ = nullptr;
    unsigned long scenesShown_ = 0;
    bool shownOnce_ = false;
    bool tearingDown_ = false;  // set first thing in ~MainWindow
    QString lastDirectory_;
    UndoController* undo_ = nullptr;
    AnalysisController* analysisController_ = nullptr;
    ExplorerSettings* settings_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    PlaybackBar* playbackBar_ = nullptr;
    QToolBar* presentationBar_ = nullptr;
    Autosave* autosave_ = nullptr;
    QString sessionFile_;
    QDockWidget* lessonDock_ = nullptr;
    LessonPanel* lessonPanel_ = nullptr;
    bool lessonRunning_ = false;
    Asker asker_;
    std::function<QString()> saveFileChooser_;
};

}  // namespace stickslip::ui
