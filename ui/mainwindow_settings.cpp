// MainWindow: what it remembers between runs (ui/settings.h).
#include "ui/mainwindow.h"

#include "ui/settings.h"

#include <QCloseEvent>
#include <QFileInfo>

namespace stickslip::ui {

void MainWindow::closeEvent(QCloseEvent* event) {
    if (settings_) {
        settings_->saveWindow(*this);
        settings_->sync();
    }
    QMainWindow::closeEvent(event);
}

void MainWindow::useSettings(ExplorerSettings* settings) {
    settings_ = settings;
    if (!settings_) return;
    lastDirectory_ = settings_->lastDirectory();
    settings_->restoreGeometry(*this);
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
