// The animation (issue 8): the playback clock, the marker the playhead moves in every view, the
// mechanism view's arrows, the loop view's values, and the export of animations as GIF (decoded
// here with giflib) and PNG frames, in process and through stickslip-explorer (bad values: one line
// on stderr, exit status 2, nothing written). The executable's path is the first argument.
#include "animation_tolerances.h"
#include "../views/viewscenes.h"

#include "ui/output/export.h"
#include "ui/output/animation.h"
#include "ui/model/explorer_model.h"
#include "ui/window/main_window.h"
#include "ui/model/playback_clock.h"
#include "ui/window/playback_bar.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"
#include "ui/views/painted/loop_view.h"
#include "ui/views/painted/mechanism_view.h"
#include "ui/views/frame/plot_view.h"

#include "core/playback.h"

#include <gif_lib.h>

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <memory>
#include <vector>

using namespace stickslip;
using namespace stickslip::ui;
namespace tol = stickslip::test::animation;

namespace {

QString explorerPath;

struct Run {
    int exitCode = -1;
    QByteArray out, err;
};

Run run(const QStringList& args) {
    QProcess p;
    p.start(explorerPath, args);
    Run r;
    if (!p.waitForStarted(10000)) return r;
    if (!p.waitForFinished(300000)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

// The frames of a GIF, each composed over the previous one as a viewer shows them (disposal
// "do not dispose"), as RGB images; plus whether any frame carried its own colour map.
struct DecodedGif {
    bool ok = false;
    QSize size;
    std::vector<QImage> frames;
    std::vector<int> delays;  // centiseconds
    int globalColours = 0;
    bool localColourMaps = false;
    bool loops = false;
};

DecodedGif decodeGif(const QString& fileName) {
    DecodedGif d;
    int err = 0;
    GifFileType* gif = DGifOpenFileName(QFile::encodeName(fileName).constData(), &err);
    if (!gif) return d;
    if (DGifSlurp(gif) != GIF_OK || !gif->SColorMap) {
        DGifCloseFile(gif, &err);
        return d;
    }
    d.size = QSize(gif->SWidth, gif->SHeight);
    d.globalColours = gif->SColorMap->ColorCount;
    QImage canvas(d.size, QImage::Format_RGB32);
    canvas.fill(Qt::black);
    for (int i = 0; i < gif->ImageCount; ++i) {
        const SavedImage& im = gif->SavedImages[i];
        if (im.ImageDesc.ColorMap) d.localColourMaps = true;
        const ColorMapObject* map = im.ImageDesc.ColorMap ? im.ImageDesc.ColorMap : gif->SColorMap;
        for (int y = 0; y < im.ImageDesc.Height; ++y)
            for (int x = 0; x < im.ImageDesc.Width; ++x) {
                const GifColorType c = map->Colors[im.RasterBits[y * im.ImageDesc.Width + x]];
                canvas.setPixel(im.ImageDesc.Left + x, im.ImageDesc.Top + y, qRgb(c.Red, c.Green, c.Blue));
            }
        GraphicsControlBlock gcb;
        d.delays.push_back(DGifSavedExtensionToGCB(gif, i, &gcb) == GIF_OK ? gcb.DelayTime : -1);
        for (int e = 0; e < im.ExtensionBlockCount; ++e)
            if (im.ExtensionBlocks[e].Function == APPLICATION_EXT_FUNC_CODE &&
                std::memcmp(im.ExtensionBlocks[e].Bytes, "NETSCAPE2.0", 11) == 0)
                d.loops = true;
        d.frames.push_back(canvas.copy());
    }
    for (int e = 0; e < gif->ExtensionBlockCount; ++e)
        if (gif->ExtensionBlocks[e].Function == APPLICATION_EXT_FUNC_CODE) d.loops = true;
    DGifCloseFile(gif, &err);
    d.ok = true;
    return d;
}

// The bounding box of the pixels where two images of one size differ (empty when equal).
QRect differingRegion(const QImage& a, const QImage& b) {
    QRect r;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if (a.pixel(x, y) != b.pixel(x, y)) r = r.united(QRect(x, y, 1, 1));
    return r;
}

// Times of the main run in its stuck and its slipping samples.
std::vector<double> stuckTimes(const Trajectory& t, bool stuck, std::size_t count) {
    std::vector<double> out;
    const std::size_t step = std::max<std::size_t>(1, t.size() / (count * 8));
    for (std::size_t i = 0; i + 1 < t.size() && out.size() < count; i += step)
        if ((t.mode[i] == Mode::Stick) == stuck && t.mode[i + 1] == t.mode[i]) out.push_back(t.t[i]);
    return out;
}

}  // namespace

class TstAnimation : public QObject {
    Q_OBJECT

    ScenePtr pid_;

private slots:
    void initTestCase() {
        pid_ = testscenes::pidScene();
        QVERIFY2(pid_ && pid_->main->size() > 100, "the PID scene of Table 4 (b = 2) has a trajectory");
        QVERIFY2(!stuckTimes(*pid_->main, true, 5).empty() && !stuckTimes(*pid_->main, false, 5).empty(),
                 "the limit cycle both sticks and slips");
    }

    // ---- core/playback.h --------------------------------------------------------------------
    void sampleAtInterpolatesAndClamps() {
        const Trajectory& t = *pid_->main;
        const std::size_t i = t.size() / 3;
        const auto s = sampleAt(t, t.t[i]);
        QVERIFY(s);
        QVERIFY2(std::abs(s->z[1] - t.x[i]) < tol::sampleValue, "at a sample time, the sample's x");
        QVERIFY2(std::abs(s->u - t.u[i]) < tol::sampleValue, "at a sample time, the sample's u");
        QCOMPARE(s->mode, t.mode[i]);
        const double mid = 0.5 * (t.t[i] + t.t[i + 1]);
        const auto m = sampleAt(t, mid);
        QVERIFY2(std::abs(m->z[2] - 0.5 * (t.v[i] + t.v[i + 1])) < tol::sampleValue, "half-way: the mean v");
        QCOMPARE(sampleAt(t, -5.0)->t, t.t.front());
        QCOMPARE(sampleAt(t, 1e9)->t, t.t.back());
        QVERIFY(!sampleAt(Trajectory{}, 0.0));
    }

    void loopSignalsFollowEquationOne() {
        const Parameters& p = pid_->parameters;
        const auto s = sampleAt(*pid_->main, 3.3);
        const LoopSignals l = loopSignals(p, *s);
        QCOMPARE(l.error, -s->z[1]);
        QCOMPARE(l.integral, -s->z[0]);
        // eq. (1): u = K_p e + K_i ∫e + K_d ė, the recorded control force.
        QVERIFY2(std::abs(l.proportional + l.integralTerm + l.derivative - l.u) < 1e-6 * (1 + std::abs(l.u)),
                 "the three terms add up to the recorded u");
        QCOMPARE(l.net, l.u - l.friction);
    }

    // ---- the clock --------------------------------------------------------------------------
    void clockSpeedIsClampedAndRealTimeByDefault() {
        PlaybackClock c;
        QCOMPARE(c.speed(), 1.0);
        QCOMPARE(c.setSpeed(0.01), PlaybackClock::minSpeed);
        QCOMPARE(c.setSpeed(50.0), PlaybackClock::maxSpeed);
        QCOMPARE(c.setSpeed(std::nan("")), PlaybackClock::maxSpeed);
        QCOMPARE(c.setSpeed(2.5), 2.5);
    }

    void clockAdvancesBySpeedTimesWallTime() {
        PlaybackClock c;
        c.setSpan(0.0, 20.0);
        QSignalSpy times(&c, &PlaybackClock::timeChanged);
        c.advance(1.0);
        QCOMPARE(c.time(), 0.0);  // paused: nothing moves
        c.play();
        QVERIFY(c.playing());
        c.setSpeed(2.0);
        c.advance(0.5);
        QVERIFY2(std::abs(c.time() - 1.0) < tol::clockSeconds, "2x for 0.5 s of wall time is 1 s of the run");
        c.setSpeed(0.1);
        c.advance(2.0);
        QVERIFY2(std::abs(c.time() - 1.2) < tol::clockSeconds, "0.1x for 2 s is 0.2 s more");
        QCOMPARE(times.count(), 2);
        c.advance(1000.0);
        QCOMPARE(c.time(), 20.0);
        QVERIFY2(!c.playing(), "reaching the end pauses");
        c.play();
        QCOMPARE(c.time(), 0.0);  // play from the end starts over
    }

    void clockStepsOneFrameAtTheSpeed() {
        PlaybackClock c;
        c.setSpan(0.0, 10.0);
        c.setTime(5.0);
        c.play();
        c.setSpeed(3.0);
        c.stepForward();
        QVERIFY2(!c.playing(), "a step pauses");
        QVERIFY2(std::abs(c.time() - (5.0 + 3.0 / PlaybackClock::framesPerSecond)) < tol::clockSeconds,
                 "one step is speed / framesPerSecond");
        c.stepBackward();
        c.stepBackward();
        QVERIFY2(std::abs(c.time() - (5.0 - 3.0 / PlaybackClock::framesPerSecond)) < tol::clockSeconds,
                 "two steps back");
        QVERIFY(c.setTime(-3.0));
        QCOMPARE(c.time(), 0.0);
        QVERIFY(!c.setTime(std::nan("")));
        c.setSpan(0.0, 4.0);
        c.setTime(3.0);
        c.setSpan(0.0, 2.0);
        QCOMPARE(c.time(), 2.0);  // a shorter run clamps the time into it
    }

    void clockRunsOnItsTimer() {
        PlaybackClock c;
        c.setSpan(0.0, 100.0);
        c.play();
        QTRY_VERIFY_WITH_TIMEOUT(c.time() > 0.05, 5000);
        c.pause();
        const double t = c.time();
        QTest::qWait(100);
        QCOMPARE(c.time(), t);
    }

    // ---- the marker in every view -----------------------------------------------------------
    void playheadMovesTheMarkerInEveryView_data() {
        QTest::addColumn<QString>("name");
        for (const QString& n : viewNames())
            // The sweep and the atlas draw parameter planes, not a motion in time: no playhead.
            if (n != QLatin1String("sweep") && n != QLatin1String("atlas")) QTest::newRow(qPrintable(n)) << n;
    }
    void playheadMovesTheMarkerInEveryView() {
        QFETCH(QString, name);
        std::unique_ptr<View> v(createView(name));
        QVERIFY(v);
        const QSize size(800, 600);
        v->resize(size);
        v->setScene(pid_);
        const std::vector<double> slip = stuckTimes(*pid_->main, false, 40);
        // Two times in different slips, far apart on the orbit; for the map two different sticks.
        const double t1 = slip[slip.size() / 4], t2 = slip[3 * slip.size() / 4];
        double a = t1, b = t2;
        if (name == QLatin1String("iteration-map")) {
            // The current stick must change between the two times: take the first and the last stick.
            std::vector<double> sticks;
            for (const Event& e : pid_->main->events)
                if (e.kind == EventKind::Stick && e.z[1] > 0) sticks.push_back(e.t);
            QVERIFY2(sticks.size() >= 3, "the limit cycle sticks in S1 several times");
            a = sticks.front() + 0.01;
            b = sticks[sticks.size() / 2] + 0.01;
            QVERIFY(currentStick(*pid_->main, a)->x != currentStick(*pid_->main, b)->x);
        }
        // Never shown: a view renders the same frame for the same time without being laid out on
        // screen first (tests/views/tst_playback_layer: no drift between renders).
        v->setPlayhead(a);
        const QImage imageA = renderViewImage(*v, size);
        const QImage again = renderViewImage(*v, size);
        v->setPlayhead(b);
        const QImage imageB = renderViewImage(*v, size);
        QVERIFY2(imageA == again, "the same playhead draws the same picture");
        QVERIFY2(imageA != imageB, qPrintable(QStringLiteral("%1: moving the playhead moves the marker").arg(name)));
        v->setPlayhead(a);
        QVERIFY2(renderViewImage(*v, size) == imageA, "back to the first time: the first picture");
    }

    // ---- the mechanism ----------------------------------------------------------------------
    void mechanismArrowsScaleWithForces() {
        MechanismView v;
        v.setScene(pid_);
        const QRectF target(0, 0, 1000, 600);
        double newtonPx = -1;
        std::vector<double> times = stuckTimes(*pid_->main, true, 30);
        for (double t : stuckTimes(*pid_->main, false, 30)) times.push_back(t);
        int stuckSeen = 0;
        for (double t : times) {
            v.setPlayhead(t);
            const MechanismView::Figure f = v.figure(target, 96);
            QVERIFY(f.valid);
            if (newtonPx < 0) newtonPx = f.newtonPx;
            QCOMPARE(f.newtonPx, newtonPx);  // one force scale over the whole run
            const PlaybackSample s = *sampleAt(*pid_->main, t);
            QVERIFY2(std::abs(f.controlArrow.dx() - s.u * f.newtonPx) < tol::arrowPx,
                     qPrintable(QStringLiteral("t = %1: the u arrow is u × scale").arg(t)));
            QVERIFY2(std::abs(f.frictionArrow.dx() + s.friction * f.newtonPx) < tol::arrowPx,
                     qPrintable(QStringLiteral("t = %1: the friction arrow is -F_d × scale").arg(t)));
            QCOMPARE(f.stuck, s.mode == Mode::Stick);
            QVERIFY2(std::abs(f.block.center().x() - (f.targetX + s.z[1] * f.metrePx)) < tol::arrowPx,
                     "the block is displaced by x to scale");
            QVERIFY2(target.contains(f.controlArrow.p2()) && target.contains(f.frictionArrow.p2()),
                     "the arrows stay in the picture");
            if (f.stuck) {
                ++stuckSeen;
                QVERIFY2(std::abs(f.frictionArrow.dx()) <= f.staticLimitPx + tol::arrowPx,
                         qPrintable(QStringLiteral("t = %1: stuck, the friction arrow (%2 px) stays within F_s (%3 px)")
                                        .arg(t)
                                        .arg(std::abs(f.frictionArrow.dx()))
                                        .arg(f.staticLimitPx)));
            }
        }
        QVERIFY2(stuckSeen > 10, "the run was sampled while stuck");
        QCOMPARE(v.figure(target, 96).staticLimitPx, pid_->parameters.Fs * newtonPx);
    }

    // The static limits ±F_s are forces: marked on a force gauge below the ruler, fixed in the
    // picture (not moving with the block), at F_s from the gauge's zero to the arrows' scale; the
    // gauge's bars are the arrows from that zero, and while stuck the friction's stays inside.
    void mechanismStaticLimitsOnAForceGauge() {
        MechanismView v;
        v.setScene(pid_);
        const QRectF target(0, 0, 1000, 600);
        const Trajectory& t = *pid_->main;
        // Two moments with the block on either side of the target.
        std::size_t far = 0;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t.x[i] * t.x.front() < t.x[far] * t.x.front()) far = i;
        v.setPlayhead(t.t.front());
        const MechanismView::Figure a = v.figure(target, 96);
        v.setPlayhead(t.t[far]);
        const MechanismView::Figure b = v.figure(target, 96);
        QVERIFY(a.valid && b.valid);
        QVERIFY2(std::abs(a.block.center().x() - b.block.center().x()) > 20, "the block moved");
        QVERIFY2(!a.gauge.isEmpty(), "a view of 1000 x 600 has the force gauge");
        double rulerBottom = 0;
        for (int i = 0; i < b.labels.size(); ++i)
            if (b.labelNames[i].startsWith(QLatin1String("ruler ")) || b.labelNames[i] == QLatin1String("unit"))
                rulerBottom = std::max(rulerBottom, b.labels[i].bottom());
        for (const char* name : {"-Fs", "+Fs"}) {
            const QRectF ra = a.labels[a.labelNames.indexOf(QLatin1String(name))];
            const QRectF rb = b.labels[b.labelNames.indexOf(QLatin1String(name))];
            QCOMPARE(ra, rb);  // they do not move with the block
            QVERIFY2(rb.top() > rulerBottom, qPrintable(QStringLiteral("%1 on the ruler of positions").arg(QLatin1String(name))));
            QVERIFY2(b.gauge.contains(rb), name);
            const double side = QLatin1String(name) == QLatin1String("-Fs") ? -1.0 : 1.0;
            QVERIFY2(std::abs(rb.center().x() - (b.gaugeZeroX + side * b.staticLimitPx)) < 1.0,
                     qPrintable(QStringLiteral("%1 at F_s on the force scale").arg(QLatin1String(name))));
        }
        QVERIFY(b.gauge.top() > b.surfaceY);
        QCOMPARE(b.gaugeZeroX, a.gaugeZeroX);
        QVERIFY(b.labelNames.contains(QStringLiteral("gauge unit")));
        for (const MechanismView::Figure* f : {&a, &b}) {
            QVERIFY(std::abs(f->gaugeControl.dx() - f->controlArrow.dx()) < tol::arrowPx);
            QVERIFY(std::abs(f->gaugeFriction.dx() - f->frictionArrow.dx()) < tol::arrowPx);
            QCOMPARE(f->gaugeControl.x1(), f->gaugeZeroX);
            if (f->stuck) QVERIFY(std::abs(f->gaugeFriction.dx()) <= f->staticLimitPx + tol::arrowPx);
        }
        // Too small for the gauge: the block keeps its room, no limit labels left on the ruler.
        const MechanismView::Figure small = v.figure(QRectF(0, 0, 320, 200), 96);
        if (small.valid && small.gauge.isEmpty()) QVERIFY(!small.labelNames.contains(QStringLiteral("-Fs")));
    }

    void mechanismArrowsGrowWithTheForce() {
        // Stuck, the integral winds up: |u| grows and so do both arrows (F_d = u while stuck).
        const Trajectory& t = *pid_->main;
        std::size_t i = 0;
        while (i < t.size() && t.mode[i] != Mode::Stick) ++i;
        std::size_t j = i;
        while (j + 1 < t.size() && t.mode[j + 1] == Mode::Stick) ++j;
        QVERIFY2(j > i + 10, "a stick of several samples");
        MechanismView v;
        v.setScene(pid_);
        v.setPlayhead(t.t[i]);
        const auto early = v.figure(QRectF(0, 0, 1000, 600), 96);
        v.setPlayhead(t.t[j]);
        const auto late = v.figure(QRectF(0, 0, 1000, 600), 96);
        QVERIFY2(std::abs(t.u[j]) > std::abs(t.u[i]), "the integral term winds up while stuck");
        QVERIFY(std::abs(late.controlArrow.dx()) > std::abs(early.controlArrow.dx()));
        QVERIFY(std::abs(late.frictionArrow.dx()) > std::abs(early.frictionArrow.dx()));
        QCOMPARE(early.block.center().x(), late.block.center().x());  // stuck: the block does not move
    }

    // ---- the loop ---------------------------------------------------------------------------
    void loopShowsTheScenesValuesAtT() {
        LoopView v;
        v.setScene(pid_);
        for (double t : {0.0, 2.7, 7.31, 15.0}) {
            v.setPlayhead(t);
            const LoopSignals l = loopSignals(pid_->parameters, *sampleAt(*pid_->main, t));
            const QMap<QString, QString> labels = v.signalLabels();
            auto expect = [&](const char* key, double value) {
                const QString shown = labels.value(QLatin1String(key));
                QVERIFY2(shown.contains(QStringLiteral("= %1 ").arg(PlotView::num(value))),
                         qPrintable(QStringLiteral("t = %1: %2 shows %3, got \"%4\"")
                                        .arg(t)
                                        .arg(QLatin1String(key), PlotView::num(value), shown)));
            };
            expect("e", l.error);
            expect("integral", l.integral);
            expect("u", l.u);
            expect("Fd", l.friction);
            expect("v", l.v);
            expect("x", l.x);
            expect("proportional", l.proportional);
            expect("integralTerm", l.integralTerm);
            expect("derivative", l.derivative);
        }
        v.setPlayhead(2.7);
        const QImage a = renderViewImage(v, QSize(1000, 450));
        v.setPlayhead(7.31);
        QVERIFY2(a != renderViewImage(v, QSize(1000, 450)), "other values, another picture");
    }

    // ---- export -----------------------------------------------------------------------------
    void gifHasTheFramesAskedForAndTheyDiffer() {
        QTemporaryDir dir;
        std::unique_ptr<View> mech(createView(QStringLiteral("mechanism")));
        std::unique_ptr<View> xv(createView(QStringLiteral("phase-xv")));
        for (View* v : {mech.get(), xv.get()}) {
            v->resize(480, 360);
            v->setScene(pid_);
        }
        AnimationSettings s;
        s.fps = 10;
        s.duration = 1.5;
        s.speed = 2.0;
        s.start = 1.0;
        s.size = QSize(960, 360);
        const QString file = dir.filePath(QStringLiteral("cycle.gif"));
        QString error;
        QVERIFY2(exportAnimation({mech.get(), xv.get()}, *pid_, s, file, &error), qPrintable(error));
        const DecodedGif g = decodeGif(file);
        QVERIFY2(g.ok, "giflib decodes the file");
        QCOMPARE(g.size, s.size);
        QCOMPARE(int(g.frames.size()), 15);  // 1.5 s at 10 fps
        QCOMPARE(g.globalColours, 256);
        QVERIFY2(!g.localColourMaps, "one shared palette: no frame has its own colours");
        QVERIFY2(g.loops, "the animation loops");
        int total = 0;
        for (int d : g.delays) total += d;
        QCOMPARE(total, 150);  // centiseconds: the frames last 1.5 s in all
        for (std::size_t k = 1; k < g.frames.size(); ++k)
            QVERIFY2(g.frames[k] != g.frames[k - 1], qPrintable(QStringLiteral("frame %1 differs from frame %2").arg(k + 1).arg(k)));
        // Where they differ: the block of the mechanism (left half) moved, and the phase plane's
        // marker (right half) moved.
        const QRect diff = differingRegion(g.frames.front(), g.frames.back());
        mech->setPlayhead(1.0);
        const QRectF blockFirst = static_cast<MechanismView*>(mech.get())->figure(QRectF(0, 0, 480, 360), 96).block;
        mech->setPlayhead(1.0 + 14 * 0.2);
        const QRectF blockLast = static_cast<MechanismView*>(mech.get())->figure(QRectF(0, 0, 480, 360), 96).block;
        QVERIFY2(blockFirst != blockLast, "the block moved between the first and the last frame");
        QVERIFY2(diff.intersects(blockFirst.toAlignedRect()) && diff.intersects(blockLast.toAlignedRect()),
                 "the frames differ where the block was and where it went");
        const QRect right(480, 0, 480, 360);
        QVERIFY2(!differingRegion(g.frames.front().copy(right), g.frames.back().copy(right)).isEmpty(),
                 "the phase plane's marker moved");
        // The line colours are exact palette colours in every frame: the same pixel of an orbit
        // keeps its colour (no flicker) where nothing moved.
        for (std::size_t k = 1; k < g.frames.size(); ++k) {
            const QRect moved = differingRegion(g.frames[k - 1].copy(right), g.frames[k].copy(right));
            QVERIFY2(moved.width() < 120 && moved.height() < 120,
                     qPrintable(QStringLiteral("frames %1 and %2: the phase plane changes only about its marker, "
                                               "not its axes (changed: %3 x %4 px)")
                                    .arg(k).arg(k + 1).arg(moved.width()).arg(moved.height())));
        }
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
                 QStringList{QStringLiteral("cycle.gif")});  // nothing else left behind
    }

    void pngSequenceIsNumberedFrames() {
        QTemporaryDir dir;
        std::unique_ptr<View> v(createView(QStringLiteral("loop")));
        v->setScene(pid_);
        AnimationSettings s;
        s.fps = 4;
        s.duration = 2.0;
        s.size = QSize(500, 260);
        const QString folder = dir.filePath(QStringLiteral("frames"));
        QString error;
        QVERIFY2(exportAnimation({v.get()}, *pid_, s, folder, &error), qPrintable(error));
        const QStringList files = QDir(folder).entryList(QDir::Files, QDir::Name);
        QCOMPARE(files.size(), 8);
        QCOMPARE(files.front(), QStringLiteral("frame-0001.png"));
        QCOMPARE(files.back(), QStringLiteral("frame-0008.png"));
        const QImage first(QDir(folder).filePath(files.front())), last(QDir(folder).filePath(files.back()));
        QCOMPARE(first.size(), s.size);
        QVERIFY(first != last);
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
                 QStringList{QStringLiteral("frames")});
        // An existing empty folder is used; a folder with files in it is refused.
        const QString empty = dir.filePath(QStringLiteral("empty"));
        QVERIFY(QDir().mkdir(empty));
        QVERIFY2(exportAnimation({v.get()}, *pid_, s, empty, &error), qPrintable(error));
        QCOMPARE(QDir(empty).entryList(QDir::Files).size(), 8);
        QVERIFY(!exportAnimation({v.get()}, *pid_, s, folder, &error));
        QVERIFY2(error.contains(QLatin1String("not empty")), qPrintable(error));
    }

    void cancelLeavesNothingBehind_data() {
        QTest::addColumn<QString>("name");
        QTest::newRow("gif") << QStringLiteral("c.gif");
        QTest::newRow("frames") << QStringLiteral("frames");
    }
    void cancelLeavesNothingBehind() {
        QFETCH(QString, name);
        QTemporaryDir dir;
        std::unique_ptr<View> v(createView(QStringLiteral("mechanism")));
        v->setScene(pid_);
        AnimationSettings s;
        s.duration = 2.0;
        s.size = QSize(320, 200);
        QString error;
        bool cancelled = false;
        int calls = 0;
        const bool ok = exportAnimation({v.get()}, *pid_, s, dir.filePath(name), &error,
                                        [&calls](int done, int) { return ++calls, done < 3; }, &cancelled);
        QVERIFY(!ok);
        QVERIFY(cancelled);
        QCOMPARE(calls, 3);
        QVERIFY2(QDir(dir.path()).isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
                 "a cancelled export leaves nothing behind");
        QVERIFY2(!v->hasPlayhead(), "the view's playhead is put back");
    }

    // ---- the window -------------------------------------------------------------------------
    void windowClockMovesEveryShownView() {
        ExplorerModel model;
        model.computeNow();
        MainWindow w(&model);
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.playbackBar());
        QVERIFY(w.action(QStringLiteral("action_exportAnimation")));
        QVERIFY(w.view(QStringLiteral("mechanism")) && w.view(QStringLiteral("loop")));
        PlaybackClock* clock = model.playback();
        QCOMPARE(clock->end(), model.scene()->main->t.back());
        clock->setTime(4.25);
        for (const QString& n : {QStringLiteral("phase-xv"), QStringLiteral("iteration-map")})
            if (w.isViewShown(n)) QCOMPARE(w.view(n)->playhead(), 4.25);
        w.playbackBar()->playAction()->trigger();
        QVERIFY(clock->playing());
        w.playbackBar()->stepForwardAction()->trigger();
        QVERIFY(!clock->playing());
        const int speed = w.playbackBar()->speedBox()->findData(5.0);
        w.playbackBar()->speedBox()->setCurrentIndex(speed);
        QCOMPARE(clock->speed(), 5.0);

        QTemporaryDir dir;
        AnimationSettings s;
        s.fps = 5;
        s.duration = 1.0;
        s.size = QSize(640, 240);
        QString error;
        QVERIFY2(w.exportAnimationTo(QStringLiteral("mechanism+phase-xv"), dir.filePath(QStringLiteral("w.gif")), s,
                                     &error),
                 qPrintable(error));
        QCOMPARE(int(decodeGif(dir.filePath(QStringLiteral("w.gif"))).frames.size()), 5);
        QVERIFY(!w.exportAnimationTo(QStringLiteral("mechanism+nonsense"), dir.filePath(QStringLiteral("x.gif")), s,
                                     &error));
        QVERIFY2(error.contains(QLatin1String("nonsense")), qPrintable(error));
    }

    // ---- the command line -------------------------------------------------------------------
    void commandLineWritesAGif() {
        if (explorerPath.isEmpty()) QSKIP("no stickslip-explorer path given");
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("slide.gif"));
        const Run r = run({QStringLiteral("--export-animation"), file, QStringLiteral("--view"),
                           QStringLiteral("mechanism+phase-xv"), QStringLiteral("--fps"), QStringLiteral("8"),
                           QStringLiteral("--speed"), QStringLiteral("2"), QStringLiteral("--duration"),
                           QStringLiteral("1"), QStringLiteral("--size"), QStringLiteral("640x300"),
                           QStringLiteral("--preset"), QStringLiteral("table4-b2")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const DecodedGif g = decodeGif(file);
        QVERIFY(g.ok);
        QCOMPARE(int(g.frames.size()), 8);
        QCOMPARE(g.size, QSize(640, 300));
        const Run frames = run({QStringLiteral("--export-animation"), dir.filePath(QStringLiteral("seq")),
                                QStringLiteral("--view"), QStringLiteral("time"), QStringLiteral("--fps"),
                                QStringLiteral("3"), QStringLiteral("--duration"), QStringLiteral("1")});
        QVERIFY2(frames.exitCode == 0, frames.err.constData());
        QCOMPARE(QDir(dir.filePath(QStringLiteral("seq"))).entryList(QDir::Files).size(), 3);
    }

    void commandLineRefusesBadValues_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("says");
        const QString gif = QStringLiteral("@/a.gif");
        const QStringList view{QStringLiteral("--view"), QStringLiteral("mechanism")};
        auto row = [&](const char* name, QStringList a, const char* says) {
            QTest::newRow(name) << a << QString::fromLatin1(says);
        };
        row("fps zero", QStringList{QStringLiteral("--export-animation"), gif} + view + QStringList{"--fps", "0"}, "--fps");
        row("fps negative", QStringList{"--export-animation", gif} + view + QStringList{"--fps", "-4"}, "--fps");
        row("fps not a number", QStringList{"--export-animation", gif} + view + QStringList{"--fps", "ten"}, "--fps");
        row("fps too high", QStringList{"--export-animation", gif} + view + QStringList{"--fps", "500"}, "--fps");
        row("speed too high", QStringList{"--export-animation", gif} + view + QStringList{"--speed", "20"}, "--speed");
        row("speed zero", QStringList{"--export-animation", gif} + view + QStringList{"--speed", "0"}, "--speed");
        row("duration zero", QStringList{"--export-animation", gif} + view + QStringList{"--duration", "0"}, "--duration");
        row("duration nan", QStringList{"--export-animation", gif} + view + QStringList{"--duration", "nan"}, "--duration");
        row("unknown view", QStringList{"--export-animation", gif, "--view", "mechanism+nothing"}, "nothing");
        row("no view", QStringList{"--export-animation", gif}, "--view");
        row("missing folder", QStringList{"--export-animation", "@/no/such/dir/a.gif"} + view, "does not exist");
        row("parent is a file", QStringList{"--export-animation", "@/file.txt/a.gif"} + view, "does not exist");
        row("other suffix", QStringList{"--export-animation", "@/a.mp4"} + view, ".gif");
        row("folder not empty", QStringList{"--export-animation", "@/full"} + view, "not empty");
        row("fps without animation", QStringList{"--export", "@/a.png", "--view", "time", "--fps", "5"},
            "--export-animation");
    }
    void commandLineRefusesBadValues() {
        if (explorerPath.isEmpty()) QSKIP("no stickslip-explorer path given");
        QFETCH(QStringList, args);
        QFETCH(QString, says);
        QTemporaryDir dir;
        QFile text(dir.filePath(QStringLiteral("file.txt")));
        QVERIFY(text.open(QIODevice::WriteOnly));
        text.write("x");
        text.close();
        QVERIFY(QDir().mkdir(dir.filePath(QStringLiteral("full"))));
        QFile inside(dir.filePath(QStringLiteral("full/keep")));
        QVERIFY(inside.open(QIODevice::WriteOnly));
        inside.close();
        const QStringList before = QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden);
        for (QString& a : args) a.replace(QLatin1Char('@'), dir.path());
        const Run r = run(args);
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY2(r.err.startsWith("stickslip-explorer: "), r.err.constData());
        QVERIFY2(QString::fromLocal8Bit(r.err).contains(says),
                 qPrintable(QStringLiteral("expected the message to name \"%1\", got: %2").arg(says, QString::fromLocal8Bit(r.err))));
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden), before);
        QCOMPARE(QDir(dir.filePath(QStringLiteral("full"))).entryList(QDir::Files), QStringList{QStringLiteral("keep")});
    }
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        if (explorerPath.isEmpty() && argv[i][0] != '-') explorerPath = QString::fromLocal8Bit(argv[i]);
        else rest.push_back(argv[i]);
    }
    TstAnimation test;
    return QTest::qExec(&test, int(rest.size()), rest.data());
}

#include "tst_animation.moc"
