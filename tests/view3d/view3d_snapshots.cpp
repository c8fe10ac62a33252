// Renders the 3-D phase portrait's standard pictures to PNG (1600x1000) and prints paint times,
// for judging the view by eye: view3d_snapshots [output dir, default /tmp/view3d].
#include "core/simulation.h"
#include "ui/output/export.h"
#include "ui/compute/compute_worker.h"
#include "ui/views/phase3d/phase3d_view.h"

#include <QApplication>
#include <QDir>
#include <QPainter>

#include <cstdio>
#include <memory>

using namespace stickslip;
using namespace stickslip::ui;

namespace {
ScenePtr scene(Control control, double tEnd, const std::vector<State>& launches, double b = 0.0,
               State z0 = State(0.0, 0.2, 0.0)) {
    ComputeRequest r;
    r.initialState = z0;
    r.parameters.control = control;
    r.parameters.b = b;
    r.simulation.tEnd = tEnd;
    r.launchedStarts = launches;
    return computeScene(r);
}

void save(Phase3DView& v, const QString& dir, const QString& name, const Camera3D& cam) {
    v.setCamera(cam);
    QString error;
    const QString path = dir + "/" + name;
    if (!exportView(v, path, QSize(1600, 1000), 96, &error))
        std::fprintf(stderr, "%s: %s\n", qPrintable(path), qPrintable(error));
    else
        std::printf("wrote %s (%.1f ms, %zu samples, %zu drawn)\n", qPrintable(path),
                    v.lastRenderStats().milliseconds, v.lastRenderStats().samples, v.lastRenderStats().drawn);
}

void timing(Phase3DView& v, const char* what) {
    QImage img(1600, 1000, QImage::Format_RGB32);
    double best = 1e9, sum = 0;
    const int runs = 7;
    for (int i = 0; i < runs; ++i) {
        QPainter p(&img);
        v.paint(&p, QRectF(0, 0, 1600, 1000), 96);
        p.end();
        best = std::min(best, v.lastRenderStats().milliseconds);
        sum += v.lastRenderStats().milliseconds;
    }
    std::printf("%s: %zu samples, %zu drawn, paint best %.2f ms, mean %.2f ms (1600x1000)\n", what,
                v.lastRenderStats().samples, v.lastRenderStats().drawn, best, sum / runs);
}
}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    const QString dir = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("/tmp/view3d");
    QDir().mkpath(dir);
    Phase3DView v;
    const Camera3D def = Camera3D::defaultView();

    v.setScene(scene(Control::PID, 20.0, {}));
    save(v, dir, "pid.png", def);
    Camera3D c = def;
    c.rotate(60, -10);
    save(v, dir, "pid-rotated.png", c);
    c = def;
    c.perspective = false;
    save(v, dir, "pid-ortho.png", c);
    c = def;
    c.rotate(0, 50);
    save(v, dir, "pid-above.png", c);
    c = def;
    c.rotate(0, -45);
    save(v, dir, "pid-below.png", c);
    v.setCamera(def);
    timing(v, "PID 20 s");

    v.setScene(scene(Control::PID, 20.0, {State(0.0, -0.3, 0.0), State(0.03, 0.05, 0.0), State(-0.02, 0.4, 0.0)}));
    save(v, dir, "launched.png", def);

    v.setScene(scene(Control::PD, 20.0, {}));
    save(v, dir, "pd.png", def);  // (0, 0.2, 0) is inside E_PD: stuck from the start
    v.setScene(scene(Control::PD, 20.0, {State(0.0, -0.8, 0.0)}, 0.0, State(0.0, 1.0, 0.0)));
    save(v, dir, "pd-spiral.png", def);

    v.setScene(scene(Control::PID, 200.0, {}));
    v.setCamera(def);
    timing(v, "PID 200 s");
    return 0;
}
