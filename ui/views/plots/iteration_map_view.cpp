#include "ui/views/plots/iteration_map_view.h"

#include "ui/style/style.h"
#include "ui/views/items/cycle_overlay.h"
#include "ui/views/items/plot_items.h"

#include "core/playback.h"


#include <qwt_interval_symbol.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_map.h>
#include <qwt_samples.h>
#include <qwt_text.h>
#include <qwt_plot_canvas.h>

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

namespace {
enum TextBoxId { Numbers = 1 };

constexpr int fitSamples = 200;
QColor cobwebColor() { return style::ink(); }

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

// A marker label drawn only on a canvas large enough for it beside the legend and the numbers
// (the numbers box names the fixed point too).
class LargeCanvasMarker : public QwtPlotMarker {
public:
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override {
        if (canvasRect.width() < 640 || canvasRect.height() < 400) return;
        QwtPlotMarker::draw(painter, xMap, yMap, canvasRect);
    }
};

// A translucent layer of the canvas colour over the map items: a stale map shows through it,
// greyed, under the "updating…" message.
class VeilItem : public QwtPlotItem {
public:
    VeilItem() {
        setZ(95);  // above the data and the numbers box, below the message
        setItemAttribute(QwtPlotItem::AutoScale, false);
        setItemAttribute(QwtPlotItem::Legend, false);
    }
    void draw(QPainter* painter, const QwtScaleMap&, const QwtScaleMap&,
              const QRectF& canvasRect) const override {
        QColor c = plot() && plot()->canvas() ? plot()->canvas()->palette().color(QPalette::Window)
                                              : style::background();
        c.setAlpha(165);
        painter->fillRect(canvasRect, c);
    }
};

// The map's fixed points in the points' range and the wide scan's (one of two closer than 1 %:
// the range's), ascending.
std::vector<FixedPoint> allFixedPoints(const Scene& scene) {
    std::vector<FixedPoint> all;
    if (scene.map) all = scene.map->fixedPoints;
    if (scene.mapScan)
        for (const FixedPoint& fp : scene.mapScan->fixedPoints) {
            const bool known = std::any_of(all.begin(), all.end(), [&](const FixedPoint& q) {
                return std::abs(q.x - fp.x) <= 0.01 * std::max(std::abs(fp.x), 1e-12);
            });
            if (!known) all.push_back(fp);
        }
    std::sort(all.begin(), all.end(), [](const FixedPoint& a, const FixedPoint& b) { return a.x < b.x; });
    return all;
}

// The motion's stable cycles (amplitude: x at the stick entry in S1): the report's attractors
// (the motion's section map), else its cycle.
std::vector<double> motionCycleAmplitudes(const Scene& scene) {
    std::vector<double> out;
    if (!scene.cycle) return out;
    if (scene.cycle->attractors)
        for (const Attractor& at : scene.cycle->attractors->attractors)
            if (at.kind == AttractorKind::Cycle && std::isfinite(at.amplitude) && at.amplitude > 0) out.push_back(at.amplitude);
    if (out.empty() && scene.cycle->verdict == CycleVerdict::LimitCycle && scene.cycle->amplitude > 0)
        out.push_back(scene.cycle->amplitude);
    return out;
}

QString pm(double x, double eps);
}  // namespace

// Karnopp band: "paper's map x* = 0.2258 m; the motion: 0.2307 m (it leaves each stick creeping
// at α = 0.001 m/s; the map restarts each turn at v = 0)". Empty on the ideal formulation, where
// the map is the motion's own return map.
QString IterationMapView::paperVersusMotion(const Scene& scene) {
    if (scene.parameters.formulation != Formulation::KarnoppBand || !scene.map) return {};
    QStringList paper, motion;
    for (const FixedPoint& fp : allFixedPoints(scene))
        if (fp.stable && !fp.jump) paper << num(fp.x, 4);
    for (double x : motionCycleAmplitudes(scene)) motion << num(x, 4);
    if (paper.isEmpty() && motion.isEmpty()) return {};
    return QStringLiteral("paper's map x* = %1; the motion: %2<br>(the motion leaves each stick creeping "
                          "at α = %3 m/s; the map restarts each turn at v = 0)")
        .arg(paper.isEmpty() ? QStringLiteral("none") : paper.join(QStringLiteral(", ")) + QStringLiteral(" m"),
             motion.isEmpty() ? QStringLiteral("no cycle") : motion.join(QStringLiteral(", ")) + QStringLiteral(" m"),
             num(scene.parameters.alpha));
}

namespace {
QString pm(double x, double eps) {
    return QStringLiteral("%1 ± %2").arg(PlotView::num(x), PlotView::num(eps, 2));
}
}  // namespace

IterationMapView::IterationMapView(QWidget* parent) : PlotView(parent) {
    // Plain text with Unicode subscripts: the axes are redrawn at every new scene (new scales),
    // and the plain-text engine is much cheaper than rich text.
    setAxisTitles(QStringLiteral("x\u1D62 (m): stuck position in S\u2081"),
                  QStringLiteral("x\u1D62\u208A\u2081 (m): next stuck position in S\u2081"),
                  QStringLiteral("x\u1D62 (m)"), QStringLiteral("x\u1D62\u208A\u2081 (m)"));

    diagonal_ = new InfiniteLineItem();
    diagonal_->setPen(QPen(style::diagonal(), 1.5));
    diagonal_->setLine(QPointF(0, 0), QPointF(1, 1));
    diagonal_->setTitle(QwtText(QStringLiteral("x<sub>i+1</sub> = x<sub>i</sub>"), QwtText::RichText));
    diagonal_->setItemAttribute(QwtPlotItem::Legend, true);
    diagonal_->attach(plot());

    QColor band = style::fitCurve();
    band.setAlpha(60);
    residualBand_ = new QwtPlotIntervalCurve();
    residualBand_->setStyle(QwtPlotIntervalCurve::Tube);
    residualBand_->setBrush(band);
    residualBand_->setPen(QPen(Qt::NoPen));
    residualBand_->setItemAttribute(QwtPlotItem::AutoScale, false);
    residualBand_->setZ(6);
    residualBand_->setLegendIconSize(legendIconSize());
    residualBand_->attach(plot());

    fit_ = addCurve(plot(), QString(), QPen(style::fitCurve(), style::plotPenWidth(2.5)), 12);
    fit_->setTitle(QwtText(QStringLiteral("quadratic fit"), QwtText::PlainText));
    fit_->setItemAttribute(QwtPlotItem::Legend, true);

    QPen paperPen(style::paperValue(), 2.0, Qt::DashLine);
    paperFit_ = addCurve(plot(), QStringLiteral("paper's fit"), paperPen, 11);

    QPen webPen(cobwebColor(), 1.3);
    cobweb_ = addCurve(plot(), QStringLiteral("cobweb"), webPen, 14);
    cobwebStart_ = addCurve(plot(), QString(), QPen(Qt::NoPen), 15);
    cobwebStart_->setStyle(QwtPlotCurve::NoCurve);
    cobwebStart_->setSymbol(makeSymbol(QwtSymbol::Rect, cobwebColor(), cobwebColor(), 7));

    points_ = addCurve(plot(), QString(), QPen(Qt::NoPen), 20);
    points_->setStyle(QwtPlotCurve::NoCurve);
    // Each point is a pair of stick entries in S1: drawn like the stick-entry markers of the
    // phase planes (blue and green mean slip+ and slip- in every view).
    points_->setSymbol(makeSymbol(QwtSymbol::Ellipse, style::stickMarker(), style::ink(), 9, 1.0));
    points_->setTitle(QwtText(QStringLiteral("computed (x<sub>i</sub>, x<sub>i+1</sub>)"),
                              QwtText::RichText));
    points_->setItemAttribute(QwtPlotItem::Legend, true);

    fitFixedBar_ = new QwtPlotIntervalCurve();
    fitFixedBar_->setOrientation(Qt::Horizontal);
    fitFixedBar_->setStyle(QwtPlotIntervalCurve::NoCurve);
    auto* bar = new QwtIntervalSymbol(QwtIntervalSymbol::Bar);
    bar->setWidth(16);
    bar->setPen(QPen(style::darkBackground() ? style::fitCurve().lighter(130) : style::fitCurve().darker(140), 2.5));
    fitFixedBar_->setSymbol(bar);
    fitFixedBar_->setItemAttribute(QwtPlotItem::AutoScale, false);
    fitFixedBar_->setZ(24);
    fitFixedBar_->attach(plot());

    fitFixed_ = addCurve(plot(), QString(), QPen(Qt::NoPen), 27);
    fitFixed_->setStyle(QwtPlotCurve::NoCurve);
    // Small enough to show inside a map fixed point's circle when the two agree.
    fitFixed_->setSymbol(makeSymbol(QwtSymbol::Diamond, style::fitCurve(), style::background(), 10, 1.2));
    fitFixed_->setTitle(QwtText(QStringLiteral("fit's fixed point x ± ε"), QwtText::RichText));
    fitFixed_->setItemAttribute(QwtPlotItem::Legend, true);

    stable_ = addCurve(plot(), QStringLiteral("fixed point, stable"), QPen(Qt::NoPen), 26);
    stable_->setStyle(QwtPlotCurve::NoCurve);
    stable_->setSymbol(makeSymbol(QwtSymbol::Ellipse, style::ink(), style::ink(), 16));
    unstable_ = addCurve(plot(), QStringLiteral("fixed point, unstable"), QPen(Qt::NoPen), 26);
    unstable_->setStyle(QwtPlotCurve::NoCurve);
    unstable_->setSymbol(makeSymbol(QwtSymbol::Ellipse, style::background(), style::ink(), 16, 2.5));

    jumps_ = addCurve(plot(), QStringLiteral("jump across the diagonal (basin boundary)"), QPen(Qt::NoPen), 26);
    jumps_->setStyle(QwtPlotCurve::NoCurve);
    jumps_->setSymbol(makeSymbol(QwtSymbol::XCross, style::ink(), style::ink(), 14, 2.5));
    {
        QColor thin = style::fitCurve();
        thin.setAlpha(200);
        wideMap_ = addCurve(plot(), QStringLiteral("the map beyond the points (wide scan)"),
                            QPen(thin, style::plotPenWidth(1.6), Qt::DotLine), 10);
        wideMap_->setItemAttribute(QwtPlotItem::AutoScale, false);
    }
    motionCycles_ = addCurve(plot(), QString(), QPen(Qt::NoPen), 28);
    motionCycles_->setStyle(QwtPlotCurve::NoCurve);
    motionCycles_->setSymbol(makeSymbol(QwtSymbol::Triangle, QColor(255, 255, 255, 0), style::ink(), 18, 2.2));
    // The symbols scaled into the legend's rows, not rows of their own size.
    jumps_->setLegendIconSize(QSize(16, 16));
    motionCycles_->setLegendIconSize(QSize(16, 16));
    for (QwtPlotCurve* c : {jumps_, wideMap_, motionCycles_}) setItemShown(c, false);

    fixedLabel_ = new LargeCanvasMarker();
    fixedLabel_->setLineStyle(QwtPlotMarker::NoLine);
    fixedLabel_->setLabelAlignment(Qt::AlignRight | Qt::AlignBottom);
    fixedLabel_->setSpacing(12);
    fixedLabel_->setZ(40);
    fixedLabel_->attach(plot());

    // The limit cycle of the report: its fixed point x* ringed by a wide translucent disc.
    cycleFixed_ = addCurve(plot(), QString(), QPen(Qt::NoPen), 25);
    cycleFixed_->setStyle(QwtPlotCurve::NoCurve);
    {
        QColor rim = overlay::cycleHighlightColor();
        rim.setAlpha(200);
        cycleFixed_->setSymbol(makeSymbol(QwtSymbol::Ellipse, overlay::cycleHighlightColor(), rim, 34, 2.0));
        cycleFixed_->setLegendIconSize(QSize(16, 16));  // the symbol scaled into it, not a 34 px row
    }
    setItemShown(cycleFixed_, false);
    // The reference's map: hollow grey points, its fit dashed, its stable fixed point a grey ring.
    referencePoints_ = addCurve(plot(), QString(), QPen(Qt::NoPen), 9);
    referencePoints_->setStyle(QwtPlotCurve::NoCurve);
    referencePoints_->setSymbol(makeSymbol(QwtSymbol::Ellipse, Qt::white, overlay::referenceGrey(), 9, 1.5));
    referenceFit_ = addCurve(plot(), QString(), overlay::referencePen(overlay::referenceGrey(), 2.0), 8);
    referenceFixed_ = addCurve(plot(), QString(), QPen(Qt::NoPen), 23);
    referenceFixed_->setStyle(QwtPlotCurve::NoCurve);
    referenceFixed_->setSymbol(makeSymbol(QwtSymbol::Ellipse, QColor(255, 255, 255, 0), overlay::referenceGrey(), 20, 2.5));
    for (QwtPlotCurve* c : {referencePoints_, referenceFit_, referenceFixed_}) setItemShown(c, false);

    // The legend in the lower right corner, below the diagonal, where no point can be (the map's
    // points lie near the diagonal); the numbers in the upper left, above it.
    setCanvasLegend(Qt::AlignBottom | Qt::AlignRight);

    veil_ = new VeilItem();
    veil_->attach(plot());
    veil_->hide();

    setTrackerFormat([](QPointF p) {
        return QStringLiteral("x<sub>i</sub> = %1 m, x<sub>i+1</sub> = %2 m")
            .arg(num(p.x()), num(p.y()));
    });
}

QString IterationMapView::plotTitle(const Scene& scene) const {
    return QStringLiteral("Iteration map x\u1D62 \u2192 x\u1D62\u208A\u2081 \u00b7 %1")
        .arg(qs(title(scene.parameters.law)));
}

QString IterationMapView::plotDetails(const Scene& scene) const {
    if (!scene.mapShown() || scene.map->points.empty()) return {};
    QString s = QStringLiteral("Each point: a stuck position x<sub>i</sub> in S<sub>1</sub> and the next "
                               "one; the cobweb iterates the %1")
                    .arg(cobwebOnPoints_ ? QStringLiteral("interpolated points")
                                         : QStringLiteral("fit"));
    if (scene.map->fit.valid)
        s += QStringLiteral("; fit a<sub>0</sub> + a<sub>1</sub>x + a<sub>2</sub>x<sup>2</sup> ± "
                            "max residual %1 m")
                 .arg(num(scene.map->fit.maxResidual, 2));
    return s + QStringLiteral(".");
}

void IterationMapView::showMapItems(bool on) {
    for (QwtPlotItem* item : std::initializer_list<QwtPlotItem*>{
             residualBand_, fit_, paperFit_, points_, cobweb_, cobwebStart_, fitFixedBar_,
             fitFixed_, stable_, unstable_, fixedLabel_, jumps_, wideMap_, motionCycles_})
        setItemShown(item, on);
}

void IterationMapView::updatePlayhead(const Scene& scene) {
    if (!currentStick_) {
        currentStickLine_ = new QwtPlotMarker(QStringLiteral("current stick"));
        currentStickLine_->setLineStyle(QwtPlotMarker::VLine);
        currentStickLine_->setLinePen(QPen(style::stickMarker(), 1.5, Qt::DashLine));
        currentStickLine_->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);  // clear of the numbers box
        currentStickLine_->setLabelOrientation(Qt::Horizontal);
        currentStickLine_->setZ(58);
        currentStickLine_->attach(plot());
        currentStick_ = addPlayheadMarker(plot());
        addToPlayheadLayer(currentStickLine_);
        addToPlayheadLayer(currentStick_);
    }
    const std::optional<CurrentStick> c =
        hasPlayhead() && scene.mapShown() ? currentStick(*scene.main, playhead()) : std::nullopt;
    currentStick_->setVisible(bool(c));
    currentStickLine_->setVisible(bool(c));
    if (!c) return;
    placePlayheadMarker(currentStick_, QPointF(c->x, c->next.value_or(c->x)), Mode::Stick);
    currentStickLine_->setXValue(c->x);
    QwtText label(c->next ? QStringLiteral("now: x<sub>i</sub> = %1 m \u2192 x<sub>i+1</sub> = %2 m")
                                .arg(num(c->x), num(*c->next))
                          : QStringLiteral("now: stuck at x<sub>i</sub> = %1 m").arg(num(c->x)),
                  QwtText::RichText);
    QFont font = label.font();
    font.setPointSize(style::points(style::legendPointSize + 1));
    font.setBold(true);
    label.setFont(font);
    label.setColor(style::legibleOn(style::background(), style::stickMarker()));
    label.setBackgroundBrush(style::panel(210));
    currentStickLine_->setLabel(label);
}

void IterationMapView::updateItems(const Scene& scene) {
    const MapResult* map = scene.mapShown() ? &*scene.map : nullptr;
    const PlaneBounds& mb = scene.boundsMap;
    bounds_ = mb.valid ? QRectF(QPointF(mb.xLo, mb.yLo), QPointF(mb.xHi, mb.yHi)) : QRectF();
    stale_ = scene.mapStatus == MapStatus::Stale;

    updateOverlay(scene);
    if (!map || map->cancelled || map->points.empty()) {
        showMapItems(false);
        veil_->hide();
        setTextBox(Numbers, Qt::AlignTop | Qt::AlignLeft, QString());
        switch (scene.mapStatus) {
        case MapStatus::Unavailable:
            setMessage(QStringLiteral("No iteration map<br><small>%1</small>")
                           .arg(QString::fromStdString(scene.mapReason).toHtmlEscaped()));
            break;
        case MapStatus::NotWanted:
        case MapStatus::Computing:
        case MapStatus::Stale: setMessage(QStringLiteral("computing the iteration map…")); break;
        case MapStatus::Ready: setMessage(QStringLiteral("the iteration map has no points")); break;
        }
        return;
    }
    // The previous parameters' map while the new one is computed: drawn greyed, and said so.
    veil_->setVisible(stale_);
    setMessage(stale_ ? QStringLiteral("updating…<br><small>shown: the map of the previous "
                                       "parameters</small>")
                      : QString());

    // Points.
    std::vector<QPointF> pts;
    int lost = 0;
    for (const MapPoint& mp : map->points) {
        if (mp.returned && std::isfinite(mp.next)) {
            pts.emplace_back(mp.x, mp.next);
        } else {
            ++lost;
        }
    }
    setPoints(points_, pts);
    setItemShown(points_, !pts.empty());

    // Fit and its residual band over the fitted range.
    const QuadraticFit& fit = map->fit;
    const double a = map->options.from, b = map->options.to;
    if (fit.valid) {
        QVector<QPointF> curve;
        QVector<QwtIntervalSample> tube;
        for (int i = 0; i <= fitSamples; ++i) {
            const double s = a + (b - a) * i / fitSamples;
            curve.append(QPointF(s, fit(s)));
            tube.append(QwtIntervalSample(s, fit(s) - fit.maxResidual, fit(s) + fit.maxResidual));
        }
        fit_->setSamples(curve);
        residualBand_->setSamples(tube);
        residualBand_->setTitle(QwtText(QStringLiteral("fit ± max residual"), QwtText::PlainText));
    }
    setItemShown(fit_, fit.valid);
    setItemShown(residualBand_, fit.valid);

    // The paper's fit, dashed, over the same range.
    const std::optional<PaperCase>& paper = scene.paperCase;
    if (paper) {
        QVector<QPointF> curve;
        for (int i = 0; i <= fitSamples; ++i) {
            const double s = a + (b - a) * i / fitSamples;
            curve.append(QPointF(s, paper->a0 + s * (paper->a1 + s * paper->a2)));
        }
        paperFit_->setSamples(curve);
        paperFit_->setTitle(QwtText(QStringLiteral("paper's fit (Table %1)").arg(paper->table),
                                    QwtText::RichText));
    }
    setItemShown(paperFit_, paper.has_value());

    // Fit fixed point with its error bar.
    const FitFixedPoint& ff = map->fitFixed;
    if (ff.found) {
        setPoints(fitFixed_, {QPointF(ff.x, ff.x)});
        fitFixedBar_->setSamples(
            QVector<QwtIntervalSample>{QwtIntervalSample(ff.x, ff.x - ff.epsilon, ff.x + ff.epsilon)});
    }
    setItemShown(fitFixed_, ff.found);
    setItemShown(fitFixedBar_, false);
    fitFixedBar_->setVisible(ff.found);

    // The map's own fixed points: those in the points' range and every one of the wide scan.
    const std::vector<FixedPoint> fixedPoints = allFixedPoints(scene);
    std::vector<QPointF> st, un, jumps;
    for (const FixedPoint& fp : fixedPoints) (fp.jump ? jumps : fp.stable ? st : un).emplace_back(fp.x, fp.x);
    setPoints(stable_, st);
    setPoints(unstable_, un);
    setPoints(jumps_, jumps);
    setItemShown(stable_, !st.empty());
    setItemShown(unstable_, !un.empty());
    setItemShown(jumps_, !jumps.empty());

    // The wide scan's map beyond the points: a thin dotted line where it returned.
    const AttractorScan* scan = scene.mapScan.get();
    {
        std::vector<QPointF> wide;
        if (scan)
            for (const MapPoint& mp : scan->grid)
                if (mp.returned && std::isfinite(mp.next) && mp.x <= 1.5 * bounds_.right()) wide.emplace_back(mp.x, mp.next);
        setPoints(wideMap_, wide);
        setItemShown(wideMap_, wide.size() >= 2);
    }

    // Karnopp band: the motion's own cycles (its section map, the report's attractors) beside
    // the paper's fixed points.
    const bool band = scene.parameters.formulation == Formulation::KarnoppBand;
    std::vector<double> motion = motionCycleAmplitudes(scene);
    {
        std::vector<QPointF> tri;
        for (double x : motion) tri.emplace_back(x, x);
        setPoints(motionCycles_, tri);
        motionCycles_->setTitle(QwtText(QStringLiteral("the motion's cycle (creeps off each stick at α)"),
                                        QwtText::PlainText));
        setItemShown(motionCycles_, band && !tri.empty());
    }

    // Label the limit cycle on the plot itself: the first stable fixed point, else the fit's.
    {
        const FixedPoint* shown = nullptr;
        for (const FixedPoint& fp : map->fixedPoints)
            if (fp.stable && !fp.jump && !shown) shown = &fp;
        QString text;
        double at = 0.0;
        if (shown) {
            text = QStringLiteral("limit cycle: x* = %1 m<br>slope %2 → stable")
                       .arg(num(shown->x), num(shown->slope, 2));
            at = shown->x;
        } else if (ff.found) {
            text = QStringLiteral("fit's fixed point x = %1 m").arg(pm(ff.x, ff.epsilon));
            at = ff.x;
        }
        fixedLabel_->setVisible(!text.isEmpty());
        if (!text.isEmpty()) {
            QwtText t(text, QwtText::RichText);
            QFont f = font();
            f.setPointSize(style::points(style::axisLabelPointSize));
            f.setBold(true);
            t.setFont(f);
            t.setColor(style::ink());
            t.setBackgroundBrush(style::panel(220));
            fixedLabel_->setLabel(t);
            fixedLabel_->setValue(at, at);
        }
    }

    // Cobweb.
    std::vector<QPointF> web;
    web.reserve(scene.cobweb.path.size());
    for (const auto& q : scene.cobweb.path) web.emplace_back(q.first, q.second);
    setPoints(cobweb_, web);
    if (!web.empty()) setPoints(cobwebStart_, {web.front()});
    cobweb_->setTitle(QwtText(QStringLiteral("cobweb from x<sub>0</sub> = %1 m").arg(num(scene.cobwebStart)),
                              QwtText::RichText));
    cobwebOnPoints_ = scene.cobweb.onPoints;
    setItemShown(cobweb_, !web.empty());
    cobwebStart_->setVisible(!web.empty());

    // The numbers, beside the paper's.
    const QString th = QStringLiteral("<th align=\"left\">%1&nbsp;&nbsp;</th>");
    const QString td = QStringLiteral("<td>%1&nbsp;&nbsp;</td>");
    QString html = QStringLiteral("<table cellspacing=\"0\" cellpadding=\"1\"><tr><th></th>") +
                   th.arg(QStringLiteral("computed"));
    if (paper)
        html += th.arg(QStringLiteral("paper (Table %1, b = %2%3)")
                           .arg(paper->table)
                           .arg(num(paper->b))
                           .arg(paper->law == SlipLaw::Exponential
                                    ? QStringLiteral(", v<sub>0</sub> = %1").arg(num(paper->v0))
                                    : QString()));
    html += QStringLiteral("</tr>");
    auto row = [&](const QString& name, const QString& computed, const QString& paperValue) {
        html += QStringLiteral("<tr><td>%1&nbsp;&nbsp;</td>").arg(name) + td.arg(computed);
        if (paper) html += td.arg(paperValue);
        html += QStringLiteral("</tr>");
    };
    row(QStringLiteral("a<sub>0</sub>"), fit.valid ? num(fit.a0) : QStringLiteral("–"),
        paper ? num(paper->a0) : QString());
    row(QStringLiteral("a<sub>1</sub>"), fit.valid ? num(fit.a1) : QStringLiteral("–"),
        paper ? num(paper->a1) : QString());
    row(QStringLiteral("a<sub>2</sub>"), fit.valid ? num(fit.a2) : QStringLiteral("–"),
        paper ? num(paper->a2) : QString());
    row(QStringLiteral("x ± ε (m)"), ff.found ? pm(ff.x, ff.epsilon) : QStringLiteral("none"),
        paper ? pm(paper->x, paper->epsilon) : QString());
    html += QStringLiteral("</table>");

    if (fixedPoints.empty()) {
        html += scan ? QStringLiteral("map fixed points: none in [%1, %2] m")
                           .arg(QString::number(scan->from, 'g', 2), QString::number(scan->to, 'g', 2))
                     : QStringLiteral("map fixed points: none in [%1, %2] m").arg(num(a), num(b));
    } else {
        QStringList fps;
        for (const FixedPoint& fp : fixedPoints)
            fps << (fp.jump ? (fp.stable ? QStringLiteral("x = %1 m: a jump across the diagonal that attracts")
                                         : QStringLiteral("x = %1 m: a jump across the diagonal (basin boundary)"))
                                  .arg(num(fp.x, 4))
                            : QStringLiteral("x* = %1 m, slope %2 (%3)")
                                  .arg(num(fp.x, 4), num(fp.slope, 2),
                                       fp.stable ? QStringLiteral("stable limit cycle") : QStringLiteral("unstable")));
        html += QStringLiteral("map fixed point%1%2: ")
                    .arg(fps.size() > 1 ? QStringLiteral("s") : QString(),
                         // Plain digits: a superscript's fallback font makes the line taller.
                         scan ? QStringLiteral(" in [%1, %2] m")
                                    .arg(QString::number(scan->from, 'g', 2), QString::number(scan->to, 'g', 2))
                              : QString()) +
                fps.join(QStringLiteral("<br>&nbsp;&nbsp;&nbsp;&nbsp;"));
    }
    // The basins in words only where the map is multistable (the analysis panel always has them).
    if (scan && scan->multistable())
        html += QStringLiteral("<br>multistable: %1").arg(QString::fromStdString(scan->summary()).toHtmlEscaped());
    // The paper's map and the motion side by side (they differ on the Karnopp band).
    const QString versus = paperVersusMotion(scene);
    if (!versus.isEmpty()) html += QStringLiteral("<br>") + versus;
    html += QStringLiteral("<br><small>%1 points, x<sub>i</sub> ∈ [%2, %3] m%4</small>")
                .arg(map->points.size())
                .arg(num(a), num(b),
                     lost ? QStringLiteral("; %1 did not return to S<sub>1</sub>").arg(lost)
                          : QString());
    // Shorter versions for small plots: the fixed point with the paper's, then the fixed point.
    QString compact = QStringLiteral("x ± ε = %1 m").arg(ff.found ? pm(ff.x, ff.epsilon) : QStringLiteral("none"));
    if (paper) compact += QStringLiteral(" (paper %1)").arg(pm(paper->x, paper->epsilon));
    QString shown;
    for (const FixedPoint& fp : map->fixedPoints)
        if (shown.isEmpty() && fp.stable && !fp.jump)
            shown = QStringLiteral("x* = %1 m, slope %2: stable").arg(num(fp.x, 4), num(fp.slope, 2));
    if (!shown.isEmpty()) compact += QStringLiteral("<br>") + shown;
    if (band && !motion.empty()) compact += QStringLiteral("<br>the motion's cycle: %1 m").arg(num(motion.front(), 4));
    const QString minimal =
        ff.found ? QStringLiteral("x ± ε = %1 m").arg(pm(ff.x, ff.epsilon)) : QStringLiteral("no fixed point");
    // The box goes where it covers none of the drawn data.
    avoid_ = pts;
    for (const QPointF& q : web) avoid_.push_back(q);
    if (fit.valid)
        for (int i = 0; i <= 40; ++i) {
            const double s = a + (b - a) * i / 40.0;
            avoid_.emplace_back(s, fit(s));
        }
    for (const FixedPoint& fp : fixedPoints) avoid_.emplace_back(fp.x, fp.x);
    if (band)
        for (double x : motion) avoid_.emplace_back(x, x);
    setTextBox(Numbers, Qt::AlignTop | Qt::AlignLeft, html, {compact, minimal},
               [this](const QRectF& box, const QwtScaleMap& xMap, const QwtScaleMap& yMap) {
                   const QRectF r = box.adjusted(-6, -6, 6, 6);
                   for (const QPointF& q : avoid_)
                       if (r.contains(xMap.transform(q.x()), yMap.transform(q.y()))) return false;
                   return true;
               });
}

void IterationMapView::updateOverlay(const Scene& scene) {
    const CycleReport* c = scene.highlightedCycle();
    if (c) {
        setPoints(cycleFixed_, {QPointF(c->amplitude, c->amplitude)});
        cycleFixed_->setTitle(QwtText(overlay::cycleLegend(*c), QwtText::PlainText));
    }
    setItemShown(cycleFixed_, c != nullptr);

    const Scene* ref = scene.reference.get();
    const MapResult* m = ref && ref->map && ref->mapStatus == MapStatus::Ready ? &*ref->map : nullptr;
    std::vector<QPointF> pts, fixed;
    if (m) {
        for (const MapPoint& mp : m->points)
            if (mp.returned && std::isfinite(mp.next)) pts.emplace_back(mp.x, mp.next);
        for (const FixedPoint& fp : m->fixedPoints)
            if (fp.stable) fixed.emplace_back(fp.x, fp.x);
        if (m->fit.valid) {
            QVector<QPointF> curve;
            const double a = m->options.from, b = m->options.to;
            for (int i = 0; i <= fitSamples; ++i) {
                const double s = a + (b - a) * i / fitSamples;
                curve.append(QPointF(s, m->fit(s)));
            }
            referenceFit_->setSamples(curve);
        }
    }
    // Without the reference's map (not computed when it was pinned): its cycle's fixed point.
    if (ref && !m && ref->cycle && ref->cycle->verdict == CycleVerdict::LimitCycle)
        fixed.emplace_back(ref->cycle->amplitude, ref->cycle->amplitude);
    setPoints(referencePoints_, pts);
    setPoints(referenceFixed_, fixed);
    const QString legend = ref ? overlay::referenceLegend(scene) : QString();
    referencePoints_->setTitle(QwtText(legend, QwtText::PlainText));
    referenceFixed_->setTitle(QwtText(pts.empty() ? legend : QString(), QwtText::PlainText));
    setItemShown(referencePoints_, !pts.empty());
    setItemShown(referenceFit_, false);
    referenceFit_->setVisible(m && m->fit.valid);
    setItemShown(referenceFixed_, !fixed.empty());

    // The picture includes the reference's map.
    if (ref && ref->boundsMap.valid && bounds_.isValid()) {
        const PlaneBounds& rb = ref->boundsMap;
        bounds_ = QRectF(QPointF(std::min(bounds_.left(), rb.xLo), std::min(bounds_.top(), rb.yLo)),
                         QPointF(std::max(bounds_.right(), rb.xHi), std::max(bounds_.bottom(), rb.yHi)));
    }
    if (c && bounds_.isValid() && (c->amplitude > bounds_.right() || c->amplitude < bounds_.left()))
        bounds_ = bounds_.united(QRectF(QPointF(c->amplitude, c->amplitude), QSizeF(1e-9, 1e-9)));
}

QRectF IterationMapView::dataBounds() const { return bounds_; }

}  // namespace stickslip::ui
