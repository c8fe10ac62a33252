// MainWindow: what it remembers between runs (ui/persist/settings.h), the autosave of unsaved work
// (ui/model/autosave.h) and the questions on closing and at start.
#include "ui/window/main_window.h"

#include "ui/model/autosave.h"
#include "ui/model/explorer_model.h"
#include "ui/persist/settings.h"

#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QPushButton>
#include <QStatusBar>

#include <cstdio>

namespace stickslip::ui {

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!confirmClose()) {
        event->ignore();
        return;
    }
    if (settings_) {
        settings_->saveWindow(*this);
        // The window is closing: a settings file that cannot be written is said on standard error.
        if (!settings_->sync())
            std::fprintf(stderr, "stickslip-explorer: cannot write the settings file '%s'; the previous settings are kept\n",
                         qPrintable(settings_->fileName()));
    }
    // A clean exit: nothing to restore next time.
    if (autosave_) autosave_->remove();
    QMainWindow::closeEvent(event);
}

bool MainWindow::confirmClose() {
    return confirmLeaving(tr("The parameters differ from the last saved session. Save them before closing?"),
                          tr("The session was not saved, the window stays open."));
}

bool MainWindow::confirmLeaving(const QString& question, const QString& notSaved) {
    if (!autosave_ || !autosave_->unsaved()) return true;
    const QMessageBox::StandardButton answer =
        ask(tr("Unsaved changes"), question, QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Discard) return true;
    if (answer != QMessageBox::Save) return false;
    QString file = sessionFile_;
    if (file.isEmpty()) {
        if (saveFileChooser_) {
            file = saveFileChooser_();
        } else {
            const QString dir = lastDirectory_.isEmpty() ? QDir::homePath() : lastDirectory_;
            file = QFileDialog::getSaveFileName(this, tr("Save session"),
                                                QDir(dir).filePath(QStringLiteral("session.json")),
                                                tr("Session (*.json)"));
        }
    }
    if (file.isEmpty()) return false;
    QString error;
    if (saveSessionTo(file, &error)) return true;
    ask(tr("Session not saved"), QStringLiteral("%1\n\n%2").arg(notSaved, error), QMessageBox::Ok);
    return false;
}

QMessageBox::StandardButton MainWindow::ask(const QString& title, const QString& text,
                                            QMessageBox::StandardButtons buttons) {
    if (asker_) return asker_(title, text, buttons);
    QMessageBox box(QMessageBox::Question, title, text, buttons, this);
    if (buttons.testFlag(QMessageBox::Yes))
        if (QAbstractButton* b = box.button(QMessageBox::Yes)) b->setText(tr("Restore"));
    if (buttons == QMessageBox::Ok) box.setIcon(QMessageBox::Warning);
    return QMessageBox::StandardButton(box.exec());
}

void MainWindow::useAutosave(const QString& fileName) {
    delete autosave_;
    autosave_ = fileName.isEmpty() ? nullptr : new Autosave(model_, fileName, this);
    if (autosave_)
        connect(autosave_, &Autosave::failed, this, [this](const QString& error) {
            const QString text = tr("Autosave failed, the previous autosave is kept: %1").arg(error);
            statusBar()->showMessage(text, 10000);
            ask(tr("Autosave failed"), text, QMessageBox::Ok);
        });
    updateTitle();  // the unsaved mark now follows the autosave's baseline
}

bool MainWindow::hasUnsavedChanges() const { return autosave_ && autosave_->unsaved(); }

bool MainWindow::offerRestore() {
    if (!autosave_ || !autosave_->exists()) return false;
    const QDateTime at = autosave_->writtenAt();
    // Older than the session saved last: that session holds the newer work.
    if (settings_) {
        const QStringList recent = settings_->recentSessions();
        if (!recent.isEmpty() && QFileInfo(recent.first()).lastModified() > at) return false;
    }
    const QString when = QLocale().toString(at, QLocale::ShortFormat);
    const QMessageBox::StandardButton answer =
        ask(tr("Restore unsaved work"), tr("Restore unsaved work from %1?").arg(when),
            QMessageBox::Yes | QMessageBox::Discard);
    if (answer != QMessageBox::Yes) {
        autosave_->remove();
        return false;
    }
    QString error;
    if (!autosave_->restore(&error)) {
        // Damaged (cut short by the crash, or edited): said once, then gone.
        autosave_->remove();
        const QString text = tr("The autosaved work could not be restored and was discarded: %1").arg(error);
        statusBar()->showMessage(text, 10000);
        ask(tr("Autosave not restored"), text, QMessageBox::Ok);
        return false;
    }
    statusBar()->showMessage(tr("Restored unsaved work from %1").arg(when), 6000);
    return true;
}

void MainWindow::useSettings(ExplorerSettings* settings) {
    settings_ = settings;
    if (!settings_) return;
    lastDirectory_ = settings_->lastDirectory();
    settings_->restoreGeometry(*this);
    // The saved theme is made current by main() before the window builds its views (unless
    // --theme chose another for the run).
}

void MainWindow::rememberDirectory(const QString& fileName) {
    lastDirectory_ = QFileInfo(fileName).absolutePath();
    if (settings_) settings_->setLastDirectory(lastDirectory_);
}

void MainWindow::rememberSession(const QString& fileName) {
    rememberDirectory(fileName);
    if (settings_) settings_->addRecentSession(fileName);
}

}  // namespace stickslip::ui
