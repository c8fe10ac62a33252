// The Qwt views and the export function, offscreen: every view renders something for a PD and a
// PID scene, exports valid PNG/SVG/PDF files of the requested size, refuses bad suffixes and
// unwritable paths without leaving files, and the phase planes launch on a click but not on a drag.
// The fast painting: screen-space decimation stays within its tolerance and keeps the ends and
// extremes, PolylineRaster paints what QPainter paints, a scene costs one paint per view. The
// layout: at a dock's size the canvas keeps most of the view and boxes of text shrink to fit.
#include "tests/views/viewscenes.h"

#include "ui/output/export.h"
#include "ui/style/style.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"
#include "ui/views/plots/iteration_map_view.h"
#include "ui/views/items/legend_items.h"
#include "ui/views/plots/phase_plane_view.h"
#include "ui/views/items/plot_items.h"
#include "ui/render/polyline_raster.h"

#include <qwt_legend_data.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_canvas.h>
#include <qwt_scale_div.h>
#include <qwt_scale_map.h>

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QPixmap>
#include <QSet>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QElapsedTimer>
#include <QThread>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <future>
#include <thread>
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
    // ... and at least this fraction of its pixels different from the render of the empty scene
    // (the same frame without the motion): axes and legends alone do not pass. 0.4 % of 800 x 600
    // is a 3-pixel line across 640 pixels (the friction law's two branches are about 0.6 %).
    static constexpr double minContentFraction = 0.004;
    // A pixel is dark ink below this grey level (of 255).
    static constexpr int darkGrey = 140;
    // A click is located to within this many pixels, converted to plot units.
    static constexpr double clickPixels = 1.5;
    // A drag of this many pixels is a zoom, not a click.
    static constexpr int dragPixels = 120;
    // Decimation: every input point within this of the decimated polyline (device pixels;
    // radius + deviation of plotitems.h, plus rounding).
    static constexpr double decimationSlackPx = 0.5 + 0.15 + 1e-6;
    // PolylineRaster against QPainter on the same polyline: total ink within this fraction, and
    // the mean absolute difference per inked pixel below this (of 255).
    static constexpr double inkRatioTolerance = 0.02;
    static constexpr double meanPixelDifference = 12.0;
    // A dock's size, and the share of its height the canvas must keep there.
    static constexpr QSize dockSize{550, 400};
    static constexpr double minCanvasHeightShare = 0.6;
};

double distanceToSegment(QPointF p, QPointF a, QPointF b) {
    const QPointF d = b - a;
    const double l2 = d.x() * d.x() + d.y() * d.y();
    double t = l2 > 0 ? ((p.x() - a.x()) * d.x() + (p.y() - a.y()) * d.y()) / l2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const QPointF q = a + t * d - p;
    return std::hypot(q.x(), q.y());
}

double distanceToPolyline(QPointF p, const QPolygonF& poly) {
    double best = 1e300;
    for (int k = 0; k + 1 < poly.size(); ++k) best = std::min(best, distanceToSegment(p, poly[k], poly[k + 1]));
    if (poly.size() == 1) best = std::hypot(p.x() - poly[0].x(), p.y() - poly[0].y());
    return best;
}

// Counts paint events of a widget.
class PaintCounter : public QObject {
public:
    int paints = 0;

protected:
    bool eventFilter(QObject*, QEvent* e) override {
        if (e->type() == QEvent::Paint) ++paints;
        return false;
    }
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

// Fraction of the pixels in which two images of one size differ.
double differingFraction(const QImage& a, const QImage& b) {
    const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
    if (x.size() != y.size()) return 1.0;
    qint64 n = 0;
    for (int r = 0; r < x.height(); ++r) {
        const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(r));
        const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(r));
        for (int c = 0; c < x.width(); ++c)
            if ((p[c] | 0xFF000000u) != (q[c] | 0xFF000000u)) ++n;
    }
    return double(n) / double(qMax<qint64>(1, qint64(x.width()) * x.height()));
}

// Fraction of the pixels darker than Thresholds::darkGrey.
double darkFraction(const QImage& image) {
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    qint64 n = 0;
    for (int r = 0; r < img.height(); ++r) {
        const auto* p = reinterpret_cast<const QRgb*>(img.constScanLine(r));
        for (int c = 0; c < img.width(); ++c)
            if (qGray(p[c]) < Thresholds::darkGrey) ++n;
    }
    return double(n) / double(qMax<qint64>(1, qint64(img.width()) * img.height()));
}

QByteArray head(const QString& file, int n) {
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return f.read(n);
}

// The views drawn by a QwtPlot (not the 3-D portrait, the mechanism or the loop diagram).
bool isQwtPlot(const QString& name) {
    std::unique_ptr<View> v(createView(name));
    return qobject_cast<PlotView*>(v.get()) != nullptr;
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
        QVERIFY(pd_->main->size() > 100);
        QVERIFY(pid_->main->size() > 100);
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

    void renderIsNotBlank() {
        QFETCH(QString, name);
        QFETCH(QString, scene);
        std::unique_ptr<View> view(createView(name));
        QVERIFY(view);
        const ScenePtr full = sceneFor(scene);
        // The same view of the same scene without its motion, map, field or curve: the frame
        // alone (axes, title, legend). The content must differ from it.
        view->setScene(testscenes::emptyScene(full));
        const QImage frame = renderViewImage(*view, Thresholds::renderSize);
        view->setScene(full);
        const QImage image = renderViewImage(*view, Thresholds::renderSize);
        QCOMPARE(image.size(), Thresholds::renderSize);
        const ImageStats s = stats(image);
        QVERIFY2(s.distinctColours >= Thresholds::minDistinctColours,
                 qPrintable(QStringLiteral("%1 distinct colours, expected at least %2")
                                .arg(s.distinctColours).arg(Thresholds::minDistinctColours)));
        const double changed = differingFraction(image, frame);
        QVERIFY2(changed >= Thresholds::minContentFraction,
                 qPrintable(QStringLiteral("%1 of the pixels differ from the empty scene's render, "
                                           "expected at least %2")
                                .arg(changed).arg(Thresholds::minContentFraction)));
    }

    void renderIsNotBlank_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("scene");
        for (const QString& name : viewNames())
            for (const char* scene : {"pd", "pid"}) {
                // PD has no map: what that view shows is the reason (mapViewSaysWhyThereIsNoMap).
                if (name == QLatin1String("iteration-map") && QLatin1String(scene) == QLatin1String("pd"))
                    continue;
                // The sweep and the atlas draw a background job's result, not the scene: their
                // content against a render without a result is tests/ui/tst_sweep_atlas_views.
                if (name == QLatin1String("sweep") || name == QLatin1String("atlas")) continue;
                QTest::addRow("%s-%s", qPrintable(name), scene) << name << QString::fromLatin1(scene);
            }
    }

    void staleMapIsMarked() {
        // A partial delivery of new parameters (Table 3: Coulomb) carrying the previous
        // parameters' map (Table 4: stiction): drawn greyed under "updating…", not as the new map.
        const ScenePtr coulomb = testscenes::pidScene("table3-b2");
        const ScenePtr partial = testscenes::partialScene(coulomb, pid_);
        QCOMPARE(partial->mapStatus, MapStatus::Stale);
        QVERIFY(partial->map && sameParameters(partial->map->parameters, pid_->parameters));
        IterationMapView view;
        view.setScene(pid_);
        QVERIFY(!view.showsStaleMap());
        const QImage current = renderViewImage(view, Thresholds::renderSize);
        view.setScene(partial);
        QVERIFY2(view.showsStaleMap(), "the previous parameters' map must be marked as out of date");
        const QImage stale = renderViewImage(view, Thresholds::renderSize);
        // Greyed: the same map drawn lighter, so the stale render has less dark ink.
        QVERIFY2(darkFraction(stale) < 0.8 * darkFraction(current),
                 qPrintable(QStringLiteral("dark ink stale %1, current %2: expected the stale map greyed")
                                .arg(darkFraction(stale)).arg(darkFraction(current))));
        view.setScene(coulomb);
        QVERIFY(!view.showsStaleMap());
    }

    void mapViewSaysWhyThereIsNoMap_data() {
        QTest::addColumn<bool>("pd");
        QTest::newRow("PID, K_i = 0") << false;
        QTest::newRow("PD") << true;
    }

    void mapViewSaysWhyThereIsNoMap() {
        QFETCH(bool, pd);
        ComputeRequest r;
        r.parameters.Ki = 0.0;
        if (pd) r.parameters.control = Control::PD;
        r.wantMap = true;
        const ScenePtr s = computeScene(r);
        QCOMPARE(s->mapStatus, MapStatus::Unavailable);
        QVERIFY2(QString::fromStdString(s->mapReason).contains(QStringLiteral("Ki > 0")),
                 s->mapReason.c_str());
        IterationMapView view;
        view.setScene(s);
        const QString message = view.messageText();
        QVERIFY2(!message.contains(QStringLiteral("computing")),
                 qPrintable(QStringLiteral("expected the reason, got \"%1\"").arg(message)));
        QVERIFY2(message.contains(QStringLiteral("Ki &gt; 0")) || message.contains(QStringLiteral("Ki > 0")),
                 qPrintable(message));
    }

    void emptyAndNullScenesAreHarmless() {
        // A scene without samples (e.g. before the first result) and no scene at all.
        auto empty = std::make_shared<Scene>();
        for (const QString& name : viewNames()) {
            std::unique_ptr<View> view(createView(name));
            view->setScene(empty);
            QCOMPARE(renderViewImage(*view, Thresholds::exportSize).size(), Thresholds::exportSize);
            view->setScene(nullptr);
            QCOMPARE(renderViewImage(*view, Thresholds::exportSize).size(), Thresholds::exportSize);
            view->resetZoom();
        }
    }

    void mapViewWithoutMapSaysSo() {
        // Renders (a message) rather than nothing, for a map still computing and under PD.
        for (const ScenePtr& s : {testscenes::pidSceneWithoutMap(pid_), pd_}) {
            IterationMapView view;
            view.setScene(s);
            const ImageStats st = stats(renderViewImage(view, Thresholds::renderSize));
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
        QVERIFY(exportView(*view, again, Thresholds::exportSize, Thresholds::exportDpi, &error));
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

    void decimationKeepsEndsExtremesAndTolerance() {
        // A noisy spiral sampled far finer than a pixel, with a sharp spike.
        std::vector<QPointF> pts;
        for (int i = 0; i <= 20000; ++i) {
            const double t = i * 1e-3;
            const double r = 80 + 3 * t + 0.05 * std::sin(997.0 * t);
            pts.emplace_back(200 + r * std::cos(t), 200 + r * std::sin(t));
        }
        pts[10000] += QPointF(0, -6);  // the tip of a turn
        auto sample = [&](int i, double* x, double* y) {
            *x = pts[size_t(i)].x();
            *y = pts[size_t(i)].y();
            return true;
        };
        auto identity = [](double x, double y) { return QPointF(x, y); };
        QPolygonF out;
        decimatePolyline(sample, 0, int(pts.size()) - 1, identity, decimationRadiusPx,
                         decimationDeviationPx, &out);
        QVERIFY2(out.size() < int(pts.size()) / 4, qPrintable(QString::number(out.size())));
        QCOMPARE(out.first(), pts.front());
        QCOMPARE(out.last(), pts.back());
        QVERIFY(out.contains(pts[10000]));
        for (size_t i = 0; i < pts.size(); i += 3)
            QVERIFY2(distanceToPolyline(pts[i], out) <= Thresholds::decimationSlackPx,
                     qPrintable(QStringLiteral("sample %1 is %2 px off").arg(i).arg(distanceToPolyline(pts[i], out))));

        // Columns: a fast oscillation keeps its envelope, at most four points per pixel column.
        std::vector<QPointF> wave;
        for (int i = 0; i <= 20000; ++i) wave.emplace_back(i * 0.02, 100 + 40 * std::sin(i * 0.37));
        auto sampleWave = [&](int i, double* x, double* y) {
            *x = wave[size_t(i)].x();
            *y = wave[size_t(i)].y();
            return true;
        };
        QPolygonF cols;
        decimateColumns(sampleWave, 0, int(wave.size()) - 1, identity, decimationRadiusPx,
                        decimationDeviationPx, &cols);
        QVERIFY(cols.size() <= 4 * 401);
        QCOMPARE(cols.first(), wave.front());
        QCOMPARE(cols.last(), wave.back());
        double lo = 1e9, hi = -1e9;
        for (const QPointF& p : cols) lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
        QVERIFY(lo < 60.01 && hi > 139.99);
    }

    void rasterPolylineMatchesQPainter() {
        QPolygonF spiral;
        for (int i = 0; i <= 3000; ++i) {
            const double t = i * 6 * M_PI / 3000;
            spiral << QPointF(150 + (50 + 8 * t) * std::cos(t), 150 + (50 + 8 * t) * std::sin(t));
        }
        QImage a(300, 300, QImage::Format_RGB32), b(300, 300, QImage::Format_RGB32);
        a.fill(Qt::white);
        b.fill(Qt::white);
        const QColor c = style::modeColor(Mode::SlipPositive);
        {
            QPainter p(&a);
            p.setRenderHint(QPainter::Antialiasing);
            p.setPen(QPen(c, 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
            p.drawPolyline(spiral);
        }
        {
            QPainter p(&b);
            p.setRenderHint(QPainter::Antialiasing);
            QVERIFY(PolylineRaster::usable(&p));
            RasterLayer layer;
            PolylineRaster r(&p, QRectF(0, 0, 300, 300), &layer);
            r.stroke(spiral, c, 2.5);
            r.finish(RasterLayer::Key());
        }
        double inkA = 0, inkB = 0, diff = 0;
        int inked = 0;
        for (int y = 0; y < 300; ++y)
            for (int x = 0; x < 300; ++x) {
                const int ga = 255 - qGray(a.pixel(x, y)), gb = 255 - qGray(b.pixel(x, y));
                inkA += ga;
                inkB += gb;
                if (ga || gb) {
                    ++inked;
                    diff += std::abs(ga - gb);
                }
            }
        QVERIFY2(std::abs(inkB / inkA - 1.0) < Thresholds::inkRatioTolerance,
                 qPrintable(QStringLiteral("ink %1 vs %2").arg(inkB).arg(inkA)));
        QVERIFY2(diff / inked < Thresholds::meanPixelDifference, qPrintable(QString::number(diff / inked)));
        // A vector device is not for it.
        QImage mono(10, 10, QImage::Format_RGB32);
        QPainter plain(&mono);
        QVERIFY(!PolylineRaster::usable(&plain));  // no antialiasing
    }

    // A layer painted ahead that the paint needs: taken and painted by the paint when the pool has
    // not started it; waited for when running, but only LayerAhead::adoptWaitMs: a pool thread
    // that does not get a core (idle priority on a busy machine) leaves the paint to paint it.
    void layerAheadIsTakenOrLeftToThePaint() {
        const int threads = LayerAhead::poolThreads();
        QVERIFY(threads >= 1);
        std::promise<void> release;
        const std::shared_future<void> released = release.get_future().share();
        struct Release {  // the pool's threads go free however the test ends
            std::promise<void>& p;
            bool done = false;
            void now() {
                if (!done) p.set_value();
                done = true;
            }
            ~Release() { now(); }
        } releaser{release};
        std::atomic<int> running{0}, finished{0};
        const QRectF canvas(0, 0, 40, 30);
        const RasterLayer::Key key;
        const auto blocking = [&](PolylineRaster& raster) {
            ++running;
            released.wait();
            raster.stroke(QPolygonF{QPointF(2, 2), QPointF(38, 28)}, Qt::black, 2.0);
            ++finished;
        };
        std::vector<std::shared_ptr<LayerAhead>> busy;
        for (int k = 0; k < threads; ++k) busy.push_back(LayerAhead::start(canvas, key, blocking));
        QElapsedTimer guard;  // only against a hang
        guard.start();
        while (running.load() < threads && guard.elapsed() < 10000) QThread::msleep(1);
        QCOMPARE(running.load(), threads);

        // Every pool thread is busy: this one is still queued, the paint takes it.
        std::thread::id paintedOn;
        const auto queued = LayerAhead::start(canvas, key, [&](PolylineRaster& raster) {
            paintedOn = std::this_thread::get_id();
            raster.stroke(QPolygonF{QPointF(2, 28), QPointF(38, 2)}, Qt::black, 2.0);
        });
        QImage image(40, 30, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        QPainter painter(&image);
        RasterLayer layer;
        QVERIFY2(queued->adoptInto(&layer, &painter, key), "expected the paint to take a layer not started");
        QVERIFY2(paintedOn == std::this_thread::get_id(), "expected it painted on the paint's thread");
        QVERIFY2(!layer.dirty.isEmpty(), "expected the taken layer to hold its stroke");

        // A running one that does not end: after adoptWaitMs the paint paints it itself.
        RasterLayer notYet;
        QVERIFY2(!busy.front()->adoptInto(&notYet, &painter, key),
                 "expected a layer still running after the wait to be left to the paint");
        QVERIFY(notYet.dirty.isEmpty());

        releaser.now();
        // Finished (on a loaded machine a pool thread may take longer than adoptWaitMs to get a
        // core after its release: this is about a finished layer, so wait until they all are).
        guard.restart();
        while (finished.load() < threads && guard.elapsed() < 10000) QThread::msleep(1);
        QCOMPARE(finished.load(), threads);
        for (std::size_t k = 1; k < busy.size(); ++k) {
            RasterLayer done;
            QVERIFY2(busy[k]->adoptInto(&done, &painter, key), "expected a finished layer to be adopted");
            QVERIFY(!done.dirty.isEmpty());
        }
    }

    // The canvas legend renders an entry afresh only when what it shows changed: a new title, or a
    // new icon (another pen), in an unchanged layout; and the picture is the one rendered without
    // the entry cache.
    void canvasLegendRendersOnlyChangedEntries() {
        QwtPlot plot;
        plot.setAutoReplot(false);
        auto* legend = new CanvasLegendItem(QFont(), Qt::AlignTop | Qt::AlignRight);
        legend->attach(&plot);
        std::vector<QwtPlotCurve*> curves;
        for (int k = 0; k < 4; ++k) {
            auto* c = new QwtPlotCurve(QStringLiteral("curve %1").arg(k));
            c->setPen(QPen(QColor::fromHsv(60 * k, 200, 200), 2.0));
            c->setItemAttribute(QwtPlotItem::Legend, true);
            c->setLegendIconSize(QSize(22, 12));
            c->attach(&plot);
            curves.push_back(c);
        }
        plot.resize(400, 300);
        plot.replot();
        const QRectF canvas(0, 0, 300, 200);
        const QwtScaleMap map;
        const auto render = [&](QImage* out) {
            QPixmap pixmap(300, 200);  // a device the legend caches for
            pixmap.fill(Qt::white);
            QPainter p(&pixmap);
            p.setRenderHint(QPainter::Antialiasing);
            legend->draw(&p, map, map, canvas);
            p.end();
            *out = pixmap.toImage();
        };
        QImage first, again, renamed, repainted;
        render(&first);
        QCOMPARE(legend->lastEntriesRendered(), 4);
        curves[1]->setTitle(QStringLiteral("curve 7"));  // digits: the same width, the same layout
        render(&renamed);
        QCOMPARE(legend->lastEntriesRendered(), 1);
        curves[2]->setPen(QPen(Qt::black, 3.0));
        render(&repainted);
        QCOMPARE(legend->lastEntriesRendered(), 1);
        QVERIFY2(renamed != first && repainted != renamed, "expected each change to show");
        // The entries' sizes, kept by label: those Qwt measures.
        for (const QwtPlotCurve* c : curves)
            for (const QwtLegendData& d : c->legendData())
                QCOMPARE(legend->minimumSize(d), legend->QwtPlotLegendItem::minimumSize(d));
        // The same picture as the legend drawn directly (onto an image: not cached).
        QImage direct(300, 200, QImage::Format_ARGB32_Premultiplied);
        direct.fill(Qt::white);
        {
            QPainter p(&direct);
            p.setRenderHint(QPainter::Antialiasing);
            legend->draw(&p, map, map, canvas);
        }
        int differing = 0;
        const QImage cached = repainted.convertToFormat(QImage::Format_ARGB32_Premultiplied);
        for (int y = 0; y < 200; ++y)
            for (int x = 0; x < 300; ++x) {
                const QRgb a = cached.pixel(x, y), b = direct.pixel(x, y);
                if (std::abs(qRed(a) - qRed(b)) > 2 || std::abs(qGreen(a) - qGreen(b)) > 2 ||
                    std::abs(qBlue(a) - qBlue(b)) > 2)
                    ++differing;
            }
        QVERIFY2(differing == 0, qPrintable(QStringLiteral("%1 pixels differ by more than 2 levels from "
                                                          "the legend drawn directly").arg(differing)));
    }

    void oneSceneOnePaint_data() {
        QTest::addColumn<QString>("name");
        for (const QString& name : viewNames())
            if (isQwtPlot(name)) QTest::newRow(qPrintable(name)) << name;
    }

    void oneSceneOnePaint() {
        QFETCH(QString, name);
        std::unique_ptr<View> view(createView(name));
        view->resize(Thresholds::dockSize);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
        view->setScene(pd_);
        QCoreApplication::processEvents();
        QwtPlot* plot = view->findChild<QwtPlot*>();
        PaintCounter counter;
        plot->canvas()->installEventFilter(&counter);
        for (const ScenePtr& s : {pid_, pd_, pid_}) {
            counter.paints = 0;
            view->setScene(s);
            QCoreApplication::processEvents();
            QCOMPARE(counter.paints, 1);
        }
    }

    // A shown phase plane following new scenes keeps its axes while the orbit stays inside them
    // and fills at least PlotView::autoscaleKeepShare of them; a larger orbit, a much smaller one,
    // Esc (reset zoom) and a view that is not shown (an export) fit the orbit exactly.
    void axesStandStillWhileTheOrbitFits() {
        auto sceneFrom = [](double x0) {
            ComputeRequest r;
            r.simulation.tEnd = 20.0;
            r.initialState = State(0.0, x0, 0.0);
            r.generation = 7;
            return computeScene(r);
        };
        const ScenePtr base = sceneFrom(0.20), inside = sceneFrom(0.19), larger = sceneFrom(0.30),
                       small = sceneFrom(0.05);
        auto xAxis = [](PlotView& v) {
            const QwtInterval i = v.plot()->axisInterval(QwtAxis::XBottom);
            return std::make_pair(i.minValue(), i.maxValue());
        };
        auto exactFor = [&](const ScenePtr& s) {  // the axis a view not shown gives the scene
            std::unique_ptr<View> hidden(createView(QStringLiteral("phase-xv")));
            auto* pv = qobject_cast<PlotView*>(hidden.get());
            pv->setScene(s);
            return xAxis(*pv);
        };
        QVERIFY2(exactFor(inside) != exactFor(base), "the two orbits differ in extent");
        std::unique_ptr<View> view(createView(QStringLiteral("phase-xv")));
        auto* pv = qobject_cast<PlotView*>(view.get());
        view->resize(Thresholds::dockSize);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
        pv->setScene(base);
        QCOMPARE(xAxis(*pv), exactFor(base));
        pv->setScene(inside);
        QVERIFY2(xAxis(*pv) == exactFor(base), "a slightly smaller orbit keeps the axes");
        pv->setScene(larger);
        QVERIFY2(xAxis(*pv) == exactFor(larger), "a larger orbit widens the axes to fit it exactly");
        pv->setScene(small);
        QVERIFY2(xAxis(*pv) == exactFor(small), "a much smaller orbit fits exactly");
        pv->setScene(base);
        pv->setScene(inside);
        pv->resetZoom();
        QVERIFY2(xAxis(*pv) == exactFor(inside), "Esc fits the picture exactly");
    }

    void dockSizeLeavesTheCanvasMostOfTheView_data() {
        QTest::addColumn<QString>("name");
        for (const QString& name : viewNames())
            if (isQwtPlot(name)) QTest::newRow(qPrintable(name)) << name;
    }

    void dockSizeLeavesTheCanvasMostOfTheView() {
        QFETCH(QString, name);
        std::unique_ptr<View> view(createView(name));
        view->resize(Thresholds::dockSize);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
        view->setScene(pid_);
        QCoreApplication::processEvents();
        auto* pv = qobject_cast<PlotView*>(view.get());
        QVERIFY(pv);
        QCOMPARE(pv->footer(), PlotView::Footer::None);
        QVERIFY(!pv->footerText().isEmpty());  // the title's tooltip instead
        const double share = double(pv->plot()->canvas()->height()) / view->height();
        QVERIFY2(share >= Thresholds::minCanvasHeightShare, qPrintable(QString::number(share)));
        // A large export shows the footer.
        QCOMPARE(PlotView::footerFor(QSizeF(1600, 1000)), PlotView::Footer::Full);
        QCOMPARE(PlotView::footerFor(QSizeF(800, 600)), PlotView::Footer::Parameters);
    }

    void mapNumbersShrinkToStayOffTheData() {
        IterationMapView view;
        view.setScene(pid_);
        AdaptiveTextBox* box = nullptr;
        for (QwtPlotItem* item : view.plot()->itemList(RttiAdaptiveTextBox))
            if (item->isVisible()) box = static_cast<AdaptiveTextBox*>(item);
        QVERIFY(box);
        QVERIFY(box->variants().size() >= 2);
        (void)renderViewImage(view, QSize(1600, 1000));
        QCOMPARE(box->lastVariant(), 0);  // the whole table
        (void)renderViewImage(view, QSize(560, 420));
        QVERIFY(box->lastVariant() > 0);  // a shorter one
    }

    void cobwebConvergesToTheStableFixedPoint() {
        QVERIFY(pid_->map);
        const MapResult& map = *pid_->map;
        QVERIFY(!map.fixedPoints.empty());
        const Cobweb& web = pid_->cobweb;
        QVERIFY(web.onPoints);
        QVERIFY(web.path.size() >= 5);
        double nearest = 1e9;
        for (const FixedPoint& fp : map.fixedPoints)
            if (fp.stable) nearest = std::min(nearest, std::abs(web.path.back().first - fp.x));
        QVERIFY2(nearest < 0.01, qPrintable(QString::number(nearest)));
    }
};

QTEST_MAIN(TestViews)
#include "tst_views.moc"
