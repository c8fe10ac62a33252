// MainWindow: the running lesson (ui/window/lessons.h) in a dock beside the views, and R, which
// reveals its answer (and in presentation mode the views' answer) from anywhere in the window.
#include "ui/window/main_window.h"

#include "ui/window/dock_title_bar.h"
#include "ui/window/lessons.h"

#include <QAction>
#include <QDockWidget>
#include <QStatusBar>
#include <QTimer>

#include <algorithm>

namespace stickslip::ui {

void MainWindow::buildLessons() {
    lessonPanel_ = new LessonPanel(model_, this);
    lessonDock_ = new QDockWidget(tr("Lesson"), this);
    lessonDock_->setObjectName(QStringLiteral("dock_lesson"));
    lessonDock_->setWidget(lessonPanel_);
    lessonDock_->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                             QDockWidget::DockWidgetFloatable);
    lessonDock_->setTitleBarWidget(
        new DockTitleBar(lessonDock_, {}, tr("End the lesson; Help \u25B8 Lessons (F2) opens it again")));
    // Its close button ends the lesson (eventFilter).
    lessonDock_->installEventFilter(this);
    addDockWidget(Qt::RightDockWidgetArea, lessonDock_);
    lessonDock_->hide();

    auto showTitle = [this](int index) {
        lessonDock_->setWindowTitle(tr("Lesson %1 of %2").arg(index + 1).arg(int(lessons().size())));
    };
    showTitle(lessonPanel_->currentLesson());
    connect(lessonPanel_, &LessonPanel::lessonChanged, this, showTitle);
    connect(lessonPanel_, &LessonPanel::revealedChanged, this, [this](bool on) {
        // One answer: the lesson's and, in presentation mode, the views' orbit and fixed point.
        if (presentationMode_) setRevealed(on);
        updateRevealAction();
    });
    connect(lessonPanel_, &LessonPanel::lessonFailed, this, [this](const QString& error) {
        statusBar()->showMessage(tr("The lesson's starting point was not loaded: %1").arg(error), 8000);
    });
    connect(lessonPanel_, &LessonPanel::endRequested, this, &MainWindow::endLesson);
}

void MainWindow::startLesson(int index) {
    if (!lessonPanel_ || index < 0 || index >= int(lessons().size())) return;
    lessonRunning_ = true;
    if (lessonDock_->isHidden()) placeLessonDock();
    lessonDock_->raise();
    QString error;
    if (!lessonPanel_->selectLesson(index, &error))
        statusBar()->showMessage(tr("The lesson's starting point was not loaded: %1").arg(error), 8000);
    // A new question: in presentation mode the views hide their answer too.
    if (presentationMode_) setRevealed(lessonPanel_->revealed());
    updateRevealAction();
}

void MainWindow::endLesson() {
    if (!lessonDock_) return;
    lessonRunning_ = false;
    lessonDock_->hide();
    updateRevealAction();
}

void MainWindow::placeLessonDock() {
    lessonDock_->setFloating(false);
    QDockWidget* params = docks_.value(QStringLiteral("parameters"));
    // Above the parameters, in their column: the question over the controls it asks to change,
    // and the views keep all their room (at 1280 x 720 two columns beside the panels would leave
    // them too narrow for their titles). Without the parameters docked: at the right edge.
    const bool aboveParameters = params && !params->isHidden() && !params->isFloating() &&
                                 dockWidgetArea(params) != Qt::NoDockWidgetArea;
    if (aboveParameters) {
        const Qt::DockWidgetArea area = dockWidgetArea(params);
        // A dock in a tab group cannot be split: the parameters' tab mates (the analysis in the
        // compact layout) step out for the split and join them again after it.
        const QList<QDockWidget*> mates = tabifiedDockWidgets(params);
        for (QDockWidget* d : mates) addDockWidget(Qt::RightDockWidgetArea, d);
        addDockWidget(area, lessonDock_);
        splitDockWidget(params, lessonDock_, Qt::Vertical);
        splitDockWidget(lessonDock_, params, Qt::Vertical);  // the lesson on top
        for (QDockWidget* d : mates) tabifyDockWidget(params, d);
        params->raise();
    } else {
        addDockWidget(Qt::RightDockWidgetArea, lessonDock_);
    }
    lessonDock_->show();
    // The sizes once the layout has the dock: the lesson most of the column's height (the
    // question and what to change in sight, the answer scrolled to), the parameters the rest
    // (they scroll).
    QTimer::singleShot(0, this, [this, aboveParameters] {
        if (tearingDown_ || !lessonRunning_ || lessonDock_->isHidden() || lessonDock_->isFloating()) return;
        QDockWidget* params = docks_.value(QStringLiteral("parameters"));
        if (aboveParameters && params && !params->isHidden()) {
            const int h = lessonDock_->height() + params->height();
            const int lesson = std::min(460, h * 3 / 5);
            resizeDocks({lessonDock_, params}, {lesson, h - lesson}, Qt::Vertical);
        } else if (presentation_) {
            applyPresentationSizes();
        } else if (maximised_.isEmpty()) {
            applyDefaultSizes();
        }
    });
}

void MainWindow::keepLessonDock() {
    if (!lessonDock_) return;
    if (lessonRunning_ && lessonDock_->isHidden()) placeLessonDock();
    else if (!lessonRunning_ && !lessonDock_->isHidden()) lessonDock_->hide();
}

int MainWindow::lessonColumnWidth() const {
    if (!lessonDock_ || lessonDock_->isHidden() || lessonDock_->isFloating()) return 0;
    if (dockWidgetArea(lessonDock_) != Qt::RightDockWidgetArea) return 0;  // in the parameters' column
    // Narrow: the question wraps; the views get the room.
    return std::max(lessonPanel_->minimumSizeHint().width(), 300);
}

void MainWindow::updateRevealAction() {
    QAction* a = action(QStringLiteral("action_reveal"));
    if (!a) return;
    a->setEnabled(presentationMode_ || lessonRunning_);
    const QSignalBlocker block(a);
    a->setChecked(lessonRunning_ && lessonPanel_ ? lessonPanel_->revealed() : revealed_);
}

}  // namespace stickslip::ui
