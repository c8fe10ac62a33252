// AnalysisPlotView: what the sweep and the atlas views share. Both draw the result of a background
// job computed from the scene's parameters and the view's own settings, not the scene itself; the
// analysis controller (ui/window/analysis_controller.h) starts the jobs and hands their results,
// partial pictures and progress to the view. The view only draws and emits requests.
//
// - Controls above the plot (not exported): the view's settings in rows, a Run/Cancel button, a
//   progress bar, "auto" (re-run when the model changes) and a status line for refusals and
//   notes. The view parses what is typed: a field that does not hold a number is refused in the
//   field at once (red, the reason in the status line, the last accepted value put back). What
//   parses is emitted as settingsEdited (in the subclass), and the controller accepts it
//   (acceptEdit) or refuses it with core's reason (refuseEdit), said in the same way.
// - Requests: Run emits runRequested (Cancel, while a job runs, cancelRequested); "auto" emits
//   autoRunToggled; every scene emits sceneReceived before the items are drawn (so that the
//   controller can drop a job of other inputs and set the reason first), and showing the view
//   emits viewShown (a view behind a tab runs when it is raised).
// - Drawn state, set by the controller: whether a job runs (setJobRunning: the button says
//   Cancel, the plot "updating…"), its progress (showProgress), why there is no result for the
//   current inputs (setReason), the status line (setStatus). The previous result stays drawn,
//   greyed under "updating…", until the new one arrives.
// - Clicking the plot (press and release within clickTolerancePx, left button) asks for
//   parameter values: valuesRequested(keys, values), which the controller applies to the model as
//   one undo step. A value outside its row's range (core/parameter_table.h) is refused with a
//   message in the status line; nothing is requested.
#pragma once

#include "ui/views/frame/plot_view.h"

#include <QList>
#include <QString>
#include <QStringList>

#include <functional>

class QCheckBox;
class QwtPlotItem;
class QwtScaleEngine;
class QComboBox;
class QHBoxLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QVBoxLayout;

namespace stickslip {
struct ParameterRow;
}

namespace stickslip::ui {

class AnalysisPlotView : public PlotView {
    Q_OBJECT
public:
    explicit AnalysisPlotView(QWidget* parent = nullptr);
    ~AnalysisPlotView() override;

    // Whether the shown result was computed from the current scene and settings.
    virtual bool resultCurrent() const = 0;
    virtual bool hasResult() const = 0;

    // A job for this view started (true) or ended (false): the button says Cancel or Run; a start
    // sets the progress bar to 0 and draws "computing…" / "updating…".
    void setJobRunning(bool running);
    // Whether a job runs, as the controller last said.
    bool jobRunning() const { return jobRunning_; }
    // The running job's progress: `done` of `total` steps, on the progress bar.
    void showProgress(int done, int total);
    // Why there is no result for the current scene and settings (core's refusal), said on the plot
    // from the next redraw on; empty when the inputs are accepted.
    void setReason(const QString& why) { reason_ = why; }
    QString reason() const { return reason_; }
    // The items drawn again from the result and the scene, and the plot replotted.
    void redrawNow();
    // Draws a new result: the scene's texts again (title, details footer), the items, the zoom.
    void refresh();
    // The status line: plain text, red when `error`; empty hides it.
    void setStatus(const QString& text, bool error = false);
    // The status line's text (plain), for the tests.
    QString statusText() const;
    bool statusIsError() const { return statusError_; }
    // The delay after a change of the model before "auto" re-runs, stated in its tooltip.
    void setAutoRunDelay(int milliseconds);

    void setAutoRun(bool on);
    bool autoRun() const;

    // A click at plot coordinates `p`, as the mouse would make it (the tests drive it).
    void clickAt(QPointF p) { clicked(p); }

signals:
    // Set these parameters (parameter-table keys) to these values, as one undo step.
    void valuesRequested(const QStringList& keys, const QList<double>& values);
    // A result (complete, partial after a cancel, or not) was drawn.
    void resultShown();
    // Run pressed while no job runs: compute the current inputs.
    void runRequested();
    // Cancel pressed while a job runs: stop it, keep what it computed.
    void cancelRequested();
    // "auto" checked or unchecked.
    void autoRunToggled(bool on);
    // A scene arrived; its items are drawn right after this signal returns.
    void sceneReceived();
    // The view came on screen.
    void viewShown();

protected:
    // The Run button, "auto" and the progress bar, right of the rows (called once by the
    // subclass, after its rows).
    void addRunControls();
    // A new row of controls (Run, "auto" and the progress bar are a column right of the rows).
    QHBoxLayout* addControlRow();
    QLineEdit* addNumberField(QHBoxLayout* row, const QString& objectName, const QString& tooltip,
                              int widthChars = 5);
    QComboBox* addParameterChooser(QHBoxLayout* row, const QString& objectName, const QString& tooltip);
    QCheckBox* addCheck(QHBoxLayout* row, const QString& objectName, const QString& text,
                        const QString& tooltip);
    QLabel* addLabel(QHBoxLayout* row, const QString& text);
    // The row of a chooser's current item.
    static const ParameterRow* chosenRow(const QComboBox* chooser);
    static void chooseRow(QComboBox* chooser, const ParameterRow* row);
    // The number in a field (C locale); NaN when it is not one.
    static double fieldValue(const QLineEdit* field);
    static void setFieldValue(QLineEdit* field, double value);

    // A translucent layer of the canvas colour over the data, under the message: a result of
    // other inputs (or a cancelled one) shows through it, greyed. Hidden until shown.
    QwtPlotItem* addVeil();
    // Marks a field as refused (red) or accepted.
    static void markField(QLineEdit* field, bool refused);
    // The settings form's answers, the same in the sweep and the atlas. A refusal: `restore`
    // puts the accepted settings back in the controls, `field` (a line edit, or null) is marked
    // and the reason goes to the status line. Whether the controls can hold settings: `show`
    // puts them in, `parse` reads them back (its reason, empty when they parse), `restore` undoes.
    void refuseInForm(const QString& why, QWidget* field, const std::function<void()>& restore);
    static QString formRefusalOf(const std::function<void()>& show, const std::function<QString()>& parse,
                                 const std::function<void()>& restore);

    // The scene arrived (no physics): the settings' defaults at the first one. The items are
    // drawn next (redraw), after sceneReceived.
    virtual void sceneArrived(const Scene& scene) = 0;
    // The items from the result and the scene; no replot.
    virtual void redraw() = 0;
    virtual void clicked(QPointF plotPosition) = 0;
    // Dragging a handle (the sweep's current-value line): whether a press at canvas pixel `px`
    // takes it (then the zoomer does not see the drag), each move's plot position (a preview)
    // and the release's (the request, as a click). Default: no handle.
    virtual bool grabsAt(QPointF px) const { (void)px; return false; }
    virtual void dragTo(QPointF plotPosition) { (void)plotPosition; }
    // A setting was edited (a number field when its edit is finished, a chooser, a check box):
    // the subclass parses the controls and emits its settingsEdited, or refuses what does not
    // parse in the field.
    virtual void settingEdited(QWidget* which) = 0;

    // The row's range check of a clicked value: empty when accepted, else the message.
    static QString outsideRange(const ParameterRow& row, double value);
    // A clicked value rounded to 3 significant digits (what a slider would give).
    static double roundClicked(double value);

    // A logarithmic scale with 1-2-5 ticks within the decades (Qwt's own has one per decade,
    // too few on a sweep of a decade or two).
    static QwtScaleEngine* readableLogScale();

    void updateItems(const Scene& scene) final;
    // Parameter planes have no time: the playback clock redraws nothing here.
    void playheadChanged() override {}
    void showEvent(QShowEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

    QPushButton* runButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QString reason_;  // why there is no result for these inputs (empty when there is one)

private:
    void updateRunButton();

    QWidget* controls_ = nullptr;
    QVBoxLayout* controlRows_ = nullptr;
    QVBoxLayout* runColumn_ = nullptr;
    QCheckBox* auto_ = nullptr;
    QLabel* status_ = nullptr;
    QString statusPlain_;
    bool statusError_ = false;
    bool jobRunning_ = false;
    QPoint press_;
    bool pressed_ = false;
    bool dragging_ = false;
};

}  // namespace stickslip::ui
