// The window's side of the limit-cycle analyses: the cycle report in the analysis panel, "physical
// or the band's?" in words, the cycle highlighted in the views, the pinned reference and the
// one-click comparison pairs. Offscreen; the scenes are computed synchronously (computeNow), so no
// test waits for something that must not happen.
#include "analysis_tolerances.h"

#include "ui/output/export.h"
#include "ui/window/analysis_panel.h"
#include "ui/scene/compare.h"
#include "ui/compute/compute_worker.h"
#include "ui/model/explorer_model.h"
#include "ui/window/main_window.h"
#include "ui/model/undo.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"

#include "core/cycle.h"
#include "core/paper_tables.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QImage>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QUndoStack>
#include <QtTest>

#include <qwt_plot.h>
#include <qwt_plot_curve.h>

#include <algorithm>
#include <limits>

#include <cmath>
#include <memory>

using namespace stickslip;
using namespace stickslip::ui;
namespace tol = stickslip::ui::test;

namespace {

// A number of the panel's text ("0.1378", "−0.0127", "1.2e−05") as a double.
double panelNumber(QString s) {
    s.replace(QChar(0x2212), QLatin1Char('-'));
    bool ok = false;
    const double v = s.toDouble(&ok);
    return ok ? v : std::nan("");
}

// The figure after `label` in the panel's plain text, e.g. "period" -> 2.761.
double figureAfter(const QString& text, const QString& label) {
    const QRegularExpression re(QRegularExpression::escape(label) +
                                QStringLiteral("\\s*([\u2212\\-]?[0-9.]+(?:e[\u2212\\-+]?[0-9]+)?)"));
    const QRegularExpressionMatch m = re.match(text);
    return m.hasMatch() ? panelNumber(m.captured(1)) : std::nan("");
}

QString panelText(const ScenePtr& scene) {
    AnalysisPanel panel;
    panel.setScene(scene);
    return panel.text();
}

int changedPixels(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) return a.width() * a.height();
    const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
    int n = 0;
    for (int r = 0; r < x.height(); ++r) {
        const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(r));
        const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(r));
        for (int c = 0; c < x.width(); ++c) n += p[c] != q[c];
    }
    return n;
}

QImage render(const QString& viewName, const ScenePtr& scene) {
    std::unique_ptr<View> v(createView(viewName));
    v->resize(800, 600);
    v->setScene(scene);
    return renderViewImage(*v, QSize(800, 600));
}

// A model on a preset, its scene computed now (the iteration map too: the comparison names it).
std::unique_ptr<ExplorerModel> modelOn(const QString& preset, bool origin = false) {
    auto m = std::make_unique<ExplorerModel>();
    if (!m->applyPreset(preset)) return nullptr;
    m->setMapWanted(true);
    m->setOriginWanted(origin);
    m->computeNow();
    return m;
}

}  // namespace

class TstAnalysisWindow : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { qRegisterMetaType<stickslip::ui::ScenePtr>("stickslip::ui::ScenePtr"); }

    // The panel's figures for the paper's stiction cases are core's limitCycle figures, and the
    // amplitude is the paper's fixed point.
    void panelReportsTable4Cycle_data() {
        QTest::addColumn<QString>("preset");
        QTest::newRow("table4-b2") << QStringLiteral("table4-b2");
        QTest::newRow("table4-b0") << QStringLiteral("table4-b0");
    }
    void panelReportsTable4Cycle() {
        QFETCH(QString, preset);
        auto m = modelOn(preset);
        QVERIFY(m);
        const ScenePtr s = m->scene();
        QCOMPARE(int(s->cycleStatus), int(CycleStatus::Ready));

        // Core's report, computed here on its own with the options the command line uses.
        CycleOptions o = defaultCycleOptions(s->parameters);
        o.simulation.integrator = s->simulation.integrator;
        o.simulation.step = s->simulation.step;
        const CycleReport core = limitCycle(s->parameters, s->initialState, o);
        QCOMPARE(core.verdict, CycleVerdict::LimitCycle);

        const QString text = panelText(s);
        QVERIFY2(text.contains(QStringLiteral("limit cycle")), qPrintable(text));
        const double amplitude = figureAfter(text, QStringLiteral("amplitude x* (stick entry in S1)"));
        const double period = figureAfter(text, QStringLiteral("period"));
        QVERIFY2(std::abs(amplitude - core.amplitude) <= tol::panelRelativeDigits * core.amplitude,
                 qPrintable(QStringLiteral("panel amplitude %1 m, core %2 m (expected within %3 relative)\n%4")
                                .arg(amplitude).arg(core.amplitude).arg(tol::panelRelativeDigits).arg(text)));
        QVERIFY2(std::abs(period - core.period) <= tol::panelRelativeDigits * core.period,
                 qPrintable(QStringLiteral("panel period %1 s, core %2 s (expected within %3 relative)")
                                .arg(period).arg(core.period).arg(tol::panelRelativeDigits)));
        const PaperCase* paper = findPaperCase(preset.toStdString());
        QVERIFY(paper);
        QVERIFY2(std::abs(core.amplitude - paper->x) <= paper->epsilon + tol::table4AmplitudeSlack,
                 qPrintable(QStringLiteral("amplitude %1 m, paper %2 ± %3 m").arg(core.amplitude).arg(paper->x).arg(paper->epsilon)));
        // Units with every figure, readable words for the multiplier.
        for (const char* unit : {" m", " s", " m/s"})
            QVERIFY2(text.contains(QLatin1String(unit)), unit);
        QVERIFY(text.contains(QStringLiteral("stable")));
    }

    // Table 2 on Dormand–Prince: the scene carries the paper's map's wide scan; the panel names
    // the report's attractors and sets the paper's map fixed point beside the motion's cycle
    // (model-notes: map 0.2258 m, motion 0.2307 m); the iteration map marks every fixed point of
    // the wide scan and the motion's cycle.
    void panelAndMapSetThePapersMapBesideTheMotion() {
        auto m = modelOn(QStringLiteral("table2"));
        QVERIFY(m);
        QVERIFY(m->setIntegrator(Integrator::DormandPrince));
        m->computeNow();
        const ScenePtr s = m->scene();
        QVERIFY(s->cycle && s->cycle->attractors);
        QVERIFY2(s->mapScan, "the worker scans the paper's map over the wide range beside the map");
        QCOMPARE(int(s->mapScan->map), int(SectionMap::Paper));
        const QString text = panelText(s);
        QVERIFY2(text.contains(QStringLiteral("attractor")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("paper's map x* = 0.2258 m; the motion: 0.2307 m")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("creeping")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("wide scan")), qPrintable(text));

        std::unique_ptr<View> v(createView(QStringLiteral("iteration-map")));
        v->resize(1280, 720);
        v->setScene(s);
        const QImage map = renderViewImage(*v, QSize(1280, 720));
        // To look at them: STICKSLIP_SAVE_IMAGES=DIR writes the panel and the map there.
        if (const QString dir = qEnvironmentVariable("STICKSLIP_SAVE_IMAGES"); !dir.isEmpty()) {
            AnalysisPanel panel;
            panel.resize(420, 1000);
            panel.setScene(s);
            (void)panel.html();
            panel.grab().save(QDir(dir).filePath(QStringLiteral("panel-table2-dopri5.png")));
            map.save(QDir(dir).filePath(QStringLiteral("map-table2-dopri5.png")));
        }
        auto* plot = v->findChild<QwtPlot*>();
        QVERIFY(plot);
        // Every fixed point of the scan lies on a drawn marker curve; the motion's cycle too.
        std::vector<QPointF> drawn;
        for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve)) {
            auto* c = static_cast<QwtPlotCurve*>(item);
            if (!c->isVisible() || c->style() != QwtPlotCurve::NoCurve) continue;
            for (size_t i = 0; i < c->dataSize(); ++i) drawn.push_back(c->sample(i));
        }
        auto onMarker = [&](double x) {
            return std::any_of(drawn.begin(), drawn.end(), [&](const QPointF& q) {
                return std::abs(q.x() - x) <= 1e-12 * std::max(1.0, x) && std::abs(q.y() - x) <= 1e-12 * std::max(1.0, x);
            });
        };
        for (const FixedPoint& fp : s->mapScan->fixedPoints)
            QVERIFY2(onMarker(fp.x), qPrintable(QStringLiteral("fixed point %1 m not marked").arg(fp.x)));
        for (const Attractor& a : s->cycle->attractors->attractors)
            if (a.kind == AttractorKind::Cycle)
                QVERIFY2(onMarker(a.amplitude), qPrintable(QStringLiteral("the motion's cycle %1 m not marked").arg(a.amplitude)));
    }

    // The cases a student may misread get plain words: step noise, a cycle that never sticks,
    // and a multistable report (two attractors, a basin boundary).
    void panelWordsStepNoiseNeverSticksAndMultistable() {
        auto scene = std::make_shared<Scene>();
        CycleReport r;
        r.verdict = CycleVerdict::Undecided;
        r.reason = "a fixed-step pattern";
        r.stepNoise = true;
        scene->cycle = r;
        scene->cycleStatus = CycleStatus::Ready;
        QVERIFY(panelText(scene).contains(QStringLiteral("Step noise, not a cycle")));

        auto cycling = std::make_shared<Scene>();
        CycleReport c;
        c.verdict = CycleVerdict::LimitCycle;
        c.amplitude = 0.1;
        c.period = 2.0;
        c.sticks = false;
        AttractorScan a;
        a.from = 1e-4;
        a.to = 1.0;
        FixedPoint unstable;
        unstable.x = 0.05;
        unstable.slope = 1.5;
        FixedPoint stable;
        stable.x = 0.1;
        stable.slope = 0.5;
        stable.stable = true;
        a.fixedPoints = {unstable, stable};
        Attractor rest;
        rest.kind = AttractorKind::Rest;
        rest.basinTo = 0.05;
        Attractor cycle;
        cycle.kind = AttractorKind::Cycle;
        cycle.x = cycle.amplitude = 0.1;
        cycle.basinFrom = 0.05;
        cycle.basinTo = std::numeric_limits<double>::infinity();
        a.attractors = {rest, cycle};
        c.attractors = a;
        cycling->cycle = c;
        cycling->cycleStatus = CycleStatus::Ready;
        const QString text = panelText(cycling);
        QVERIFY2(text.contains(QStringLiteral("It never sticks")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("Multistable: 2 attractors")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("basin boundaries")) && text.contains(QStringLiteral("0.05 m (an unstable cycle)")),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("from a stick at x below 0.05 m")), qPrintable(text));
    }

    // A settling case says so: the ideal Coulomb loop (Table 3's claim) and PD control (Fig. 4).
    void settlingCaseSaysSettles_data() {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<bool>("ideal");
        QTest::newRow("table3-b2 ideal") << QStringLiteral("table3-b2") << true;
        QTest::newRow("fig4-pd") << QStringLiteral("fig4-pd") << false;
    }
    void settlingCaseSaysSettles() {
        QFETCH(QString, preset);
        QFETCH(bool, ideal);
        auto m = modelOn(preset, true);
        QVERIFY(m);
        if (ideal) {
            QVERIFY(m->setFormulation(Formulation::Ideal) ||
                    m->setAll([&] { Parameters p = m->parameters(); p.formulation = Formulation::Ideal; return p; }(),
                              [&] { SimulationOptions o = m->simulation(); o.integrator = Integrator::Automatic; return o; }(),
                              m->initialState()));
            m->computeNow();
        }
        const ScenePtr s = m->scene();
        QVERIFY(s->cycle);
        QCOMPARE(s->cycle->verdict, CycleVerdict::Settles);
        const QString text = panelText(s);
        QVERIFY2(text.contains(QStringLiteral("settles")), qPrintable(text));
        QVERIFY2(!text.contains(QStringLiteral("amplitude x*")), qPrintable(text));
        // Nothing to decide about the band without a cycle.
        QCOMPARE(int(s->originStatus), int(OriginStatus::NotApplicable));
        QVERIFY(!text.contains(QStringLiteral("Physical or the band")));
    }

    // "Physical or the band's?" in words: a Table 4 stiction cycle converges to the ideal model's,
    // the Karnopp Coulomb cycle is the band's (the ideal Coulomb loop settles).
    void bandOriginInWords_data() {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<QString>("words");
        QTest::addColumn<int>("origin");
        QTest::newRow("table4-b2 physical") << QStringLiteral("table4-b2")
                                            << QStringLiteral("physical: as \u03B1 \u2192 0 the cycle tends to the ideal model's")
                                            << int(CycleOrigin::Physical);
        QTest::newRow("table3-b0 band") << QStringLiteral("table3-b0")
                                        << QStringLiteral("an artefact of the band: the ideal model settles")
                                        << int(CycleOrigin::BandArtefact);
    }
    void bandOriginInWords() {
        QFETCH(QString, preset);
        QFETCH(QString, words);
        QFETCH(int, origin);
        auto m = modelOn(preset, true);
        QVERIFY(m);
        const ScenePtr s = m->scene();
        QCOMPARE(s->cycle->verdict, CycleVerdict::LimitCycle);
        QCOMPARE(int(s->originStatus), int(OriginStatus::Ready));
        QCOMPARE(int(s->origin->origin), origin);
        const QString text = panelText(s);
        QVERIFY2(text.contains(words), qPrintable(text));
        // With the figures: one amplitude per alpha of the sweep and the ideal model's.
        QVERIFY2(text.contains(QStringLiteral("0 (ideal)")), qPrintable(text));
        if (origin == int(CycleOrigin::Physical)) {
            const double ideal = figureAfter(text, QStringLiteral("ideal model's (amplitude"));
            QVERIFY(std::abs(ideal - s->origin->ideal.amplitude) <= tol::panelRelativeDigits * ideal);
        }
        // Hidden panel: not computed. The ideal formulation: the ideal model's own cycle.
        m->setOriginWanted(false);
        QVERIFY(m->setFormulation(Formulation::Ideal) ||
                m->setAll([&] { Parameters p = m->parameters(); p.formulation = Formulation::Ideal; return p; }(),
                          [&] { SimulationOptions o = m->simulation(); o.integrator = Integrator::Automatic; return o; }(),
                          m->initialState()));
        m->computeNow();
        if (m->scene()->cycle->verdict == CycleVerdict::LimitCycle)
            QVERIFY(panelText(m->scene()).contains(QStringLiteral("the ideal model's own cycle")));
    }

    // The worker delivers the origin after the complete scene, as a separate, later delivery.
    void originIsALaterDelivery() {
        ExplorerModel m;
        QVERIFY(m.applyPreset(QStringLiteral("table4-b1")));
        m.setOriginWanted(true);
        std::vector<ScenePtr> deliveries;
        connect(&m, &ExplorerModel::sceneChanged, this, [&](const ScenePtr& s) { deliveries.push_back(s); });
        m.flush();
        QSignalSpy spy(&m, &ExplorerModel::sceneChanged);
        for (int i = 0; i < 100 && !(m.scene() && m.scene()->originStatus == OriginStatus::Ready); ++i)
            if (!spy.wait(30000)) break;
        QVERIFY(m.scene() && m.scene()->originStatus == OriginStatus::Ready);
        QVERIFY(m.scene()->originUpdate);
        QVERIFY(deliveries.size() >= 2);
        const ScenePtr& before = deliveries[deliveries.size() - 2];
        QCOMPARE(before->generation, m.scene()->generation);
        QCOMPARE(int(before->originStatus), int(OriginStatus::Computing));
        QCOMPARE(int(before->cycleStatus), int(CycleStatus::Ready));
        QVERIFY(before->main == m.scene()->main);  // the same run, shared
    }

    // What is still being computed is said so, not left blank.
    void pendingAnalysesAreSaid() {
        auto m = modelOn(QStringLiteral("table4-b2"), true);
        QVERIFY(m);
        auto pending = std::make_shared<Scene>(*m->scene());
        pending->cycleStatus = CycleStatus::Computing;
        pending->cycle.reset();
        QVERIFY(panelText(pending).contains(QStringLiteral("analysing the motion…")));
        auto origin = std::make_shared<Scene>(*m->scene());
        origin->originStatus = OriginStatus::Computing;
        origin->origin.reset();
        QVERIFY(panelText(origin).contains(QStringLiteral("computing: the band's cycle as α → 0")));
    }

    // The window asks for "real or the band's?" only while the analysis panel is shown, and its
    // actions pin, clear and pair.
    void windowActions() {
        ExplorerModel m;
        MainWindow w(&m);
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QDockWidget* analysis = w.dock(QStringLiteral("analysis"));
        QVERIFY(analysis);
        analysis->show();
        analysis->raise();
        QCoreApplication::processEvents();
        QVERIFY(m.originWanted());
        analysis->hide();
        QCoreApplication::processEvents();
        QVERIFY(!m.originWanted());

        m.computeNow();
        QAction* pin = w.action(QStringLiteral("action_pinReference"));
        QAction* clear = w.action(QStringLiteral("action_clearReference"));
        QAction* highlight = w.action(QStringLiteral("action_highlightCycle"));
        QVERIFY(pin && clear && highlight);
        QCOMPARE(pin->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_P));
        QVERIFY(highlight->isChecked());
        QVERIFY(!clear->isEnabled());
        pin->trigger();
        QVERIFY(m.reference());
        QVERIFY(clear->isEnabled());
        clear->trigger();
        QVERIFY(!m.reference());
        highlight->trigger();
        QVERIFY(!m.cycleHighlight());
        QVERIFY(!m.scene()->showCycle);

        const Formulation before = m.parameters().formulation;
        QAction* band = w.findChild<QAction*>(QStringLiteral("action_compareFormulation"));
        QVERIFY(band);
        band->trigger();
        QVERIFY(m.parameters().formulation != before);
        QVERIFY(m.reference());
        QVERIFY(w.findChild<QAction*>(QStringLiteral("action_compareLaw_exponential")));
        QVERIFY(w.findChild<QAction*>(QStringLiteral("action_compareAlpha")));
    }

    // The highlight changes what every view draws; off, the render is the plain one.
    void highlightChangesRender_data() {
        QTest::addColumn<QString>("view");
        for (const char* v : {"phase-xv", "sticking-plane", "phase-yv", "phase-3d", "time", "iteration-map"})
            QTest::newRow(v) << QString::fromLatin1(v);
    }
    void highlightChangesRender() {
        QFETCH(QString, view);
        auto m = modelOn(QStringLiteral("table4-b2"));
        QVERIFY(m);
        QVERIFY(m->scene()->highlightedCycle());
        const QImage on = render(view, m->scene());
        m->setCycleHighlight(false);
        QVERIFY(!m->scene()->highlightedCycle());
        const QImage off = render(view, m->scene());
        const int changed = changedPixels(on, off);
        QVERIFY2(changed >= tol::minimumChangedPixels,
                 qPrintable(QStringLiteral("%1 pixels changed by the highlight (expected at least %2)")
                                .arg(changed).arg(tol::minimumChangedPixels)));
        m->setCycleHighlight(true);
        QCOMPARE(changedPixels(render(view, m->scene()), on), 0);
    }

    // Pinning, then changing a parameter, draws the reference in every view and the panel names
    // the differences with the right sign.
    void pinnedReferenceDrawnAndCompared_data() {
        QTest::addColumn<QString>("view");
        for (const char* v : {"phase-xv", "sticking-plane", "phase-yv", "phase-3d", "time", "iteration-map",
                              "friction-law"})
            QTest::newRow(v) << QString::fromLatin1(v);
    }
    void pinnedReferenceDrawnAndCompared() {
        QFETCH(QString, view);
        auto m = modelOn(QStringLiteral("table4-b2"));
        QVERIFY(m);
        const ScenePtr pinned = m->scene();
        m->pinReference();
        QVERIFY(m->reference());
        QVERIFY(m->scene()->reference);
        QVERIFY(!m->reference()->reference);
        // A friction-law view changes with the law; the others with b.
        const bool law = view == QLatin1String("friction-law");
        QVERIFY(law ? m->setLaw(SlipLaw::Exponential) : m->setValue(QStringLiteral("b"), 1.0));
        m->computeNow();
        const ScenePtr withReference = m->scene();
        QVERIFY(withReference->reference);
        m->clearReference();
        QVERIFY(!m->scene()->reference);
        const int changed = changedPixels(render(view, withReference), render(view, m->scene()));
        QVERIFY2(changed >= tol::minimumChangedPixels,
                 qPrintable(QStringLiteral("%1 pixels changed by the reference (expected at least %2)")
                                .arg(changed).arg(tol::minimumChangedPixels)));
        if (law) return;

        // b from 2 to 1: the stiction cycle grows (Table 4: 0.136 -> 0.165 m).
        const std::vector<Difference> d = differences(*withReference, *pinned);
        auto find = [&d](const QString& start) -> const Difference* {
            for (const Difference& x : d)
                if (x.quantity.startsWith(start)) return &x;
            return nullptr;
        };
        const Difference* b = find(QStringLiteral("b"));
        QVERIFY(b && b->comparable);
        QCOMPARE(b->deltaValue, -1.0);
        const Difference* amplitude = find(QStringLiteral("amplitude"));
        QVERIFY(amplitude && amplitude->comparable);
        const double expected = withReference->cycle->amplitude - pinned->cycle->amplitude;
        QVERIFY2(expected > 0, "b = 1 has the larger cycle");
        QCOMPARE(amplitude->deltaValue, expected);
        const Difference* map = find(QStringLiteral("map's stable fixed point"));
        QVERIFY(map && map->comparable && map->deltaValue > 0);
        const Difference* verdict = find(QStringLiteral("verdict"));
        QVERIFY(verdict && verdict->delta == QStringLiteral("same"));

        // The panel says it: "now vs reference", the reference named, a positive Δ amplitude.
        const QString text = panelText(withReference);
        QVERIFY2(text.contains(QStringLiteral("now vs reference")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("reference: Stiction")), qPrintable(text));
        QVERIFY2(text.contains(amplitude->delta) && amplitude->delta.startsWith(QLatin1Char('+')),
                 qPrintable(amplitude->delta + QStringLiteral("\n") + text));
        QVERIFY2(text.contains(b->delta) && b->delta.startsWith(QChar(0x2212)), qPrintable(b->delta));
    }

    // Each one-click pair pins the current run, loads the other parameters as one undo step, and
    // undo puts the parameters back (the reference stays).
    void comparePairsLoadAndUndo_data() {
        QTest::addColumn<int>("pair");
        QTest::addColumn<int>("law");
        QTest::newRow("band vs ideal") << int(ComparePair::BandAgainstIdeal) << int(SlipLaw::Coulomb);
        QTest::newRow("stiction vs coulomb") << int(ComparePair::OtherLaw) << int(SlipLaw::Coulomb);
        QTest::newRow("stiction vs exponential") << int(ComparePair::OtherLaw) << int(SlipLaw::Exponential);
        QTest::newRow("alpha vs alpha/10") << int(ComparePair::AlphaTenth) << int(SlipLaw::Coulomb);
    }
    void comparePairsLoadAndUndo() {
        QFETCH(int, pair);
        QFETCH(int, law);
        auto m = modelOn(QStringLiteral("table4-b2"));
        QVERIFY(m);
        UndoController undo(m.get());
        const Parameters before = m->parameters();
        const SimulationOptions simBefore = m->simulation();
        const int steps = undo.stack()->count();
        QVERIFY(m->comparePair(ComparePair(pair), SlipLaw(law)));
        QVERIFY(m->reference());
        QVERIFY(m->reference()->parameters == before);
        Parameters expected = before;
        switch (ComparePair(pair)) {
        case ComparePair::BandAgainstIdeal: expected.formulation = Formulation::Ideal; break;
        case ComparePair::OtherLaw: expected.law = SlipLaw(law); break;
        case ComparePair::AlphaTenth: expected.alpha = before.alpha / 10.0; break;
        }
        QVERIFY2(m->parameters() == expected, "the pair's other parameters are loaded");
        QCOMPARE(undo.stack()->count(), steps + 1);
        m->computeNow();
        QVERIFY(m->scene()->reference);
        QVERIFY(validate(m->parameters(), m->simulation()) == std::nullopt);

        undo.stack()->undo();
        QVERIFY2(m->parameters() == before, "undo restores the parameters");
        QVERIFY(m->simulation() == simBefore);
        QVERIFY(m->reference());  // the pinned run is not an undo step
    }

    // Pairs that do not apply are refused in words, and change nothing.
    void pairsThatDoNotApply() {
        auto m = modelOn(QStringLiteral("table4-b2"));
        QVERIFY(m);
        QSignalSpy rejected(m.get(), &ExplorerModel::rejected);
        const Parameters before = m->parameters();
        QVERIFY(!m->comparePair(ComparePair::OtherLaw, SlipLaw::Stiction));  // the same law
        QCOMPARE(rejected.count(), 1);
        QVERIFY(m->parameters() == before);
        QVERIFY(!m->reference());
        QVERIFY(m->comparePair(ComparePair::BandAgainstIdeal));
        QVERIFY(!m->comparePair(ComparePair::AlphaTenth));  // no band on the ideal formulation
        QCOMPARE(rejected.count(), 2);
    }
};

QTEST_MAIN(TstAnalysisWindow)
#include "tst_analysis_window.moc"
