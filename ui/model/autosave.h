// Autosave: a crash-safe copy of unsaved work. While the model differs from its baseline (the last
// session saved or opened, or the state the window started with), the session is written a few
// seconds after each change to one file (by default in the application's data location), all or
// nothing and synced (ui/persist/file_writer.h through ExplorerModel::saveSession): a crash, a full
// disk or a signal never leaves half a file, and a failed write keeps the previous autosave (and
// is reported once by failed() until a write succeeds again). Only a regular file is written. The file is
// removed when the model is back at its baseline, on a clean exit, and when the user declines to
// restore it. At the next start the window offers it back (MainWindow::offerRestore).
#pragma once

#include "ui/model/explorer_model.h"

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>

namespace stickslip::ui {

class Autosave : public QObject {
    Q_OBJECT
public:
    // The pause after the last change before the file is written.
    static constexpr int delayMs = 3000;
    // <application data location>/autosave.json (e.g. ~/.local/share/stickslip/stickslip-explorer/).
    static QString defaultFile();

    // Watches `model` (not owned); the current state is the baseline.
    Autosave(ExplorerModel* model, const QString& fileName, QObject* parent = nullptr);

    QString fileName() const { return fileName_; }
    // The model's current state is saved work (after a session was saved or opened).
    void setBaseline();
    // Whether the model differs from the baseline.
    bool unsaved() const;

    // Writes the file now (false with *error when it cannot be written).
    bool writeNow(QString* error = nullptr);
    // Removes the file (a clean exit, or the user's choice).
    void remove();
    // Whether the file exists, and when it was written.
    bool exists() const;
    QDateTime writtenAt() const;
    // Loads the file into the model. On a damaged file returns false with *error naming what is
    // wrong, the model unchanged. The baseline stays: restored work is still unsaved.
    bool restore(QString* error);

signals:
    void written();
    // A timed write failed (the previous autosave is kept): once until a write succeeds again.
    void failed(const QString& error);

private:
    void onChanged();

    ExplorerModel* model_;
    QString fileName_;
    ModelSnapshot baseline_;
    QTimer timer_;
    bool warned_ = false;  // failed() said since the last good write
};

}  // namespace stickslip::ui
