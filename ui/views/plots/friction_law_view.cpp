#include "ui/views/plots/friction_law_view.h"

#include "ui/style/style.h"
#include "ui/views/items/cycle_overlay.h"
#include "ui/views/items/plot_items.h"

#include "core/playback.h"


#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

namespace {
enum TextBoxId { Verdict = 1 };

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

// "c0 + c1 v" with the numbers of the parameters, dropping a zero viscous term.
QString linearPart(double c0, double b) {
    QString s = PlotView::num(c0);
    if (b != 0.0) s += QStringLiteral(" + %1 v").arg(PlotView::num(b));
    return s;
}

QString lawFormula(const Parameters& p) {
    using V = PlotView;
    switch (p.law) {
    case SlipLaw::Coulomb:
        return QStringLiteral("F<sub>slip</sub>(v) = F<sub>s</sub> + b v = %1").arg(linearPart(p.Fs, p.b));
    case SlipLaw::Stiction:
        return QStringLiteral("F<sub>slip</sub>(v) = F<sub>k</sub> + b v = %1").arg(linearPart(p.Fk, p.b));
    case SlipLaw::Exponential:
        return QStringLiteral("F<sub>slip</sub>(v) = F<sub>k</sub> + (F<sub>s</sub> − F<sub>k</sub>) "
                              "e<sup>−v/v<sub>0</sub></sup> + b v, v<sub>0</sub> = %1 m/s")
            .arg(V::num(p.v0));
    }
    return {};
}

QwtPlotMarker* makeVLine(QwtPlot* plot) {
    auto* m = new QwtPlotMarker();
    m->setLineStyle(QwtPlotMarker::VLine);
    m->setLinePen(QPen(style::subtleInk(), 1.5, Qt::DotLine));
    m->setLabelAlignment(Qt::AlignTop | Qt::AlignRight);
    m->setLabelOrientation(Qt::Horizontal);
    m->setZ(9);
    m->attach(plot);
    return m;
}
}  // namespace

FrictionLawView::FrictionLawView(QWidget* parent) : PlotView(parent) {
    setAxisTitles(QStringLiteral("v (m/s)"), QStringLiteral("F (N)"));

    addModeLegend(plot());

    // The Karnopp band |v| <= alpha: Qwt's zone item, a few pixels wide however small alpha is.
    alpha_ = new BandZoneItem(QStringLiteral("|v| ≤ α"));
    QColor fill = style::diagonal();
    fill.setAlpha(70);
    alpha_->setBrush(fill);
    alpha_->setPen(QPen(style::diagonal(), 1.0));
    alpha_->setMinPixelWidth(8.0);
    alpha_->attach(plot());

    // The static levels ±F_s: Qwt's own horizontal line markers.
    QPen levelPen(style::staticLevel(), style::plotPenWidth(2.0), Qt::DashLine);
    staticUp_ = new QwtPlotMarker(QwtText(QStringLiteral("±F<sub>s</sub> (static level)"), QwtText::RichText));
    staticDown_ = new QwtPlotMarker();
    for (QwtPlotMarker* m : {staticUp_, staticDown_}) {
        m->setLineStyle(QwtPlotMarker::HLine);
        m->setLinePen(levelPen);
        m->setZ(8);
        m->setLegendIconSize(legendIconSize());
        m->attach(plot());
    }
    staticUp_->setItemAttribute(QwtPlotItem::Legend, true);

    QPen stickPen(style::modeColor(Mode::Stick), style::plotPenWidth(style::equilibriumPenWidth + 1.0));
    stickPen.setCapStyle(Qt::FlatCap);
    stick_ = addCurve(plot(), QString(), stickPen, 15);

    // The two branches in the colours of the modes they belong to (slip+ is v > 0).
    positive_ = addCurve(plot(), QString(), QPen(style::modeColor(Mode::SlipPositive), style::plotPenWidth(3.0)), 20);
    negative_ = addCurve(plot(), QString(), QPen(style::modeColor(Mode::SlipNegative), style::plotPenWidth(3.0)), 20);
    referencePositive_ = addCurve(
        plot(), QString(), overlay::referencePen(overlay::referenceColor(Mode::SlipPositive), 2.5), 18);
    referenceNegative_ = addCurve(
        plot(), QString(), overlay::referencePen(overlay::referenceColor(Mode::SlipNegative), 2.5), 18);
    setItemShown(referencePositive_, false);
    setItemShown(referenceNegative_, false);

    stickLabel_ = new QwtPlotMarker();
    stickLabel_->setLineStyle(QwtPlotMarker::NoLine);
    stickLabel_->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);
    stickLabel_->setSpacing(10);
    stickLabel_->setZ(36);
    stickLabel_->attach(plot());

    vStarPos_ = makeVLine(plot());
    vStarNeg_ = makeVLine(plot());

    setTrackerFormat([](QPointF p) {
        return QStringLiteral("v = %1 m/s, F = %2 N").arg(num(p.x()), num(p.y()));
    });
}

QString FrictionLawView::plotTitle(const Scene& scene) const {
    return QStringLiteral("Friction law \u00b7 %1").arg(qs(title(scene.parameters.law)));
}

QString FrictionLawView::plotDetails(const Scene& scene) const {
    return lawFormula(scene.parameters) +
           QStringLiteral(" (v &gt; 0; odd in v). Stuck (eq. 4): F<sub>d</sub> = F<sub>stick</sub>, any "
                          "value in [−F<sub>s</sub>, F<sub>s</sub>]; Karnopp's band drawn a few pixels "
                          "wide however small α is.");
}

void FrictionLawView::updatePlayhead(const Scene& scene) {
    if (!playhead_) {
        playhead_ = addPlayheadMarker(plot());
        addToPlayheadLayer(playhead_);
    }
    const std::optional<PlaybackSample> s = hasPlayhead() ? sampleAt(*scene.main, playhead()) : std::nullopt;
    if (!s) {
        playhead_->setVisible(false);
        return;
    }
    placePlayheadMarker(playhead_, QPointF(s->z[2], s->friction), s->mode);
}

void FrictionLawView::updateItems(const Scene& scene) {
    const Parameters& p = scene.parameters;
    const FrictionCurve& curve = scene.friction;
    const double V = curve.velocityRange;
    const double fMax = curve.forceMax;

    QVector<QPointF> pos, neg;
    pos.reserve(int(curve.v.size()));
    neg.reserve(int(curve.v.size()));
    for (std::size_t i = 0; i < curve.v.size(); ++i) {
        pos.append(QPointF(curve.v[i], curve.force[i]));
        neg.append(QPointF(-curve.v[i], -curve.force[i]));
    }
    positive_->setSamples(pos);
    negative_->setSamples(neg);
    if (scene.reference) {
        const FrictionCurve& rc = scene.reference->friction;
        QVector<QPointF> rp, rn;
        for (std::size_t i = 0; i < rc.v.size(); ++i) {
            rp.append(QPointF(rc.v[i], rc.force[i]));
            rn.append(QPointF(-rc.v[i], -rc.force[i]));
        }
        referencePositive_->setSamples(rp);
        referenceNegative_->setSamples(rn);
        referencePositive_->setTitle(QwtText(overlay::referenceLegend(scene), QwtText::PlainText));
    }
    setItemShown(referencePositive_, bool(scene.reference));
    referenceNegative_->setVisible(bool(scene.reference));

    setPoints(stick_, {QPointF(0.0, -p.Fs), QPointF(0.0, p.Fs)});
    {
        QwtText t(QStringLiteral("stuck: any F<sub>d</sub> in [−F<sub>s</sub>, F<sub>s</sub>]"),
                  QwtText::RichText);
        QFont f = font();
        f.setPointSize(style::points(style::axisLabelPointSize));
        t.setFont(f);
        t.setColor(style::legibleOn(style::background(), style::modeColor(Mode::Stick)));
        t.setBackgroundBrush(style::panel(200));
        stickLabel_->setLabel(t);
        stickLabel_->setValue(0.0, -0.45 * p.Fs);
    }
    staticUp_->setYValue(p.Fs);
    staticDown_->setYValue(-p.Fs);

    const bool band = p.formulation == Formulation::KarnoppBand;
    alpha_->setInterval(-p.alpha, p.alpha);
    alpha_->setTitle(QwtText(QStringLiteral("|v| ≤ α = %1 m/s (drawn wider)").arg(num(p.alpha)),
                             QwtText::PlainText));
    setItemShown(alpha_, band);

    const SetUVerdict& u = curve.setU;
    const bool dissipative = curve.dissipative;
    const bool showVStar = curve.vStarShown();
    vStarPos_->setVisible(showVStar);
    vStarNeg_->setVisible(showVStar);
    if (showVStar) {
        QwtText label(QStringLiteral("v* = %1 m/s").arg(num(u.vStar)), QwtText::RichText);
        QFont f = font();
        f.setPointSize(style::points(style::axisLabelPointSize));
        label.setFont(f);
        label.setColor(style::ink());
        vStarPos_->setValue(u.vStar, 0.0);
        vStarPos_->setLabel(label);
        vStarPos_->setLabelAlignment(Qt::AlignBottom | Qt::AlignLeft);
        QwtText labelNeg(QStringLiteral("−v*"), QwtText::RichText);
        labelNeg.setFont(f);
        labelNeg.setColor(style::ink());
        vStarNeg_->setValue(-u.vStar, 0.0);
        vStarNeg_->setLabel(labelNeg);
        vStarNeg_->setLabelAlignment(Qt::AlignBottom | Qt::AlignRight);
    }

    QString verdict = lawFormula(p) + QStringLiteral(" &nbsp;(v &gt; 0; odd in v)<br>");
    if (u.inU) {
        verdict += (std::isfinite(u.vStar)
                        ? QStringLiteral("<b>in U</b> (eq. 11): F<sub>slip</sub> &lt; F<sub>s</sub> "
                                         "on (0, v*) with v* = %1 m/s<br>")
                              .arg(num(u.vStar))
                        : QStringLiteral("<b>in U</b> (eq. 11): F<sub>slip</sub> &lt; F<sub>s</sub> "
                                         "for every v &gt; 0 (v* = ∞)<br>")) +
                   QStringLiteral("&nbsp;&nbsp;→ the law drops below the static level: it "
                                  "promotes limit cycles under PID");
    } else {
        verdict += QStringLiteral("<b>not in U</b> (eq. 11): F<sub>slip</sub> ≥ F<sub>s</sub> just "
                                 "above v = 0<br>"
                                 "&nbsp;&nbsp;→ no drop from the static level: no limit cycle "
                                 "expected under PID");
    }
    verdict += QStringLiteral("<br><b>%1</b> (eq. 6): v·F<sub>slip</sub>(v) %2 0 for all v")
                   .arg(dissipative ? QStringLiteral("dissipative") : QStringLiteral("not dissipative"),
                        dissipative ? QStringLiteral("≥") : QStringLiteral("&lt; somewhere, not ≥"));
    // Shorter versions for small plots, and a test that the box covers no curve.
    const QString inU = u.inU ? (std::isfinite(u.vStar)
                                     ? QStringLiteral("<b>in U</b> (eq. 11), v* = %1 m/s").arg(num(u.vStar))
                                     : QStringLiteral("<b>in U</b> (eq. 11), v* = ∞"))
                              : QStringLiteral("<b>not in U</b> (eq. 11)");
    const QString diss = dissipative ? QStringLiteral("<b>dissipative</b> (eq. 6)")
                                     : QStringLiteral("<b>not dissipative</b> (eq. 6)");
    const QString compact =
        inU + (u.inU ? QStringLiteral(": limit cycles under PID") : QStringLiteral(": no limit cycle")) +
        QStringLiteral("<br>") + diss;
    const QString minimal = inU + QStringLiteral(" · ") + diss;
    curvePoints_.clear();
    for (const QVector<QPointF>* branch : {&pos, &neg})
        for (int i = 0; i < branch->size(); i += 4) curvePoints_.push_back((*branch)[i]);
    for (int k = 0; k <= 16; ++k) curvePoints_.emplace_back(0.0, p.Fs * (-1.0 + k / 8.0));
    setTextBox(Verdict, Qt::AlignTop | Qt::AlignLeft, verdict, {compact, minimal},
               [this](const QRectF& box, const QwtScaleMap& xMap, const QwtScaleMap& yMap) {
                   const QRectF r = box.adjusted(-3, -3, 3, 3);
                   for (const QPointF& q : curvePoints_)
                       if (r.contains(xMap.transform(q.x()), yMap.transform(q.y()))) return false;
                   return true;
               });

    // Room above the static level for the verdict box (top left, where no curve runs).
    bounds_ = QRectF(QPointF(-1.04 * V, -1.2 * fMax), QPointF(1.04 * V, 1.85 * fMax));
}

QRectF FrictionLawView::dataBounds() const { return bounds_; }

}  // namespace stickslip::ui
