// MainWindow: the animation. The transport bar bound to the model's clock, the clock's time on
// every shown view, and File ▸ Export animation with a progress bar and cancel.
#include "ui/window/main_window.h"

#include "ui/window/animation_dialog.h"
#include "ui/model/explorer_model.h"
#include "ui/model/playback_clock.h"
#include "ui/window/playback_bar.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStatusBar>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace stickslip::ui {

void MainWindow::buildPlayback() {
    playbackBar_ = new PlaybackBar(model_->playback(), this);
    addToolBarBreak(Qt::TopToolBarArea);
    addToolBar(Qt::TopToolBarArea, playbackBar_);
    for (QAction* a : playbackBar_->actions()) addAction(a);  // shortcuts with the bar hidden too
    connect(model_->playback(), &PlaybackClock::timeChanged, this, [this](double t) {
        if (tearingDown_) return;
        for (View* v : std::as_const(views_))
            if (dockVisible_.value(v, true)) v->setPlayhead(t);
    });
}

bool MainWindow::exportAnimationTo(const QString& viewSpec, const QString& target, const AnimationSettings& settings,
                                   QString* error, const AnimationProgress& progress, bool* cancelled) {
    const QStringList names = animationViewNames(viewSpec, error);
    if (names.isEmpty()) return false;
    const ScenePtr scene = model_->scene();
    if (!scene) {
        if (error) *error = tr("nothing to animate yet: the first result is still being computed");
        return false;
    }
    std::vector<std::unique_ptr<View>> owned;
    std::vector<View*> views;
    const QSize cell(std::max(16, settings.size.width() / int(names.size())), settings.size.height());
    for (const QString& n : names) {
        owned.emplace_back(createView(n));
        owned.back()->resize(cell);
        owned.back()->setScene(scene);
        views.push_back(owned.back().get());
    }
    AnimationSettings s = settings;
    if (std::isnan(s.start)) s.start = model_->playback()->time() < model_->playback()->end() ? model_->playback()->time()
                                                                                               : model_->playback()->start();
    return exportAnimation(views, *scene, s, target, error, progress, cancelled);
}

void MainWindow::exportAnimationInteractive() {
    QStringList names, titles;
    for (View* v : std::as_const(views_)) {
        names << v->viewName();
        titles << v->viewTitle();
    }
    View* cur = currentView();
    const PlaybackClock* clock = model_->playback();
    AnimationDialog dialog(names, titles, cur ? cur->viewName() : QStringLiteral("phase-xv"),
                           clock->end() - clock->start(), this);
    const QString dir = lastDirectory_.isEmpty() ? QDir::homePath() : lastDirectory_;
    dialog.setTarget(QDir(dir).filePath(QStringLiteral("animation.gif")));
    if (dialog.exec() != QDialog::Accepted) return;
    rememberDirectory(dialog.target());
    model_->playback()->pause();

    QProgressDialog progress(tr("Rendering the animation\u2026"), tr("Cancel"), 0, 100, this);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    progress.setValue(0);
    QString error;
    bool cancelled = false;
    const bool ok = exportAnimationTo(
        dialog.viewSpec(), dialog.target(), dialog.settings(), &error,
        [&progress](int done, int total) {
            progress.setMaximum(total);
            progress.setValue(done);
            QApplication::processEvents();
            return !progress.wasCanceled();
        },
        &cancelled);
    progress.reset();
    if (ok)
        statusBar()->showMessage(tr("Animation exported to %1").arg(QDir::toNativeSeparators(dialog.target())), 5000);
    else if (cancelled)
        statusBar()->showMessage(tr("Animation export cancelled; nothing written"), 5000);
    else {
        statusBar()->showMessage(tr("Export failed: %1").arg(error), 10000);
        ask(tr("Export failed"), error, QMessageBox::Ok);
    }
}

}  // namespace stickslip::ui
