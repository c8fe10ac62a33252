// The Qwt views and the export function, offscreen: every view renders something for a PD and a
// PID scene, exports valid PNG/SVG/PDF files of the requested size, refuses bad suffixes and
// unwritable paths without leaving files, and the phase planes launch on a click but not on a drag.
#include "tests/views/viewscenes.h"

#include "ui/export.h"
#include "ui/view.h"
#include "ui/views/iterationmapview.h"
#include "ui/views/phaseplaneview.h"

#include <qwt_plot.h>
#include <qwt_scale_div.h>

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QSet>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

// Every threshold and tolerance of this suite.
struct Thresholds {
    static constexpr QSize renderSize{800, 600};
    static constexpr QSize exportSize{640, 400};
    static constexpr int exportDpi = 96;
    // A rendered view is "not blank" with at least this many distinct colours ...
    static constexpr int minDistinctColours = 16;
    // ... and at least this fraction of its pixels different from the white background.
    static constexpr double minInkFraction = 0.02;
    // A click is located to within this many pixels, converted to plot units.
    static constexpr double clickPixels = 1.5;
    // A drag of this many pixels is a zoom, not a click.
    static constexpr int dragPixels = 120;
};

struct ImageStats {
    int distinctColours = 0;
    double inkFraction = 0.0;
};

ImageStats stats(const QImage& image) {
    QSet<QRgb> colours;
    qint64 ink = 0;
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    for (int y = 0; y < img.height(); ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) {
            const QRgb c = line[x] | 0xFF000000u;
            colours.insert(c);
            if (c != 0xFFFFFFFFu) ++ink;
        }
    }
    return {int(colours.size()), double(ink) / double(qMax<qint64>(1, qint64(img.width()) * img.height()))};
}

QByteArray head(const QString& file, int n) {
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return f.read(n);
}

}  // namespace

class TestViews : public QObject {
    Q_OBJECT

private:
    ScenePtr pd_, pid_;
    ScenePtr sceneFor(const QString& which) const { return which == QLatin1String("pd") ? pd_ : pid_; }

private slots:
    void initTestCase() {
        pd_ = testscenes::pdScene();
        pid_ = testscenes::pidScene();
        QVERIFY(pd_->main.size() > 100);
        QVERIFY(pid_->main.size() > 100);
        QVERIFY(pid_->map.has_value());
        QVERIFY(!pid_->map->points.empty());
    }

    void viewNamesCreateTheirViews() {
        const QStringList names = viewNames();
        for (const char* required : {"phase-xv", "sticking-plane", "phase-yv", "time",
                                     "friction-law", "iteration-map"})
            QVERIFY2(names.contains(QLatin1String(required)), required);
        for (const QString& name : names) {
            std::unique_ptr<View> view(createView(name));
            QVERIFY2(view, qPrintable(name));
            QCOMPARE(view->viewName(), name);
            QVERIFY(!view->viewTitle().isEmpty());
            QCOMPARE(view->needsMap(), name == QLatin1String("iteration-map"));
        }
        QVERIFY(createView(QStringLiteral("no-such-view")) == nullptr);
    }

    void renderIsNotBlank_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("scene");
        for (const QString& name : viewNames())
            for (const char* scene : {"pd", "pid"})
                QTest::addRow("%s-%s", qPrintable(name), scene) << name << QString::fromLatin1(scene);
    }

    void renderIsNotBlank() {
        QFETCH(QString, name);
        QFETCH(QString, scene);
        std::unique_ptr<View> view(createView(name));
        QVERIFY(view);
        view->setScene(sceneFor(scene));
        const QImage image = view->renderImage(Thresholds::renderSize);
        QCOMPARE(image.size(), Thresholds::renderSize);
        const ImageStats s = stats(image);
        QVERIFY2(s.distinctColours >= Thresholds::minDistinctColours,
                 qPrintable(QStringLiteral("%1 distinct colours, expected at least %2")
                                .arg(s.distinctColours).arg(Thresholds::minDistinctColours)));
        QVERIFY2(s.inkFraction >= Thresholds::minInkFraction,
                 qPrintable(QStringLiteral("%1 of the pixels differ from white, expected at least %2")
                                .arg(s.inkFraction).arg(Thresholds::minInkFraction)));
    }

    void emptyAndNullScenesAreHarmless() {
        // A scene without samples (e.g. before the first result) and no scene at all.
        auto empty = std::make_shared<Scene>();
        for (const QString& name : viewNames()) {
            std::unique_ptr<View> view(createView(name));
            view->setScene(empty);
            QCOMPARE(view->renderImage(Thresholds::exportSize).size(), Thresholds::exportSize);
            view->setScene(nullptr);
            QCOMPARE(view->renderImage(Thresholds::exportSize).size(), Thresholds::exportSize);
            view->resetZoom();
        }
    }

    void mapViewWithoutMapSaysSo() {
        // Renders (a message) rather than nothing, for a map still computing and under PD.
        for (const ScenePtr& s : {testscenes::pidSceneWithoutMap(pid_), pd_}) {
            IterationMapView view;
            view.setScene(s);
            const ImageStats st = stats(view.renderImage(Thresholds::renderSize));
            QVERIFY(st.distinctColours >= Thresholds::minDistinctColours);
        }
    }

    void exportWritesValidFiles_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("suffix");
        for (const QString& name : viewNames())
            for (const char* suffix : {"png", "svg", "pdf", "PNG"})
                QTest::addRow("%s.%s", qPrintable(name), suffix) << name << QString::fromLatin1(suffix);
    }

    void exportWritesValidFiles() {
        QFETCH(QString, name);
        QFETCH(QString, suffix);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        std::unique_ptr<View> view(createView(name));
        view->setScene(pid_);
        const QString file = dir.filePath(name + QStringLiteral(".") + suffix);
        QString error;
        QVERIFY2(exportView(*view, file, Thresholds::exportSize, Thresholds::exportDpi, &error),
                 qPrintable(error));
        QVERIFY(error.isEmpty());
        QVERIFY(QFileInfo(file).size() > 0);
        const QString lower = suffix.toLower();
        if (lower == QLatin1String("png")) {
            QImage image(file);
            QVERIFY(!image.isNull());
            QCOMPARE(image.size(), Thresholds::exportSize);
            QVERIFY(stats(image).distinctColours >= Thresholds::minDistinctColours);
        } else if (lower == QLatin1String("svg")) {
            const QByteArray start = head(file, 64).trimmed();
            QVERIFY2(start.startsWith("<?xml") || start.startsWith("<svg"), start.constData());
            QSvgRenderer renderer(file);
            QVERIFY(renderer.isValid());
        } else {
            QVERIFY(head(file, 5).startsWith("%PDF"));
        }
        // The view's own exportTo is the same function.
        const QString again = dir.filePath(QStringLiteral("again.png"));
        QVERIFY(view->exportTo(again, Thresholds::exportSize, Thresholds::exportDpi, &error));
        QCOMPARE(QImage(again).size(), Thresholds::exportSize);
    }

    void exportRefusesBadSuffix() {
        QTemporaryDir dir;
        std::unique_ptr<View> view(createView(QStringLiteral("phase-xv")));
        view->setScene(pid_);
        for (const QString& fileName : {QStringLiteral("plot.bmpx"), QStringLiteral("plot")}) {
            const QString file = dir.filePath(fileName);
            QString error;
            QVERIFY(!exportView(*view, file, Thresholds::exportSize, Thresholds::exportDpi, &error));
            QVERIFY(!error.isEmpty());
            QVERIFY2(!QFileInfo::exists(file), qPrintable(file));
        }
        QVERIFY(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).isEmpty());
        QCOMPARE(supportedExportSuffixes(),
                 (QStringList{QStringLiteral("png"), QStringLiteral("svg"), QStringLiteral("pdf")}));
    }

    void exportRefusesUnwritablePath() {
        std::unique_ptr<View> view(createView(QStringLiteral("time")));
        view->setScene(pid_);
        const QString file = QStringLiteral("/nonexistent-stickslip-dir/sub/plot.png");
        QString error;
        QVERIFY(!exportView(*view, file, Thresholds::exportSize, Thresholds::exportDpi, &error));
        QVERIFY(error.contains(QStringLiteral("plot.png")));
        QVERIFY(!QFileInfo::exists(file));
    }

    void failedExportLeavesExistingFileAlone() {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("keep.png"));
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("old contents");
        }
        std::unique_ptr<View> view(createView(QStringLiteral("phase-xv")));
        view->setScene(pid_);
        QString error;
        QVERIFY(!exportView(*view, file, QSize(0, 10), Thresholds::exportDpi, &error));
        QVERIFY(!error.isEmpty());
        QCOMPARE(head(file, 100), QByteArray("old contents"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).size(), 1);
    }

    void clickInPhasePlaneLaunches_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<double>("a");  // plot coordinates of the click
        QTest::addColumn<double>("b");
        QTest::newRow("phase-xv") << QStringLiteral("phase-xv") << 0.1 << 0.2;
        QTest::newRow("sticking-plane") << QStringLiteral("sticking-plane") << 0.01 << -0.05;
        QTest::newRow("phase-yv") << QStringLiteral("phase-yv") << -0.01 << 0.1;
    }

    void clickInPhasePlaneLaunches() {
        QFETCH(QString, name);
        QFETCH(double, a);
        QFETCH(double, b);
        std::unique_ptr<View> view(createView(name));
        auto* plane = qobject_cast<PhasePlaneView*>(view.get());
        QVERIFY(plane);
        view->resize(Thresholds::renderSize);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
        view->setScene(pid_);
        QwtPlot* plot = view->findChild<QwtPlot*>();
        QVERIFY(plot);
        QWidget* canvas = plot->canvas();

        std::vector<State> launched;
        connect(view.get(), &View::launchRequested, this,
                [&launched](const State& z) { launched.push_back(z); });

        const QPoint pixel(qRound(plot->transform(QwtAxis::XBottom, a)),
                           qRound(plot->transform(QwtAxis::YLeft, b)));
        QVERIFY(canvas->rect().contains(pixel));
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, pixel);
        QCOMPARE(launched.size(), size_t(1));

        const double tolA = Thresholds::clickPixels *
                            std::abs(plot->invTransform(QwtAxis::XBottom, 1) -
                                     plot->invTransform(QwtAxis::XBottom, 0));
        const double tolB = Thresholds::clickPixels *
                            std::abs(plot->invTransform(QwtAxis::YLeft, 1) -
                                     plot->invTransform(QwtAxis::YLeft, 0));
        const State& z = launched.front();
        const int ia = stateIndex(plane->horizontal()), ib = stateIndex(plane->vertical());
        QVERIFY2(std::abs(z[ia] - a) <= tolA, qPrintable(QString::number(z[ia])));
        QVERIFY2(std::abs(z[ib] - b) <= tolB, qPrintable(QString::number(z[ib])));
        const int hidden = 3 - ia - ib;
        QCOMPARE(z[hidden], pid_->initialState[hidden]);
    }

    void dragZoomsAndDoesNotLaunch() {
        std::unique_ptr<View> view(createView(QStringLiteral("phase-xv")));
        view->resize(Thresholds::renderSize);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
        view->setScene(pid_);
        QwtPlot* plot = view->findChild<QwtPlot*>();
        QWidget* canvas = plot->canvas();
        int launches = 0;
        connect(view.get(), &View::launchRequested, this, [&launches](const State&) { ++launches; });

        const double widthBefore = plot->axisScaleDiv(QwtAxis::XBottom).range();
        const QPoint from = canvas->rect().center() - QPoint(Thresholds::dragPixels, Thresholds::dragPixels / 2);
        const QPoint to = canvas->rect().center() + QPoint(Thresholds::dragPixels, Thresholds::dragPixels / 2);
        QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, from);
        for (int k = 1; k <= 8; ++k) {
            const QPoint p = from + (to - from) * k / 8;
            QMouseEvent move(QEvent::MouseMove, p, canvas->mapToGlobal(p), Qt::NoButton,
                             Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(canvas, &move);
        }
        QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, to);
        QCOMPARE(launches, 0);
        const double widthAfter = plot->axisScaleDiv(QwtAxis::XBottom).range();
        QVERIFY2(widthAfter < 0.8 * widthBefore,
                 qPrintable(QStringLiteral("%1 -> %2").arg(widthBefore).arg(widthAfter)));

        // A new scene keeps the user's zoom; resetZoom() goes back to the data.
        view->setScene(pid_);
        QCOMPARE(plot->axisScaleDiv(QwtAxis::XBottom).range(), widthAfter);
        view->resetZoom();
        QCOMPARE(plot->axisScaleDiv(QwtAxis::XBottom).range(), widthBefore);
    }

    void cobwebConvergesToTheStableFixedPoint() {
        QVERIFY(pid_->map);
        const MapResult& map = *pid_->map;
        QVERIFY(!map.fixedPoints.empty());
        bool usedPoints = false;
        const std::vector<QPointF> web = IterationMapView::cobweb(map, pid_->cobwebStart, &usedPoints);
        QVERIFY(usedPoints);
        QVERIFY(web.size() >= 5);
        double nearest = 1e9;
        for (const FixedPoint& fp : map.fixedPoints)
            if (fp.stable) nearest = std::min(nearest, std::abs(web.back().x() - fp.x));
        QVERIFY2(nearest < 0.01, qPrintable(QString::number(nearest)));
    }
};

QTEST_MAIN(TestViews)
#include "tst_views.moc"
