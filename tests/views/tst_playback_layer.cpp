// What a playback tick and a render cost the views, offscreen:
//  - moving the playhead repaints the canvas from its cached picture with the marker over it: the
//    plot's picture is not rendered again (PlotView::canvasRenders, Phase3DView::pictureRenders),
//    yet what the widget shows changes, and the marker sits where the main trajectory is at that
//    time (the pixel under its centre has its mode's colour);
//  - a view that was never shown renders the same image every time (no layout drift between
//    renders), and the same image as once shown at that size.
#include "tests/views/viewscenes.h"

#include "ui/output/export.h"
#include "ui/style/style.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"
#include "ui/views/frame/analysis_plot_view.h"
#include "ui/views/phase3d/phase3d_view.h"
#include "ui/views/plots/phase_plane_view.h"
#include "ui/views/frame/plot_view.h"

#include "core/playback.h"

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>

#include <QImage>
#include <QPainter>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

// Every threshold and tolerance of this suite.
struct Thresholds {
    static constexpr QSize viewSize{700, 500};
    static constexpr QSize renderSize{800, 600};
    // The marker's fill under its centre against its mode's colour: per channel, of 255 (the
    // fill is opaque; only the rounding of the centre to a pixel).
    static constexpr int markerColourChannel = 8;
};

bool near(QColor a, QColor b, int tolerance) {
    return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
           std::abs(a.blue() - b.blue()) <= tolerance;
}

// Two playback times on the main orbit in slips of opposite sign, far apart.
std::pair<double, double> twoSlipTimes(const Trajectory& t) {
    double a = -1, b = -1;
    for (std::size_t i = t.size() / 4; i < t.size(); ++i) {
        if (a < 0 && t.mode[i] == Mode::SlipPositive) a = t.t[i];
        if (a >= 0 && t.t[i] > a + 1.0 && t.mode[i] == Mode::SlipNegative) {
            b = t.t[i];
            break;
        }
    }
    return {a, b};
}

}  // namespace

class TestPlaybackLayer : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        pid_ = testscenes::pidScene();
        QVERIFY(pid_->main->size() > 1000);
    }

    void tickDoesNotRenderThePlotAgain_data() {
        QTest::addColumn<QString>("name");
        for (const char* name : {"phase-xv", "sticking-plane", "phase-yv", "time", "friction-law",
                                 "iteration-map"})
            QTest::newRow(name) << QString::fromLatin1(name);
    }

    void tickDoesNotRenderThePlotAgain() {
        QFETCH(QString, name);
        std::unique_ptr<View> v(createView(name));
        auto* plotView = qobject_cast<PlotView*>(v.get());
        QVERIFY(plotView);
        v->resize(Thresholds::viewSize);
        v->show();
        QVERIFY(QTest::qWaitForWindowExposed(v.get()));
        auto [ta, tb] = twoSlipTimes(*pid_->main);
        if (name == QLatin1String("iteration-map")) {
            // The map marks the current stick: two different sticks.
            std::vector<double> sticks;
            for (const Event& e : pid_->main->events)
                if (e.kind == EventKind::Stick && e.z[1] > 0) sticks.push_back(e.t);
            QVERIFY(sticks.size() >= 3);
            ta = sticks.front() + 0.01;
            tb = sticks[sticks.size() / 2] + 0.01;
        }
        QVERIFY2(ta >= 0 && tb > ta, "the orbit has slips of both signs a second apart");
        v->setPlayhead(ta);
        v->setScene(pid_);
        QCoreApplication::processEvents();
        QWidget* canvas = plotView->plot()->canvas();
        const int renders = plotView->canvasRenders();
        QVERIFY2(renders >= 1, "the scene was painted once");

        const QImage atA = canvas->grab().toImage();
        v->setPlayhead(tb);
        QCoreApplication::processEvents();
        const QImage atB = canvas->grab().toImage();
        for (int k = 0; k < 10; ++k) {
            v->setPlayhead(ta + (tb - ta) * k / 10.0);
            QCoreApplication::processEvents();
        }
        QCOMPARE(plotView->canvasRenders(), renders);  // expected: no render of the picture per tick
        QVERIFY2(atA != atB, "moving the playhead changes what the canvas shows");

        // Back at the first time: the first picture, pixel for pixel.
        v->setPlayhead(ta);
        QCoreApplication::processEvents();
        QVERIFY2(canvas->grab().toImage() == atA, "the same playhead shows the same canvas");
        QCOMPARE(plotView->canvasRenders(), renders);

        // A replot renders the picture again (the counter counts what it should).
        plotView->plot()->replot();
        QCoreApplication::processEvents();
        QCOMPARE(plotView->canvasRenders(), renders + 1);
        QVERIFY2(canvas->grab().toImage() == atA, "a full render shows what the tick showed");
    }

    // The marker of a phase plane is drawn where the main trajectory is at the playhead.
    void markerAtTheOrbitState_data() {
        QTest::addColumn<QString>("name");
        for (const char* name : {"phase-xv", "sticking-plane", "phase-yv"})
            QTest::newRow(name) << QString::fromLatin1(name);
    }

    void markerAtTheOrbitState() {
        QFETCH(QString, name);
        std::unique_ptr<View> v(createView(name));
        auto* plane = qobject_cast<PhasePlaneView*>(v.get());
        QVERIFY(plane);
        v->resize(Thresholds::viewSize);
        v->show();
        QVERIFY(QTest::qWaitForWindowExposed(v.get()));
        v->setScene(pid_);
        QCoreApplication::processEvents();
        const auto [ta, tb] = twoSlipTimes(*pid_->main);
        QwtPlot* plot = plane->plot();
        QWidget* canvas = plot->canvas();
        for (double t : {ta, tb}) {
            v->setPlayhead(t);
            QCoreApplication::processEvents();
            const std::optional<PlaybackSample> s = sampleAt(*pid_->main, t);
            QVERIFY(s);
            const int h = stateIndex(plane->horizontal()), w = stateIndex(plane->vertical());
            const QPoint centre(qRound(plot->transform(QwtAxis::XBottom, s->z[h])),
                                qRound(plot->transform(QwtAxis::YLeft, s->z[w])));
            const QImage shown = canvas->grab().toImage();
            QVERIFY(shown.rect().contains(centre));
            const QColor got = shown.pixelColor(centre), want = style::modeColor(s->mode);
            QVERIFY2(near(got, want, Thresholds::markerColourChannel),
                     qPrintable(QStringLiteral("t = %1 s: the marker's fill (%2) at the orbit's state "
                                               "(%3, %4) px, expected %5")
                                    .arg(t)
                                    .arg(got.name())
                                    .arg(centre.x())
                                    .arg(centre.y())
                                    .arg(want.name())));
        }
    }

    void tickDoesNotRenderThe3DPictureAgain() {
        Phase3DView v;
        v.resize(Thresholds::viewSize);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        const auto [ta, tb] = twoSlipTimes(*pid_->main);
        v.setPlayhead(ta);
        v.setScene(pid_);
        QCoreApplication::processEvents();
        const int renders = v.pictureRenders();
        QVERIFY2(renders >= 1, "the scene was painted");
        const QImage atA = v.grab().toImage();
        v.setPlayhead(tb);
        QCoreApplication::processEvents();
        const QImage atB = v.grab().toImage();
        QCOMPARE(v.pictureRenders(), renders);
        QVERIFY2(atA != atB, "moving the playhead moves the marker");
        // The widget shows what the one paint entry draws (marker included).
        QImage painted(v.size(), QImage::Format_ARGB32_Premultiplied);
        painted.fill(Qt::transparent);
        {
            QPainter p(&painted);
            v.paint(&p, QRectF(v.rect()), v.logicalDpiY());
        }
        QVERIFY2(atB.convertToFormat(QImage::Format_RGB32) == painted.convertToFormat(QImage::Format_RGB32),
                 "the cached picture with the marker over it is what paint() draws");
        Camera3D turned = Camera3D::defaultView();
        turned.rotate(10, 0);
        v.setCamera(turned);
        QCoreApplication::processEvents();
        QCOMPARE(v.pictureRenders(), renders + 1);  // a new camera: a new picture
    }

    // A view never shown renders the same picture every time (its axes do not drift between
    // renders), at a playhead too (as the animation export renders its frames), and the same as
    // it renders once shown at that size.
    void neverShownRendersTheSame_data() {
        QTest::addColumn<QString>("name");
        for (const QString& name : viewNames()) QTest::newRow(qPrintable(name)) << name;
    }

    void neverShownRendersTheSame() {
        QFETCH(QString, name);
        std::unique_ptr<View> v(createView(name));
        v->setScene(pid_);
        const QSize size = Thresholds::renderSize;
        const QImage first = renderViewImage(*v, size);
        for (int k = 0; k < 3; ++k)
            QVERIFY2(renderViewImage(*v, size) == first,
                     qPrintable(QStringLiteral("render %1 of a view never shown differs from the first").arg(k + 2)));
        const double t = pid_->main->t[pid_->main->size() / 2];
        v->setPlayhead(t);
        const QImage atT = renderViewImage(*v, size);
        v->setPlayhead(std::nan(""));
        QVERIFY2(renderViewImage(*v, size) == first, "a playhead moved and taken away leaves the picture as it was");
        v->setPlayhead(t);
        QVERIFY2(renderViewImage(*v, size) == atT, "the same playhead renders the same frame");

        // Shown at the size it was rendered at, its layout is the one the hidden view took. (The
        // sweep and atlas views, run by their controller, start their analysis when shown: they
        // then show its progress.)
        if (qobject_cast<AnalysisPlotView*>(v.get())) return;
        v->resize(size);
        v->show();
        QVERIFY(QTest::qWaitForWindowExposed(v.get()));
        v->setPlayhead(std::nan(""));
        QVERIFY2(renderViewImage(*v, size) == first, "shown and laid out, the view renders what it rendered unshown");
    }

private:
    ScenePtr pid_;
};

QTEST_MAIN(TestPlaybackLayer)
#include "tst_playback_layer.moc"
