// AnalysisPlotView: what the sweep and the atlas views share. Both draw the result of a background
// job (ui/compute/analysis_jobs.h) computed from the scene's parameters and the view's own settings, not
// the scene itself.
//
// - Controls above the plot (not exported): the view's settings in rows, a Run/Cancel button, a
//   progress bar, "auto" (re-run when the model changes) and a status line for refusals and
//   notes. A typed setting that core would reject is refused in its field: the field turns red,
//   the status line says why, and the last accepted value is put back.
// - Re-running: when a new scene changes the job's inputs, the job in flight is abandoned at once
//   (stale: its result never shows) and, with "auto" on (the default), a new one starts after
//   rerunDelayMs without further change (a dragged slider is one run), while the view is shown
//   (a view behind a tab runs when it is raised). Settings changed in the view run at once. The
//   previous result stays drawn, greyed under "updating…", until the new one arrives.
// - Clicking the plot (press and release within clickTolerancePx, left button) asks the model
//   for parameter values: valuesRequested(keys, values), applied as one undo step by
//   connectAnalysisView(). A value outside its row's range (core/parameter_table.h) is refused
//   with a message in the status line; nothing is requested.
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
class QTimer;
class QVBoxLayout;

namespace stickslip {
struct ParameterRow;
}

namespace stickslip::ui {

class AnalysisJob;
class ExplorerModel;

class AnalysisPlotView : public PlotView {
    Q_OBJECT
public:
    static constexpr int rerunDelayMs = 700;

    explicit AnalysisPlotView(QWidget* parent = nullptr);
    ~AnalysisPlotView() override;

    // Starts the job for the current scene and settings (cancelling any in flight); false with
    // the reason in the status line when there is no scene or the inputs are refused.
    virtual bool run() = 0;
    // Computes the current inputs in the calling thread and shows the result (headless export).
    virtual bool runToCompletion() = 0;
    // The user's cancel: the job stops, what it computed is shown marked as cancelled.
    void cancelRun();
    bool jobRunning() const;
    // Whether the shown result was computed from the current scene and settings.
    virtual bool resultCurrent() const = 0;
    virtual bool hasResult() const = 0;

    void setAutoRun(bool on);
    bool autoRun() const;
    // The status line's text (plain), for the tests.
    QString statusText() const;
    bool statusIsError() const { return statusError_; }

    // A click at plot coordinates `p`, as the mouse would make it (the tests drive it).
    void clickAt(QPointF p) { clicked(p); }

signals:
    // Set these parameters (parameter-table keys) to these values, as one undo step.
    void valuesRequested(const QStringList& keys, const QList<double>& values);
    // A result (complete, partial after a cancel, or not) was drawn.
    void resultShown();

protected:
    // The job, for the Run button and the progress bar (set once by the subclass).
    void setJob(AnalysisJob* job);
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

    void setStatus(const QString& text, bool error = false);
    // A translucent layer of the canvas colour over the data, under the message: a result of
    // other inputs (or a cancelled one) shows through it, greyed. Hidden until shown.
    QwtPlotItem* addVeil();
    // Marks a field as refused (red) or accepted.
    static void markField(QLineEdit* field, bool refused);

    // The scene arrived (no physics): update the items that follow the model (the marker of the
    // current value); then the inputs are compared with the result's.
    virtual void sceneArrived(const Scene& scene) = 0;
    virtual void clicked(QPointF plotPosition) = 0;
    // Dragging a handle (the sweep's current-value line): whether a press at canvas pixel `px`
    // takes it (then the zoomer does not see the drag), each move's plot position (a preview)
    // and the release's (the request, as a click). Default: no handle.
    virtual bool grabsAt(QPointF px) const { (void)px; return false; }
    virtual void dragTo(QPointF plotPosition) { (void)plotPosition; }
    // Whether the job in flight computes the current inputs.
    virtual bool jobCurrent() const = 0;
    // The job in flight no longer matches the inputs: drop it.
    void abandonJob();
    // A setting was edited (a number field when its edit is finished, a chooser, a check box):
    // the subclass accepts it (then calls settingsChanged()) or refuses it in the field.
    virtual void settingEdited(QWidget* which) = 0;
    // Accepted settings changed: the stale job dropped, the new inputs run at once.
    void settingsChanged();

    // The row's range check of a clicked value: empty when accepted, else the message.
    static QString outsideRange(const ParameterRow& row, double value);
    // A clicked value rounded to 3 significant digits (what a slider would give).
    static double roundClicked(double value);

    // Draws a new result: the scene's texts again (title, details footer), the items, the zoom.
    void refresh();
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

private:
    void updateRunButton();
    void maybeSchedule();

    QWidget* controls_ = nullptr;
    QVBoxLayout* controlRows_ = nullptr;
    QVBoxLayout* runColumn_ = nullptr;
    QCheckBox* auto_ = nullptr;
    QLabel* status_ = nullptr;
    QString statusPlain_;
    bool statusError_ = false;
    AnalysisJob* job_ = nullptr;
    QTimer* rerun_ = nullptr;
    bool pendingRun_ = false;
    QPoint press_;
    bool pressed_ = false;
    bool dragging_ = false;
};

// Connects an analysis view's requests to the model: the values are set together through
// ExplorerModel::setParameters (one accepted change, so one undo step). Does nothing for other
// views.
void connectAnalysisView(View* view, ExplorerModel* model);

}  // namespace stickslip::ui
