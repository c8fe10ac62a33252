// ui/output/figures.h: the paper's figures from the explorer's own views (Figs. 1, 2, 4–6) and from
// plots of several parameter sets at once (Fig. 3, Figs. 7–9), all painted through the export path.
//
// Notation: the pictures write it as the views do, rich text with <sub> in legends
// (x<sub>i+1</sub>, F<sub>s</sub>) and Unicode subscripts in plain titles (xᵢ₊₁, S₁); the
// captions (plain text files) use the parameter table's plain symbols throughout (K_p, F_s,
// x_{i+1}, S_1, a_0) with Unicode for the operators and Greek letters (→, ≤, ±, −, ², α).
#include "ui/output/figures.h"

#include "ui/compute/compute_worker.h"
#include "ui/persist/file_writer.h"
#include "ui/style/style.h"
#include "ui/views/frame/plot_view.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"

#include "core/friction.h"
#include "core/friction_curve.h"
#include "core/presets.h"

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_renderer.h>
#include <qwt_scale_draw.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPainter>
#include <QTextDocument>
#include <QTemporaryFile>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

namespace stickslip::ui {

namespace {

QString num(double v, int digits = 3) {
    if (std::isinf(v)) return v > 0 ? QStringLiteral("\u221E") : QStringLiteral("\u2212\u221E");
    QString s = QString::number(v, 'g', digits);
    if (s.startsWith(QLatin1Char('-'))) s.replace(0, 1, QChar(0x2212));
    return s;
}

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

// The parameters of a run in the paper's symbols, for captions.
QString parameterLines(const Parameters& p) {
    QString control = p.control == Control::PID
                          ? QStringLiteral("PID: K_p = %1 N/m, K_i = %2 N/(m\u00B7s), K_d = %3 N\u00B7s/m")
                                .arg(num(p.Kp), num(p.Ki), num(p.Kd))
                          : QStringLiteral("PD: K_p = %1 N/m, K_d = %2 N\u00B7s/m").arg(num(p.Kp), num(p.Kd));
    return QStringLiteral("Plant: m = %1 kg, F_s = %2 N, F_k = %3 N, b = %4 N\u00B7s/m, v_0 = %5 m/s\n"
                          "Slip law: %6; %7 (\u03B1 = %8 m/s)\n"
                          "Control: %9\n")
        .arg(num(p.m), num(p.Fs), num(p.Fk), num(p.b), num(p.v0), qs(title(p.law)),
             qs(title(p.formulation)), num(p.alpha), control);
}

QString runLines(const SimulationOptions& o, const State& z0) {
    return QStringLiteral("Run: y(0) = %1 m\u00B7s, x(0) = %2 m, v(0) = %3 m/s, t_end = %4 s, %5\n")
        .arg(num(z0[0]), num(z0[1]), num(z0[2]), num(o.tEnd), qs(title(o.integrator)));
}

// Tick labels as the views write them: a true minus sign, no exponent noise.
class NumberScaleDraw : public QwtScaleDraw {
public:
    QwtText label(double value) const override {
        if (qFuzzyCompare(value + 1.0, 1.0)) value = 0.0;
        return QwtText(PlotView::num(value, 6));
    }
};

// A title for a plot item: rich text when it has tags (x<sub>i</sub>), else plain.
QwtText itemText(const QString& text) {
    return QwtText(text, Qt::mightBeRichText(text) ? QwtText::RichText : QwtText::PlainText);
}

QFont pointFont(int pointSize, bool bold = false) {
    QFont f;
    f.setPointSize(pointSize);
    f.setBold(bold);
    return f;
}

// A figure drawn by one of the explorer's views: the frame-only reference is the same view given
// the scene without its trajectories.
class ViewFigure : public PaperFigure {
public:
    // `playhead`: the time the mechanism and the loop show (NaN: none, for the portraits).
    ViewFigure(QString name, QString caption, const QString& viewName, ScenePtr scene,
               double playhead = std::numeric_limits<double>::quiet_NaN())
        : name_(std::move(name)), caption_(std::move(caption)) {
        full_.reset(createView(viewName));
        frame_.reset(createView(viewName));
        full_->resize(paperFigureSize());
        frame_->resize(paperFigureSize());
        full_->setPlayhead(playhead);
        frame_->setPlayhead(playhead);
        full_->setScene(scene);
        auto empty = std::make_shared<Scene>(*scene);
        empty->main = std::make_shared<const Trajectory>();
        empty->launched.clear();
        empty->launchedStarts.clear();
        frame_->setScene(empty);
    }
    QString name() const override { return name_; }
    QString caption() const override { return caption_; }
    PaintFunction painting(FigureContent content) const override {
        const View* view = content == FigureContent::Full ? full_.get() : frame_.get();
        return [view](QPainter* painter, const QRectF& target, int dpi) {
            view->paint(painter, target, double(dpi));
        };
    }

private:
    QString name_, caption_;
    std::unique_ptr<View> full_, frame_;
};

// A figure of several parameter sets on one Qwt plot, built twice: with its data and without.
class PlotFigure : public PaperFigure {
public:
    using Build = std::function<void(QwtPlot* plot, bool withData)>;
    PlotFigure(QString name, QString caption, const QString& title, const QString& xTitle,
               const QString& yTitle, const Build& build)
        : name_(std::move(name)), caption_(std::move(caption)) {
        full_ = makePlot(title, xTitle, yTitle);
        frame_ = makePlot(title, xTitle, yTitle);
        build(full_.get(), true);
        build(frame_.get(), false);
        for (QwtPlot* p : {full_.get(), frame_.get()}) {
            p->resize(paperFigureSize());
            p->replot();
        }
    }
    QString name() const override { return name_; }
    QString caption() const override { return caption_; }
    PaintFunction painting(FigureContent content) const override {
        QwtPlot* plot = content == FigureContent::Full ? full_.get() : frame_.get();
        return [plot](QPainter* painter, const QRectF& target, int) {
            QwtPlotRenderer renderer;
            renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
            renderer.render(plot, painter, target);
        };
    }

private:
    static std::unique_ptr<QwtPlot> makePlot(const QString& title, const QString& xTitle,
                                             const QString& yTitle) {
        auto plot = std::make_unique<QwtPlot>();
        QwtText t(title);
        t.setFont(pointFont(style::titlePointSize + 3, true));
        plot->setTitle(t);
        plot->setCanvasBackground(style::background());
        QPalette palette = plot->palette();
        palette.setColor(QPalette::Window, style::background());
        palette.setColor(QPalette::WindowText, style::ink());
        palette.setColor(QPalette::Text, style::ink());
        plot->setPalette(palette);
        plot->setAutoFillBackground(true);
        plot->setAutoReplot(false);
        plot->setContentsMargins(8, 8, 16, 8);
        if (auto* canvas = qobject_cast<QwtPlotCanvas*>(plot->canvas())) {
            canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
            canvas->setLineWidth(1);
        }
        for (auto [axis, text] : {std::pair{QwtAxis::XBottom, xTitle}, std::pair{QwtAxis::YLeft, yTitle}}) {
            QwtText at = itemText(text);
            at.setFont(pointFont(style::axisTitlePointSize));
            plot->setAxisTitle(axis, at);
            plot->setAxisFont(axis, pointFont(style::axisLabelPointSize));
            plot->setAxisScaleDraw(axis, new NumberScaleDraw());
        }
        auto* grid = new QwtPlotGrid();
        grid->setMajorPen(QPen(style::grid(), 1.0));
        grid->enableXMin(false);
        grid->enableYMin(false);
        grid->attach(plot.get());
        auto* legend = new QwtPlotLegendItem();
        legend->setAlignmentInCanvas(Qt::AlignTop | Qt::AlignLeft);
        legend->setFont(pointFont(style::legendPointSize + 1));
        legend->setBackgroundBrush(style::panel(230));
        legend->setBorderPen(QPen(style::frame()));
        legend->setTextPen(QPen(style::ink()));
        legend->setBorderRadius(3);
        legend->setMargin(6);
        legend->setMaxColumns(1);
        legend->setZ(100);
        legend->attach(plot.get());
        return plot;
    }

    QString name_, caption_;
    std::unique_ptr<QwtPlot> full_, frame_;
};

QwtPlotCurve* lineCurve(QwtPlot* plot, const QString& title, const QPen& pen,
                        const QVector<QPointF>& points, bool inLegend = true) {
    auto* c = new QwtPlotCurve(itemText(title));
    c->setPen(pen);
    c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    c->setSamples(points);
    c->setItemAttribute(QwtPlotItem::Legend, inLegend);
    c->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    c->attach(plot);
    return c;
}

QwtSymbol::Style seriesSymbol(int i) {
    static const QwtSymbol::Style symbols[] = {QwtSymbol::Ellipse, QwtSymbol::Rect, QwtSymbol::Triangle};
    return symbols[i % 3];
}

std::unique_ptr<PaperFigure> frictionLawsFigure() {
    Parameters base;  // Table 2
    base.b = 1.0;     // a little viscous friction, so Coulomb's line is not the F_s level
    QString caption = QStringLiteral(
        "Fig. 3. The slipping force F_slip(v) of the three classes of eq. (7) on one plot: Coulomb "
        "(F_s sgn v + b v), stiction (F_k sgn v + b v) and exponential (F_k + (F_s \u2212 F_k) "
        "exp(\u2212|v|/v_0)) sgn v + b v. The dashed lines are the static levels \u00B1F_s; at v = 0 "
        "the sticking force takes any value in [\u2212F_s, F_s] (eq. 4, the vertical segment).\n");
    caption += parameterLines(base);
    auto build = [base](QwtPlot* plot, bool withData) {
        // One velocity range for all three: the widest the friction-law view would show.
        double V = 0.5;
        for (SlipLaw law : {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential}) {
            Parameters p = base;
            p.law = law;
            V = std::max(V, frictionCurve(p, 0.0).velocityRange);
        }
        constexpr int samples = 600;
        struct Curve {
            SlipLaw law;
            std::vector<double> v, force;
        };
        std::vector<Curve> curves;
        double fMax = base.Fs;
        for (SlipLaw law : {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential}) {
            Parameters p = base;
            p.law = law;
            Curve c{law, {}, {}};
            for (int k = 0; k <= samples; ++k) {
                const double v = V * k / samples;
                c.v.push_back(v);
                c.force.push_back(slipForcePositive(p, v));  // eq. (7), v -> 0+ at k = 0
                fMax = std::max(fMax, std::abs(c.force.back()));
            }
            curves.push_back(std::move(c));
        }
        plot->setAxisScale(QwtAxis::XBottom, -V, V);
        plot->setAxisScale(QwtAxis::YLeft, -1.25 * fMax, 1.25 * fMax);
        for (double level : {base.Fs, -base.Fs}) {
            auto* m = new QwtPlotMarker();
            m->setLineStyle(QwtPlotMarker::HLine);
            m->setYValue(level);
            m->setLinePen(QPen(style::staticLevel(), 1.5, Qt::DashLine));
            m->attach(plot);
        }
        lineCurve(plot, QStringLiteral("\u00B1F<sub>s</sub> (static level)"),
                  QPen(style::staticLevel(), 1.5, Qt::DashLine), {}, true);
        if (!withData) return;
        lineCurve(plot, QStringLiteral("stick: F \u2208 [\u2212F<sub>s</sub>, F<sub>s</sub>] at v = 0 (eq. 4)"),
                  QPen(style::modeColor(Mode::Stick), 4.0 * style::lineScale()), {QPointF(0, -base.Fs), QPointF(0, base.Fs)});
        int i = 0;
        for (const Curve& c : curves) {
            const QPen pen(style::seriesColor(i), (style::trajectoryPenWidth + 0.5) * style::lineScale(),
                           i == 2 ? Qt::DashLine : Qt::SolidLine);
            QVector<QPointF> pos, neg;
            for (std::size_t k = 0; k < c.v.size(); ++k) {
                pos.push_back(QPointF(c.v[k], c.force[k]));
                neg.push_back(QPointF(-c.v[k], -c.force[k]));  // F_slip is odd in v
            }
            lineCurve(plot, qs(title(c.law)), pen, pos, true);
            lineCurve(plot, QString(), pen, neg, false);
            ++i;
        }
    };
    return std::make_unique<PlotFigure>(QStringLiteral("fig3-friction-laws"), caption,
                                        QStringLiteral("Fig. 3: the three classes of friction law"),
                                        QStringLiteral("velocity v (m/s)"),
                                        QStringLiteral("friction force F<sub>slip</sub> (N)"), build);
}

ScenePtr sceneOf(const Preset& preset, const std::vector<State>& launched) {
    ComputeRequest request;
    request.parameters = preset.parameters;
    request.simulation = preset.simulation;
    request.initialState = preset.initialState;
    request.launchedStarts = launched;
    request.mapThreads = 2;
    request.generation = 1;
    return computeScene(request);
}

std::unique_ptr<PaperFigure> viewFigure(const QString& name, const QString& what, const char* presetName,
                                        const QString& view, const std::vector<State>& launched,
                                        double playhead = std::numeric_limits<double>::quiet_NaN()) {
    const Preset* preset = findPreset(presetName);
    if (!preset) return nullptr;
    ScenePtr scene = sceneOf(*preset, launched);
    if (!scene) return nullptr;
    QString caption = what + QLatin1Char('\n') + parameterLines(preset->parameters) +
                      runLines(preset->simulation, preset->initialState);
    if (!launched.empty()) {
        QStringList starts;
        for (const State& z : launched)
            starts << QStringLiteral("(%1, %2, %3)").arg(num(z[0]), num(z[1]), num(z[2]));
        caption += QStringLiteral("Further starts (y, x, v): %1\n").arg(starts.join(QStringLiteral(", ")));
    }
    if (playhead == playhead) caption += QStringLiteral("Shown at t = %1 s\n").arg(num(playhead));
    caption += QStringLiteral("Preset: %1\n").arg(QLatin1String(presetName));
    return std::make_unique<ViewFigure>(name, caption, view, scene, playhead);
}

// Whether the fit's fixed point is a limit cycle: the map itself has a stable fixed point there.
// On the Coulomb law (Table 3) the fits cross the diagonal at a few millimetres, below the
// computed range, where the map has no fixed point of its own: the step noise of the fixed-step
// map on the Karnopp band (the ideal model's fits cross at 0), not a cycle.
bool fitFixedPointIsCycle(const MapResult& r) {
    if (!r.fitFixed.found) return false;
    const double near = std::max(std::isfinite(r.fitFixed.epsilon) ? r.fitFixed.epsilon : 0.0, 0.05 * r.fitFixed.x);
    return std::any_of(r.fixedPoints.begin(), r.fixedPoints.end(), [&](const FixedPoint& f) {
        return f.stable && !f.jump && std::abs(f.x - r.fitFixed.x) <= near;
    });
}

std::unique_ptr<PaperFigure> mapsFigure(int table, const PaperFigureData& data) {
    std::vector<const RecomputedCase*> cases;
    for (const RecomputedCase& c : data.cases)
        if (c.paper.table == table) cases.push_back(&c);
    if (cases.empty()) return nullptr;
    const SlipLaw law = cases.front()->paper.law;
    const int figure = table + 4;  // Table 3 → Fig. 7, 4 → 8, 5 → 9
    const QString lawName = qs(title(law));
    // In a sentence the law is lower case, but Coulomb is a name.
    const QString inSentence = law == SlipLaw::Coulomb ? lawName : lawName.left(1).toLower() + lawName.mid(1);
    // The parameter set of a column: plain for the caption, rich text for the legend.
    auto setLabel = [table](const PaperCase& p, bool rich) {
        const QString v0 = rich ? QStringLiteral("v<sub>0</sub>") : QStringLiteral("v_0");
        return table == 5 ? QStringLiteral("b = %1 N\u00B7s/m, %2 = %3 m/s").arg(num(p.b), v0, num(p.v0))
                          : QStringLiteral("b = %1 N\u00B7s/m").arg(num(p.b));
    };
    QString caption = QStringLiteral(
                          "Fig. %1. Iteration maps x_i \u2192 x_{i+1} of the %2 law (x_i in S_1 mapped to "
                          "the next x in S_1) for the three parameter sets of Table %3, each with its "
                          "quadratic fit x_{i+1} = a_0 + a_1 x_i + a_2 x_i\u00B2, and the diagonal "
                          "x_{i+1} = x_i: where a fit crosses it beside a fixed point of the map itself is "
                          "the fixed point x, a limit cycle of that amplitude.\n")
                          .arg(figure).arg(inSentence).arg(table);
    caption += parameterLines(cases.front()->paper.parameters());
    caption += QStringLiteral("Map: Karnopp band, RK4, h = 10\u207B\u00B3 s, 36 starting points\n");
    for (const RecomputedCase* c : cases) {
        const MapResult& r = c->karnopp;
        QString fixed = QStringLiteral("no fixed point of the fit");
        if (r.fitFixed.found && fitFixedPointIsCycle(r))
            fixed = QStringLiteral("fixed point x = %1 m").arg(num(r.fitFixed.x, 4));
        else if (r.fitFixed.found)
            fixed = QStringLiteral("the fit's fixed point x = %1 m is step noise of the fixed-step map, not a limit "
                                   "cycle: the map itself has no fixed point there")
                        .arg(num(r.fitFixed.x, 4));
        caption += QStringLiteral("%1: a_0 = %2, a_1 = %3, a_2 = %4, %5 "
                                  "(paper: a_0 = %6, a_1 = %7, a_2 = %8, x = %9 m)\n")
                       .arg(setLabel(c->paper, false), r.fit.valid ? num(r.fit.a0, 4) : QStringLiteral("\u2013"),
                            r.fit.valid ? num(r.fit.a1, 4) : QStringLiteral("\u2013"),
                            r.fit.valid ? num(r.fit.a2, 4) : QStringLiteral("\u2013"), fixed,
                            num(c->paper.a0, 3), num(c->paper.a1, 3), num(c->paper.a2, 3), num(c->paper.x, 3));
    }
    auto build = [cases, setLabel](QwtPlot* plot, bool withData) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const RecomputedCase* c : cases)
            for (const MapPoint& p : c->karnopp.points)
                if (p.returned) {
                    lo = std::min({lo, p.x, p.next});
                    hi = std::max({hi, p.x, p.next});
                }
        if (!(lo < hi)) lo = 0.0, hi = 0.5;
        const double pad = 0.05 * (hi - lo);
        lo = std::max(0.0, lo - pad);
        hi += pad;
        plot->setAxisScale(QwtAxis::XBottom, lo, hi);
        plot->setAxisScale(QwtAxis::YLeft, lo, hi);
        lineCurve(plot, QStringLiteral("diagonal x<sub>i+1</sub> = x<sub>i</sub>"),
                  QPen(style::diagonal(), 1.5, Qt::DashLine), {QPointF(lo, lo), QPointF(hi, hi)});
        if (!withData) return;
        int i = 0;
        for (const RecomputedCase* c : cases) {
            const MapResult& r = c->karnopp;
            const QColor colour = style::seriesColor(i);
            QVector<QPointF> pts;
            double xLo = hi, xHi = lo;
            for (const MapPoint& p : r.points)
                if (p.returned) {
                    pts.push_back(QPointF(p.x, p.next));
                    xLo = std::min(xLo, p.x);
                    xHi = std::max(xHi, p.x);
                }
            // The fit's fixed point as what it is: a cycle's amplitude, or the step noise of the
            // fixed-step map where the map has no fixed point (Table 3).
            QString label = setLabel(c->paper, true);
            if (fitFixedPointIsCycle(r))
                label += QStringLiteral(": cycle, x = %1 m").arg(num(r.fitFixed.x, 3));
            else if (r.fitFixed.found)
                label += QStringLiteral(": no cycle (the fit's x = %1 m is step noise)").arg(num(r.fitFixed.x, 2));
            else
                label += QStringLiteral(": no cycle");
            auto* points = new QwtPlotCurve(itemText(label));
            points->setStyle(QwtPlotCurve::NoCurve);
            points->setSymbol(new QwtSymbol(seriesSymbol(i), QBrush(colour), QPen(colour.darker(130), 1.0), QSize(9, 9)));
            points->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
            points->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
            points->setPen(QPen(colour, style::trajectoryPenWidth * style::lineScale()));
            points->setSamples(pts);
            points->setZ(20);
            points->attach(plot);
            if (r.fit.valid && xLo < xHi) {
                QVector<QPointF> fit;
                for (int k = 0; k <= 100; ++k) {
                    const double s = xLo + (xHi - xLo) * k / 100.0;
                    fit.push_back(QPointF(s, r.fit(s)));
                }
                lineCurve(plot, QString(), QPen(colour, style::trajectoryPenWidth * style::lineScale()), fit, false)->setZ(15);
            }
            if (r.fitFixed.found) {
                auto* m = new QwtPlotMarker();
                m->setValue(r.fitFixed.x, r.fitFixed.x);
                m->setSymbol(new QwtSymbol(QwtSymbol::Diamond, QBrush(style::equilibriumSet()),
                                           QPen(style::background(), 1.0), QSize(13, 13)));
                m->setZ(30);
                m->attach(plot);
            }
            ++i;
        }
    };
    const QString titleText = QStringLiteral("Fig. %1: iteration maps x\u1D62 \u2192 x\u1D62\u208A\u2081, %2 (Table %3)")
                                  .arg(figure).arg(lawName).arg(table);
    const QString names[] = {QStringLiteral("fig7-coulomb-maps"), QStringLiteral("fig8-stiction-maps"),
                             QStringLiteral("fig9-exponential-maps")};
    return std::make_unique<PlotFigure>(names[table - 3], caption, titleText,
                                        QStringLiteral("x\u1D62 (m)"), QStringLiteral("x\u1D62\u208A\u2081 (m)"), build);
}

QString md(double v, int digits) { return num(v, digits).replace(QChar(0x2212), QLatin1Char('-')); }

}  // namespace

QStringList paperFigureNames() {
    return {QStringLiteral("fig1-mechanism"),      QStringLiteral("fig2-loop"),
            QStringLiteral("fig3-friction-laws"),  QStringLiteral("fig4-pd-portrait"),
            QStringLiteral("fig5-sticking-band"),  QStringLiteral("fig6-pid-trajectory"),
            QStringLiteral("fig7-coulomb-maps"),   QStringLiteral("fig8-stiction-maps"),
            QStringLiteral("fig9-exponential-maps")};
}

PaperFigureData computePaperFigureData(const CancelToken& cancel) { return {recomputeTables(cancel)}; }

std::unique_ptr<PaperFigure> makePaperFigure(const QString& name, const PaperFigureData& data) {
    // The moment shown: stuck beside the target, the control force held by friction below F_s.
    constexpr double mechanismTime = 0.6;
    if (name == QLatin1String("fig1-mechanism"))
        return viewFigure(name,
                          QStringLiteral("Fig. 1. The mechanism: the block on its surface, displaced by x "
                                         "from the target x_d = 0, the control force u and the friction "
                                         "force F_d as arrows to one scale, the static level F_s the "
                                         "friction cannot exceed while stuck, the mode by colour."),
                          "fig6-pid", QStringLiteral("mechanism"), {}, mechanismTime);
    if (name == QLatin1String("fig2-loop"))
        return viewFigure(name,
                          QStringLiteral("Fig. 2. The loop: the PID regulator u = \u2212(K_i y + K_p x + K_d v) "
                                         "(eq. 5) acting on the block m v\u2032 = u \u2212 F_d through the friction "
                                         "F_d, with each signal's value at the time shown."),
                          "fig6-pid", QStringLiteral("loop"), {}, mechanismTime);
    if (name == QLatin1String("fig3-friction-laws")) return frictionLawsFigure();
    if (name == QLatin1String("fig4-pd-portrait"))
        return viewFigure(name,
                          QStringLiteral("Fig. 4. PD control: trajectories in the (x, v) plane from "
                                         "several starts spiral clockwise into the equilibrium set "
                                         "E_PD = {v = 0, |x| \u2264 F_s/K_p} (eq. 8) and stop on it."),
                          "fig4-pd", QStringLiteral("phase-xv"),
                          {State(0, -3.0, 0), State(0, 1.5, 2.0), State(0, -1.0, -3.0)});
    if (name == QLatin1String("fig5-sticking-band"))
        return viewFigure(name,
                          QStringLiteral("Fig. 5. PID control, the (y, x) plane: the sticking band "
                                         "S = {y_L \u2264 y + (K_p/K_i) x \u2264 y_H} (eq. 10) with its "
                                         "halves S_1 (x > 0) and S_2 (x < 0), the set E_PID = {x = v = 0, "
                                         "|y| \u2264 F_s/K_i} (eq. 9) and the trajectory through them."),
                          "fig6-pid", QStringLiteral("sticking-plane"), {});
    if (name == QLatin1String("fig6-pid-trajectory"))
        return viewFigure(name,
                          QStringLiteral("Fig. 6. PID control with stiction: the trajectory in "
                                         "(y, x, v), coloured by mode, sticks on both sides of the "
                                         "origin (in S_1 and in S_2) and does not settle."),
                          "fig6-pid", QStringLiteral("phase-3d"), {});
    if (name == QLatin1String("fig7-coulomb-maps")) return mapsFigure(3, data);
    if (name == QLatin1String("fig8-stiction-maps")) return mapsFigure(4, data);
    if (name == QLatin1String("fig9-exponential-maps")) return mapsFigure(5, data);
    return nullptr;
}

QString paperTablesMarkdown(const PaperFigureData& data) {
    QString out;
    QTextStream s(&out);
    s << "# The paper's tables recomputed\n\n"
         "Table 2 parameters unless a column says otherwise. Maps: Karnopp band (alpha = 1e-3 m/s), "
         "RK4, h = 1e-3 s, 36 starting points, as the paper; the ideal formulation beside it.\n\n";
    s << "## Table 1: is F_slip in the set U of eq. (11)?\n\n"
         "| slip law | paper | computed | v* (m/s) |\n|---|---|---|---|\n";
    for (const Table1Row& row : table1()) {
        const auto inU = [](bool in) { return in ? "in U" : "not in U"; };
        s << "| " << qs(title(row.law)) << " | " << inU(row.paperInU) << " | " << inU(row.computed.inU)
          << " | "
          << (!row.computed.inU ? QStringLiteral("-")
                                : std::isinf(row.computed.vStar) ? QStringLiteral("inf")
                                                                 : md(row.computed.vStar, 4))
          << " |\n";
    }
    for (int table : {3, 4, 5}) {
        s << "\n## Table " << table << ": fit x_{i+1} = a0 + a1 x_i + a2 x_i^2 and fixed point x +/- eps\n\n"
          << "| b (N s/m) | v0 (m/s) | source | a0 | a1 | a2 | x (m) | eps (m) | map's own fixed points (m) |\n"
          << "|---|---|---|---|---|---|---|---|---|\n";
        for (const RecomputedCase& c : data.cases) {
            if (c.paper.table != table) continue;
            const PaperCase& p = c.paper;
            s << "| " << md(p.b, 3) << " | " << md(p.v0, 3) << " | paper | " << md(p.a0, 3) << " | "
              << md(p.a1, 3) << " | " << md(p.a2, 3) << " | " << md(p.x, 3) << " | " << md(p.epsilon, 3)
              << " | |\n";
            for (const auto& [source, r] : {std::pair<const char*, const MapResult*>{"Karnopp band", &c.karnopp},
                                            std::pair<const char*, const MapResult*>{"ideal", &c.ideal}}) {
                const auto orDash = [](bool ok, double v, int d) { return ok ? md(v, d) : QStringLiteral("-"); };
                QStringList fixed;
                for (const FixedPoint& f : r->fixedPoints)
                    fixed << md(f.x, 4) + (f.stable ? QStringLiteral(" stable") : QStringLiteral(" unstable"));
                s << "| | | " << source << " | " << orDash(r->fit.valid, r->fit.a0, 4) << " | "
                  << orDash(r->fit.valid, r->fit.a1, 4) << " | " << orDash(r->fit.valid, r->fit.a2, 4) << " | "
                  << orDash(r->fitFixed.found, r->fitFixed.x, 4) << " | "
                  << orDash(r->fitFixed.found, r->fitFixed.epsilon, 3) << " | "
                  << (fixed.isEmpty() ? QStringLiteral("none") : fixed.join(QStringLiteral("; "))) << " |\n";
            }
        }
    }
    return out;
}

bool preparePaperFiguresDir(const QString& dir, QString* error) {
    auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    const QFileInfo info(dir);
    if (info.exists() && !info.isDir()) return fail(QStringLiteral("'%1' is not a folder").arg(dir));
    if (!QDir().mkpath(dir)) return fail(QStringLiteral("cannot create the folder '%1'").arg(dir));
    QTemporaryFile probe(QDir(dir).filePath(QStringLiteral(".write-test-XXXXXX")));
    if (!probe.open()) return fail(QStringLiteral("the folder '%1' is not writable").arg(dir));
    return true;
}

bool exportPaperFigures(const QString& dir, const QStringList& formats, QSize sizePx, int dpi,
                        QString* error, QStringList* written) {
    auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    for (const QString& f : formats)
        if (!supportedExportSuffixes().contains(f))
            return fail(QStringLiteral("unsupported figure format '%1' (expected png, svg or pdf)").arg(f));
    if (!preparePaperFiguresDir(dir, error)) return false;
    const QDir out(dir);

    auto writeText = [&](const QString& fileName, const QString& text) {
        QString why;
        if (!writeFileAtomically(out.filePath(fileName), text.toUtf8(), files::Durability::Fast,
                                 files::SpecialFiles::WriteInPlace, &why))
            return fail(why);
        if (written) *written << out.filePath(fileName);
        return true;
    };

    const PaperFigureData data = computePaperFigureData();
    for (const QString& name : paperFigureNames()) {
        const std::unique_ptr<PaperFigure> figure = makePaperFigure(name, data);
        if (!figure) return fail(QStringLiteral("figure %1 could not be computed").arg(name));
        for (const QString& format : formats) {
            const QString file = out.filePath(name + QLatin1Char('.') + format);
            QString why;
            if (!exportPainting(figure->painting(), file, sizePx, dpi, &why, name)) return fail(why);
            if (written) *written << file;
        }
        if (!writeText(name + QStringLiteral(".txt"), figure->caption())) return false;
    }
    return writeText(QStringLiteral("tables.md"), paperTablesMarkdown(data));
}

}  // namespace stickslip::ui
