// Not in ctest (timings depend on the machine): the cost of the animation. Per view, one playhead
// move with its redraw into an 800 x 600 image; and the export of 60 frames of
// mechanism+phase-xv at 960 x 540 to GIF and to PNG frames. Run bin/bench_animation (offscreen).
#include "../views/viewscenes.h"

#include "ui/output/animation.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>

#include <cstdio>
#include <memory>

using namespace stickslip;
using namespace stickslip::ui;

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    const ScenePtr scene = testscenes::pidScene();
    const double t0 = scene->main->t.front(), t1 = scene->main->t.back();
    std::printf("%-16s %s\n", "view", "ms per playhead move + render (800x600)");
    for (const QString& name : viewNames()) {
        std::unique_ptr<View> v(createView(name));
        v->resize(800, 600);
        v->setAttribute(Qt::WA_DontShowOnScreen);
        v->show();
        v->setScene(scene);
        QCoreApplication::sendPostedEvents();
        const int n = 60;
        QElapsedTimer timer;
        timer.start();
        for (int k = 0; k < n; ++k) {
            v->setPlayhead(t0 + (t1 - t0) * k / n);
            renderViewImage(*v, QSize(800, 600));
        }
        std::printf("%-16s %.2f\n", qPrintable(name), timer.nsecsElapsed() / 1e6 / n);
    }
    QTemporaryDir dir;
    std::unique_ptr<View> mech(createView(QStringLiteral("mechanism"))), xv(createView(QStringLiteral("phase-xv")));
    for (View* v : {mech.get(), xv.get()}) {
        v->resize(480, 540);
        v->setScene(scene);
    }
    AnimationSettings s;
    s.fps = 15;
    s.duration = 4.0;
    for (const QString& target : {dir.filePath(QStringLiteral("a.gif")), dir.filePath(QStringLiteral("frames"))}) {
        QElapsedTimer timer;
        timer.start();
        QString error;
        if (!exportAnimation({mech.get(), xv.get()}, *scene, s, target, &error)) {
            std::fprintf(stderr, "bench_animation: %s\n", qPrintable(error));
            return 1;
        }
        const QFileInfo info(target);
        std::printf("%s: 60 frames of mechanism+phase-xv 960x540 in %.0f ms (%.1f ms a frame)%s\n",
                    info.suffix() == QLatin1String("gif") ? "GIF" : "PNG frames", timer.nsecsElapsed() / 1e6,
                    timer.nsecsElapsed() / 1e6 / 60,
                    info.isFile() ? qPrintable(QStringLiteral(", %1 kB").arg(info.size() / 1024)) : "");
    }
    return 0;
}
