// Phase3DView: renders the PID and PD scenes (core simulate(), Table 2), reacts to the mouse, the
// wheel and the keyboard, resets exactly, and exports PNG/SVG/PDF without ever leaving a partial
// file. Runs offscreen (QT_QPA_PLATFORM=offscreen from CTest).
#include "core/simulation.h"
#include "ui/output/export.h"
#include "ui/compute/compute_worker.h"
#include "ui/style/style.h"
#include "ui/views/phase3d/phase3d_geometry.h"
#include "ui/views/phase3d/phase3d_view.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QSet>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

// Every threshold of this suite, in one place.
namespace limits {
const QSize imageSize(800, 600);
const QSize exportSize(640, 400);
constexpr int exportDpi = 96;
constexpr int minDistinctColours = 40;       // a drawn picture, not a flat fill
constexpr int minNonWhitePercent = 5;        // of all pixels
constexpr int minModePixels = 60;            // pixels in the colour family of each mode
constexpr double modeColourTolerance = 28.0; // RGB distance to the mode colour or a lighter tint
constexpr double maxWhitening = 0.40;        // depth cueing lightens far segments up to this much
constexpr double paintBudgetMs = 20.0;       // the goal for 20k samples (Release build), printed
const QSize timingSize(1600, 1000);
}  // namespace limits

// Table 2 (stiction, b = 0, Karnopp band) from z0. Under PD the default (0, 0.2, 0) lies in E_PD
// (|K_p x| < F_s: stuck from the start), so the PD scene starts at x = 1 m and spirals into E_PD.
ScenePtr makeScene(Control control, double tEnd = 20.0, std::vector<State> launches = {},
                   State z0 = State(0.0, 0.2, 0.0)) {
    ComputeRequest r;
    r.parameters.control = control;
    r.simulation.tEnd = tEnd;
    r.initialState = z0;
    r.launchedStarts = std::move(launches);
    return computeScene(r);
}

// Pixels whose colour is `c` or a tint of it towards white (depth cueing) within the tolerance.
int countColourFamily(const QImage& img, const QColor& c) {
    int n = 0;
    const double r0 = c.red(), g0 = c.green(), b0 = c.blue();
    for (int y = 0; y < img.height(); ++y) {
        const QRgb* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) {
            const double r = qRed(line[x]), g = qGreen(line[x]), b = qBlue(line[x]);
            // Best whitening amount a for this pixel, clamped to [0, maxWhitening].
            const double dr = 255 - r0, dg = 255 - g0, db = 255 - b0;
            const double den = dr * dr + dg * dg + db * db;
            double a = den > 0 ? ((r - r0) * dr + (g - g0) * dg + (b - b0) * db) / den : 0.0;
            a = std::clamp(a, 0.0, limits::maxWhitening);
            const double er = r - (r0 + a * dr), eg = g - (g0 + a * dg), eb = b - (b0 + a * db);
            if (std::sqrt(er * er + eg * eg + eb * eb) <= limits::modeColourTolerance) ++n;
        }
    }
    return n;
}

int distinctColours(const QImage& img) {
    QSet<QRgb> set;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) set.insert(img.pixel(x, y));
    return set.size();
}

int nonWhitePercent(const QImage& img) {
    qint64 n = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) n += (img.pixel(x, y) & 0xFFFFFF) != 0xFFFFFF;
    return static_cast<int>(100 * n / (qint64(img.width()) * img.height()));
}

void sendWheel(QWidget* w, int angleDeltaY) {
    const QPointF pos(w->width() / 2.0, w->height() / 2.0);
    QWheelEvent e(pos, w->mapToGlobal(pos), QPoint(), QPoint(0, angleDeltaY), Qt::NoButton, Qt::NoModifier,
                  Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &e);
}

// Best of `runs` paints: the least disturbed by other processes on the machine.
double bestRenderMs(const Phase3DView& view, int runs, Phase3DView::RenderStats* stats) {
    QImage img(limits::timingSize, QImage::Format_RGB32);
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        img.fill(Qt::white);
        QPainter p(&img);
        view.paint(&p, QRectF(QPointF(0, 0), QSizeF(limits::timingSize)), 96);
        p.end();
        ms.push_back(view.lastRenderStats().milliseconds);
    }
    *stats = view.lastRenderStats();
    return *std::min_element(ms.begin(), ms.end());
}

}  // namespace

class TestView3D : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        pid_ = makeScene(Control::PID);
        pd_ = makeScene(Control::PD, 20.0, {}, State(0.0, 1.0, 0.0));
        QVERIFY(pid_->main->size() > 1000);
        QVERIFY(pd_->main->size() > 1000);
    }

    void identity() {
        Phase3DView v;
        QCOMPARE(v.viewName(), QStringLiteral("phase-3d"));
        QCOMPARE(v.viewTitle(), QStringLiteral("Phase portrait (y, x, v)"));
        QVERIFY(!v.needsMap());
    }

    void rendersWithoutScene() {
        Phase3DView v;
        const QImage img = renderViewImage(v, limits::imageSize);
        QCOMPARE(img.size(), limits::imageSize);
        QVERIFY(nonWhitePercent(img) >= 1);  // the empty box and the message
    }

    void rendersPidWithModeColours() {
        Phase3DView v;
        v.setScene(pid_);
        v.setLegendVisible(false);  // its line samples would count as mode colours
        const QImage img = renderViewImage(v, limits::imageSize);
        QCOMPARE(img.size(), limits::imageSize);
        QVERIFY2(distinctColours(img) >= limits::minDistinctColours, "the PID picture is nearly flat");
        QVERIFY(nonWhitePercent(img) >= limits::minNonWhitePercent);
        for (Mode m : {Mode::Stick, Mode::SlipPositive, Mode::SlipNegative}) {
            const int n = countColourFamily(img, style::modeColor(m));
            qInfo("PID, %s: %d pixels", qPrintable(style::modeLabel(m)), n);
            QVERIFY2(n >= limits::minModePixels,
                     qPrintable(QStringLiteral("mode %1: %2 pixels of its colour, expected >= %3")
                                    .arg(style::modeLabel(m)).arg(n).arg(limits::minModePixels)));
        }
    }

    void rendersPd() {
        Phase3DView v;
        v.setScene(pd_);
        v.setLegendVisible(false);
        const QImage img = renderViewImage(v, limits::imageSize);
        QVERIFY(distinctColours(img) >= limits::minDistinctColours);
        QVERIFY(nonWhitePercent(img) >= limits::minNonWhitePercent);
        // From x = 1 m the PD loop (overdamped with Table 2 gains) slides back and sticks in E_PD.
        for (Mode m : {Mode::Stick, Mode::SlipNegative}) {
            const int n = countColourFamily(img, style::modeColor(m));
            qInfo("PD, %s: %d pixels", qPrintable(style::modeLabel(m)), n);
            QVERIFY2(n >= limits::minModePixels,
                     qPrintable(QStringLiteral("PD, mode %1: %2 pixels").arg(style::modeLabel(m)).arg(n)));
        }
        // PID and PD pictures differ (the PD note, no S1/S2 band).
        Phase3DView w;
        w.setScene(pid_);
        w.setLegendVisible(false);
        QVERIFY(renderViewImage(w, limits::imageSize) != img);
    }

    void widgetPaintsLikeRenderImage() {
        Phase3DView v;
        v.setScene(pid_);
        v.resize(limits::imageSize);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QImage grabbed = v.grab().toImage().convertToFormat(QImage::Format_RGB32);
        QCOMPARE(grabbed.size(), limits::imageSize * v.devicePixelRatioF());
        qInfo("widget: device pixel ratio %.2f, logical dpi %d", v.devicePixelRatioF(), v.logicalDpiY());
        if (v.devicePixelRatioF() == 1.0 && v.logicalDpiY() == 96)
            QVERIFY(grabbed == renderViewImage(v, limits::imageSize));  // one paint routine
        QVERIFY(distinctColours(grabbed) >= limits::minDistinctColours);
    }

    void dragRotatesAndResetRestores() {
        Phase3DView v;
        v.setScene(pid_);
        v.resize(limits::imageSize);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        const QImage before = renderViewImage(v, limits::imageSize);
        const Camera3D start = v.camera();

        QTest::mousePress(&v, Qt::LeftButton, Qt::NoModifier, QPoint(400, 300));
        QTest::mouseMove(&v, QPoint(440, 315));
        QTest::mouseMove(&v, QPoint(500, 340));
        QTest::mouseRelease(&v, Qt::LeftButton, Qt::NoModifier, QPoint(500, 340));
        QVERIFY(v.camera() != start);
        QVERIFY(v.camera().yawDeg != start.yawDeg);
        QVERIFY(v.camera().pitchDeg != start.pitchDeg);
        const QImage rotated = renderViewImage(v, limits::imageSize);
        QVERIFY(rotated != before);

        v.resetZoom();
        QVERIFY(v.camera() == Camera3D::defaultView());
        QVERIFY(renderViewImage(v, limits::imageSize) == before);

        // A double-click resets too.
        QTest::mousePress(&v, Qt::LeftButton, Qt::NoModifier, QPoint(300, 300));
        QTest::mouseMove(&v, QPoint(380, 260));
        QTest::mouseRelease(&v, Qt::LeftButton, Qt::NoModifier, QPoint(380, 260));
        QVERIFY(v.camera() != start);
        QTest::mouseDClick(&v, Qt::LeftButton, Qt::NoModifier, QPoint(380, 260));
        QVERIFY(v.camera() == Camera3D::defaultView());
        QVERIFY(renderViewImage(v, limits::imageSize) == before);
    }

    void wheelZooms() {
        Phase3DView v;
        v.setScene(pid_);
        v.resize(limits::imageSize);
        const QImage before = renderViewImage(v, limits::imageSize);
        const double d0 = v.camera().distance;
        sendWheel(&v, 240);
        QVERIFY(v.camera().distance < d0);
        QVERIFY(renderViewImage(v, limits::imageSize) != before);
        sendWheel(&v, -480);
        QVERIFY(v.camera().distance > d0);
        v.resetZoom();
        QVERIFY(renderViewImage(v, limits::imageSize) == before);
    }

    void keyboardRotates() {
        Phase3DView v;
        v.setScene(pid_);
        const Camera3D start = v.camera();
        QTest::keyClick(&v, Qt::Key_Left);
        QVERIFY(v.camera().yawDeg != start.yawDeg);
        QTest::keyClick(&v, Qt::Key_Up);
        QVERIFY(v.camera().pitchDeg != start.pitchDeg);
        QTest::keyClick(&v, Qt::Key_P);
        QVERIFY(!v.camera().perspective);
        QVERIFY(!renderViewImage(v, limits::imageSize).isNull());
        QTest::keyClick(&v, Qt::Key_Home);
        QVERIFY(v.camera() == Camera3D::defaultView());
    }

    void pitchIsClamped() {
        Camera3D c;
        c.rotate(0, 500);
        QCOMPARE(c.pitchDeg, Camera3D::maxPitchDeg);
        c.rotate(0, -1000);
        QCOMPARE(c.pitchDeg, Camera3D::minPitchDeg);
        c.rotate(400, 0);
        QVERIFY(c.yawDeg > -180 && c.yawDeg <= 180);
        c.zoom(1e9);
        QCOMPARE(c.distance, Camera3D::minDistance);
    }

    void shiftClickLaunchesFromTheVZeroPlane() {
        Phase3DView v;
        v.setScene(pid_);
        v.resize(limits::imageSize);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QSignalSpy spy(&v, &View::launchRequested);
        // The cube is centred under the title, above the legend: the widget's centre sees the v = 0
        // plane near the cube's centre, well inside the box.
        const QPoint c(v.width() / 2 - 40, v.height() / 2);
        QTest::mouseClick(&v, Qt::LeftButton, Qt::ShiftModifier, c);
        QCOMPARE(spy.count(), 1);
        const State z = spy.at(0).at(0).value<State>();
        QCOMPARE(z[2], 0.0);
        QVERIFY(std::isfinite(z[0]) && std::isfinite(z[1]));
        // A plain click launches nothing.
        QTest::mouseClick(&v, Qt::LeftButton, Qt::NoModifier, c);
        QCOMPARE(spy.count(), 1);
    }

    void exportsPngSvgPdf_data() {
        QTest::addColumn<QString>("name");
        QTest::newRow("png") << "view.png";
        QTest::newRow("PNG upper case") << "VIEW.PNG";
        QTest::newRow("svg") << "view.svg";
        QTest::newRow("pdf") << "view.pdf";
        QTest::newRow("Pdf mixed case") << "view.Pdf";
    }
    void exportsPngSvgPdf() {
        QFETCH(QString, name);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        Phase3DView v;
        v.setScene(pid_);
        const QString path = dir.filePath(name);
        QString error;
        QVERIFY2(exportView(v, path, limits::exportSize, limits::exportDpi, &error), qPrintable(error));
        QVERIFY(QFileInfo(path).size() > 0);
        const QString suffix = QFileInfo(path).suffix().toLower();
        if (suffix == "png") {
            const QImage img(path);
            QCOMPARE(img.size(), limits::exportSize);
            QVERIFY(countColourFamily(img.convertToFormat(QImage::Format_RGB32),
                                      style::modeColor(Mode::Stick)) > 0);
        } else if (suffix == "svg") {
            QSvgRenderer r(path);
            QVERIFY(r.isValid());
            QCOMPARE(r.viewBox().size(), limits::exportSize);
        } else {
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QVERIFY(f.read(5).startsWith("%PDF-"));
            QVERIFY(f.size() > 1000);
        }
        // Nothing else left in the directory (no temporary files).
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
    }

    void exportFailsCleanly_data() {
        QTest::addColumn<QString>("relative");
        QTest::addColumn<bool>("missingDir");
        QTest::newRow("bad suffix") << "view.bmp" << false;
        QTest::newRow("no suffix") << "view" << false;
        QTest::newRow("unwritable png") << "no/such/dir/view.png" << true;
        QTest::newRow("unwritable svg") << "no/such/dir/view.svg" << true;
        QTest::newRow("unwritable pdf") << "no/such/dir/view.pdf" << true;
    }
    void exportFailsCleanly() {
        QFETCH(QString, relative);
        QFETCH(bool, missingDir);
        QTemporaryDir dir;
        Phase3DView v;
        v.setScene(pid_);
        const QString path = dir.filePath(relative);
        QString error;
        QVERIFY(!exportView(v, path, limits::exportSize, limits::exportDpi, &error));
        QVERIFY(!error.isEmpty());
        QVERIFY(!QFileInfo::exists(path));
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden).size(), 0);
        (void)missingDir;
    }

    void exportRejectsEmptySize() {
        QTemporaryDir dir;
        Phase3DView v;
        QString error;
        QVERIFY(!exportView(v, dir.filePath("a.png"), QSize(0, 10), 96, &error));
        QVERIFY(!error.isEmpty());
        QVERIFY(!QFileInfo::exists(dir.filePath("a.png")));
    }

    // The projection geometry without a painter: the box fills a wide viewport (its projected
    // corners reach the viewport's sides or top and bottom, not only its inscribed square), the
    // band lies in the box, and the S1 and S2 labels are placed apart.
    void geometryFillsTheViewportAndPlacesLabelsApart() {
        const auto g = phase3d::buildGeometry(*pid_);
        QVERIFY(g->hasS1 && g->hasS2 && g->hasEquilibrium);
        for (const auto& q : g->band)
            for (int k = 0; k < 3; ++k) QVERIFY(std::abs(q[k]) <= 1.0 + 1e-9);
        const QRectF wide(0, 0, 900, 300);
        const Projector pr = phase3d::fittedProjector(Camera3D::defaultView(), wide);
        double left = 1e9, right = -1e9, top = 1e9, bottom = -1e9;
        for (int k = 0; k < 8; ++k) {
            const QPointF q = pr.project(Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
            left = std::min(left, q.x());
            right = std::max(right, q.x());
            top = std::min(top, q.y());
            bottom = std::max(bottom, q.y());
        }
        // Inside the viewport (within a pixel) and filling it in one direction (to 3 %).
        QVERIFY(left >= wide.left() - 1 && right <= wide.right() + 1);
        QVERIFY(top >= wide.top() - 1 && bottom <= wide.bottom() + 1);
        const double fill = std::max((right - left) / wide.width(), (bottom - top) / wide.height());
        QVERIFY2(fill > 0.97, qPrintable(QStringLiteral("the box spans %1 of the viewport").arg(fill)));
        const QPointF s1 = pr.project(g->s1Centre), s2 = pr.project(g->s2Centre);
        const double apart = std::hypot(s1.x() - s2.x(), s1.y() - s2.y());
        QVERIFY2(apart > 0.15 * wide.height(), qPrintable(QStringLiteral("S1 and S2 %1 px apart").arg(apart)));
    }

    void paintTimeAndDecimation() {
        Phase3DView v;
        v.setScene(pid_);  // 20 s at h = 1e-3: ~20k samples
        Phase3DView::RenderStats s20;
        const double ms20 = bestRenderMs(v, 5, &s20);
        qInfo("paint %zu samples (drawn %zu) at %dx%d: %.2f ms (goal %.0f ms)", s20.samples, s20.drawn,
              limits::timingSize.width(), limits::timingSize.height(), ms20, limits::paintBudgetMs);
        QVERIFY(s20.samples >= 20000);

        // 45 s at h = 1e-3: 45k samples, under the display budget (nothing dropped by the scene),
        // above the view's decimation threshold.
        const ScenePtr big = makeScene(Control::PID, 45.0);
        v.setScene(big);
        Phase3DView::RenderStats s45;
        const double ms45 = bestRenderMs(v, 3, &s45);
        qInfo("paint %zu samples (drawn %zu) at %dx%d: %.2f ms", s45.samples, s45.drawn,
              limits::timingSize.width(), limits::timingSize.height(), ms45);
        QVERIFY(s45.samples > Phase3DView::decimationThreshold);
        QVERIFY2(s45.drawn < s45.samples / 2,
                 qPrintable(QStringLiteral("decimation should drop most sub-pixel steps: drew %1 of %2")
                                .arg(s45.drawn).arg(s45.samples)));
    }

    void launchedOrbitsAreDrawn() {
        const ScenePtr s = makeScene(Control::PID, 20.0, {State(0.02, -0.3, 0.0), State(-0.03, 0.1, 0.5)});
        Phase3DView v;
        v.setScene(s);
        const QImage withLaunched = renderViewImage(v, limits::imageSize);
        QVERIFY(countColourFamily(withLaunched, style::launchedAccent()) > 0);
        Phase3DView w;
        w.setScene(pid_);
        QVERIFY(renderViewImage(w, limits::imageSize) != withLaunched);
    }

private:
    ScenePtr pid_, pd_;
};

QTEST_MAIN(TestView3D)
#include "tst_view3d.moc"
