// Benchmarks of the sweep and atlas views (not part of ctest; run bin/bench_analysis_views under
// QT_QPA_PLATFORM=offscreen):
//
//  - atlasPartialFrame: one frame of a refining atlas on screen: the partial atlas drawn from its
//    covering cells, the colour bar and the legend updated, the canvas repainted (the work done at
//    most every AnalysisJob::progressIntervalMs while cells arrive), for 32 x 32 and 128 x 128.
//  - exportRender: the picture of a finished sweep and atlas at 1600 x 1000 (the export path).
//  - jobs: the default sweep (40 values) and atlas (32 x 32) of Table 2 computed by the views'
//    jobs (run by the analysis controller), from Run to the result drawn.
#include "ui/views/view_factory.h"
#include "ui/output/export.h"
#include "ui/compute/analysis_jobs.h"
#include "ui/compute/compute_worker.h"
#include "ui/views/analysis/atlas_view.h"
#include "ui/views/analysis/sweep_view.h"
#include "ui/window/analysis_controller.h"

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>

#include <QtTest>

#include <memory>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

ScenePtr table2() {
    ComputeRequest r;
    r.generation = 1;
    return computeScene(r);
}

// A finished atlas of n x n cells with every other cell pending (a refining picture).
AtlasResultPtr partialAtlas(int n) {
    AtlasInputs in;
    in.parameters = Parameters{};
    in.parameters.formulation = Formulation::Ideal;
    in.options = defaultAtlasOptions(in.parameters);
    in.options.x.cells = in.options.y.cells = 8;
    const AtlasResult coarse = runAtlasNow(in);
    auto a = std::make_shared<AtlasResult>(coarse);
    a->options.x.cells = a->options.y.cells = n;
    a->cells.assign(std::size_t(n * n), AtlasCell{});
    for (int iy = 0; iy < n; ++iy)
        for (int ix = 0; ix < n; ++ix)
            if ((ix + iy) % 2 == 0) a->cells[std::size_t(iy * n + ix)] = coarse.cell(ix * 8 / n, iy * 8 / n);
    return a;
}

}  // namespace

class BenchAnalysisViews : public QObject {
    Q_OBJECT
private slots:
    void atlasPartialFrame_data() {
        QTest::addColumn<int>("cells");
        QTest::newRow("32x32") << 32;
        QTest::newRow("128x128") << 128;
    }
    void atlasPartialFrame() {
        QFETCH(int, cells);
        AtlasView view;
        view.setAutoRun(false);
        view.resize(800, 600);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setScene(table2());
        const AtlasResultPtr partial = partialAtlas(cells);
        const AtlasInputs inputs = *view.currentInputs();
        // As the job's cellsArrived: the picture set, the items updated, the canvas repainted now.
        QBENCHMARK {
            view.showPartial(partial, inputs);
            view.plot()->canvas()->repaint();
        }
    }

    void exportRender_data() {
        QTest::addColumn<QString>("name");
        QTest::newRow("sweep") << QStringLiteral("sweep");
        QTest::newRow("atlas") << QStringLiteral("atlas");
    }
    void exportRender() {
        QFETCH(QString, name);
        std::unique_ptr<View> v(createView(name));
        auto* view = qobject_cast<AnalysisPlotView*>(v.get());
        view->setAutoRun(false);
        AnalysisController controller;
        QVERIFY(controller.attach(view));
        view->setScene(table2());
        QVERIFY(controller.runToCompletion(view));
        QImage image;
        QBENCHMARK { image = renderViewImage(*view, QSize(1600, 1000)); }
        QVERIFY(!image.isNull());
    }

    void jobs_data() {
        QTest::addColumn<QString>("name");
        QTest::newRow("sweep") << QStringLiteral("sweep");
        QTest::newRow("atlas") << QStringLiteral("atlas");
    }
    void jobs() {
        QFETCH(QString, name);
        std::unique_ptr<View> v(createView(name));
        auto* view = qobject_cast<AnalysisPlotView*>(v.get());
        view->setAutoRun(false);
        AnalysisController controller;
        QVERIFY(controller.attach(view));
        view->setScene(table2());
        QBENCHMARK {
            QSignalSpy shown(view, &AnalysisPlotView::resultShown);
            QVERIFY(controller.run(view));
            QVERIFY(shown.wait(120000));
        }
    }
};

QTEST_MAIN(BenchAnalysisViews)
#include "bench_analysis_views.moc"
