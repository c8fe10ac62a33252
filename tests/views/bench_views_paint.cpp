// Not a test: the paint cost of each view for the Table 2 PID scene (stiction, b = 0, Karnopp band,
// RK4 h = 1e-3, a 20 s orbit from (0, 0.2, 0): 20,001 samples) at the window's default dock size,
//   bench_views_paint [runs [width height [view name]]]
// For every view it prints the median over `runs` of
//  - setScene: View::setScene on a shown widget (for the Qwt views this includes the replot, which
//    paints the canvas at once; for the 3-D view, which paints later, the following repaint),
//  - replot: QwtPlot::replot and a repaint of the canvas with nothing changed, or the 3-D
//    view's repaint,
//  - export: renderImage at the same size,
// and how many times the canvas was painted per setScene (it must be once).
#include "ui/output/export.h"
#include "ui/compute/compute_worker.h"
#include "core/iteration_map.h"
#include "core/linear_analysis.h"
#include "core/simulation.h"
#include "ui/compute/compute_worker.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QEvent>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

ScenePtr table2Scene(double ki, unsigned long generation) {
    ComputeRequest r;
    r.parameters.Ki = ki;
    r.simulation.tEnd = 20.0;
    r.initialState = State(0.0, 0.2, 0.0);
    r.wantMap = true;
    r.generation = generation;
    return computeScene(r);
}

class PaintCounter : public QObject {
public:
    int paints = 0;

protected:
    bool eventFilter(QObject*, QEvent* e) override {
        if (e->type() == QEvent::Paint) ++paints;
        return false;
    }
};

double msSince(const QElapsedTimer& t) { return double(t.nsecsElapsed()) / 1e6; }

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    const int runs = argc > 1 ? std::max(1, atoi(argv[1])) : 15;
    const QSize size = argc > 3 ? QSize(atoi(argv[2]), atoi(argv[3])) : QSize(550, 400);
    const QString only = argc > 4 ? QString::fromLocal8Bit(argv[4]) : QString();

    const ScenePtr scenes[2] = {table2Scene(100.0, 1), table2Scene(99.0, 2)};
    std::printf("Table 2 PID scene: %zu samples; views at %dx%d; median of %d runs\n",
                scenes[0]->main->size(), size.width(), size.height(), runs);
    std::printf("%-16s %10s %10s %10s %8s\n", "view", "setScene", "replot", "export", "paints");

    double sumSet = 0.0;
    for (const QString& name : viewNames()) {
        if (!only.isEmpty() && name != only) continue;
        std::unique_ptr<View> view(createView(name));
        view->resize(size);
        view->show();
        QCoreApplication::processEvents();
        QwtPlot* plot = view->findChild<QwtPlot*>();
        PaintCounter counter;
        QWidget* painted = plot ? plot->canvas() : view.get();
        painted->installEventFilter(&counter);
        view->setScene(scenes[1]);
        QCoreApplication::processEvents();

        std::vector<double> set, replot, exported;
        int paints = 0;
        for (int i = 0; i < runs; ++i) {
            counter.paints = 0;
            QElapsedTimer t;
            t.start();
            view->setScene(scenes[i % 2]);
            if (!plot) view->repaint();  // the 3-D view paints on the next event: force it
            QCoreApplication::processEvents();
            set.push_back(msSince(t));
            paints = std::max(paints, counter.paints);

            // A repaint with nothing changed (the canvas's backing store invalidated).
            t.restart();
            if (plot) {
                plot->replot();
                plot->canvas()->repaint();
            } else {
                view->repaint();
            }
            replot.push_back(msSince(t));
        }
        for (int i = 0; i < runs; ++i) {
            QElapsedTimer t;
            t.start();
            const QImage image = renderViewImage(*view, size);
            exported.push_back(msSince(t));
        }
        sumSet += median(set);
        std::printf("%-16s %8.2f ms %7.2f ms %7.2f ms %8d\n", qPrintable(name), median(set),
                    median(replot), median(exported), paints);
    }
    std::printf("sum of the setScene medians: %.1f ms\n", sumSet);
    return 0;
}
