#include "ui/window/analysis_panel.h"

#include "ui/scene/compare.h"
#include "ui/compute/compute_worker.h"
#include "ui/style/style.h"
#include "ui/views/plots/iteration_map_view.h"

#include "core/display_trajectory.h"


#include <QApplication>
#include <QCoreApplication>
#include <QEvent>
#include <QScrollBar>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

namespace {

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

const QString minus = QStringLiteral("\u2212");

// A colour of the panel's text, made legible on the panel's background (the application's
// palette: a dark desktop theme lightens it).
QString ink(const QColor& c) {
    return style::legibleOn(QApplication::palette().color(QPalette::Window), c).name();
}

QString stabilityColour(Stability s) {
    switch (s) {
    case Stability::Stable: return ink(QColor(0x00, 0x7A, 0x4D));
    case Stability::Marginal: return ink(QColor(0xB3, 0x6B, 0x00));
    case Stability::Unstable: return ink(QColor(0xC0, 0x00, 0x00));
    }
    return ink(Qt::black);
}

QString row(const QString& name, const QString& value) {
    return QStringLiteral("<tr><td style='padding-right:10px'>%1</td><td>%2</td></tr>")
        .arg(name, value);
}

QString eigenvalueList(const LinearAnalysis& analysis) {
    // Round-off (1e-15 beside 3.16) is shown as the 0 it is.
    LinearAnalysis a = analysis;
    double scale = 0.0;
    for (const auto& l : a.eigenvalues) scale = std::max(scale, std::abs(l));
    for (auto& l : a.eigenvalues) {
        const double re = std::abs(l.real()) < 1e-9 * scale ? 0.0 : l.real();
        const double im = std::abs(l.imag()) < 1e-9 * scale ? 0.0 : l.imag();
        l = {re, im};
    }
    QStringList parts;
    for (std::size_t i = 0; i < a.eigenvalues.size(); ++i) {
        const auto& l = a.eigenvalues[i];
        // Conjugate pairs once, as a ± bi.
        if (l.imag() < 0 && i > 0 && std::abs(std::conj(a.eigenvalues[i - 1]) - l) <
                                         1e-9 * (1.0 + std::abs(l)))
            continue;
        if (l.imag() > 0 && i + 1 < a.eigenvalues.size() &&
            std::abs(std::conj(a.eigenvalues[i + 1]) - l) < 1e-9 * (1.0 + std::abs(l))) {
            parts << formatNumber(l.real()) + QStringLiteral(" \u00B1 ") +
                         formatNumber(std::abs(l.imag())) + QStringLiteral("i");
            continue;
        }
        parts << formatEigenvalue(l);
    }
    return parts.join(QStringLiteral(", &nbsp;"));
}

QString verdict(const LinearAnalysis& a) {
    return QStringLiteral("<span style='color:%1; font-weight:bold'>%2</span>")
        .arg(stabilityColour(a.stability), qs(a.verdict).toHtmlEscaped());
}

QString interval(double lo, double hi, const QString& unit) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) return QStringLiteral("unbounded");
    return QStringLiteral("[%1, %2] %3").arg(formatNumber(lo), formatNumber(hi), unit);
}

}  // namespace

QString formatNumber(double value, int significant) {
    if (!std::isfinite(value)) return value > 0 ? QStringLiteral("\u221E") : minus + QStringLiteral("\u221E");
    if (value == 0.0) return QStringLiteral("0");
    QString s = QString::number(value, 'g', significant);
    s.replace(QLatin1Char('-'), minus);
    return s;
}

QString formatEigenvalue(const std::complex<double>& l) {
    if (std::abs(l.imag()) <= 1e-12 * (1.0 + std::abs(l.real()))) return formatNumber(l.real());
    return formatNumber(l.real()) + (l.imag() < 0 ? QStringLiteral(" \u2212 ") : QStringLiteral(" + ")) +
           formatNumber(std::abs(l.imag())) + QStringLiteral("i");
}

namespace {
const QEvent::Type rebuildEvent = QEvent::Type(QEvent::registerEventType());
}

AnalysisPanel::AnalysisPanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("analysisPanel"));
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    // One document for all sections: it is laid out once per update. (Four word-wrapped rich-text
    // labels in group boxes were laid out a dozen times per update by the nested layouts' size
    // questions, and cost more than any plot.)
    view_ = new QTextBrowser(this);
    view_->setObjectName(QStringLiteral("analysis_text"));
    view_->setFrameShape(QFrame::NoFrame);
    view_->setOpenLinks(false);
    view_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    view_->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    applyPalette();
    view_->document()->setDocumentMargin(8);
    outer->addWidget(view_);
    deferred_ = new QTimer(this);
    deferred_->setSingleShot(true);
    connect(deferred_, &QTimer::timeout, this, [this] {
        if (rebuildPending_) QCoreApplication::postEvent(this, new QEvent(rebuildEvent), Qt::LowEventPriority - 1);
    });
    rebuild();
}

void AnalysisPanel::applyPalette() {
    // The document on the window colour of the application's palette, its text the palette's.
    QPalette palette = QApplication::palette(view_);
    palette.setColor(QPalette::Base, palette.color(QPalette::Window));
    palette.setColor(QPalette::Text, palette.color(QPalette::WindowText));
    view_->setPalette(palette);
}

void AnalysisPanel::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (event->type() == QEvent::ApplicationPaletteChange && view_) {
        applyPalette();
        if (scene_) rebuild();  // the coloured verdicts
    }
}

void AnalysisPanel::setScene(const ScenePtr& scene) {
    scene_ = scene;
    if (rebuildPending_) return;
    rebuildPending_ = true;
    const qint64 since = sinceRebuild_.isValid() ? sinceRebuild_.elapsed() : qint64(minRebuildIntervalMs);
    if (since < minRebuildIntervalMs) {
        // Scenes come fast: the newest one at the end of the interval (setScene only replaces
        // scene_ meanwhile).
        deferred_->start(int(minRebuildIntervalMs - since));
        return;
    }
    // Below the priority of the paint requests (Qt::LowEventPriority): the views that got the
    // same scene paint first, this document is laid out right after.
    QCoreApplication::postEvent(this, new QEvent(rebuildEvent), Qt::LowEventPriority - 1);
}

bool AnalysisPanel::event(QEvent* event) {
    if (event->type() == rebuildEvent) {
        flushPending();
        return true;
    }
    return QWidget::event(event);
}

void AnalysisPanel::flushPending() const {
    if (!rebuildPending_) return;
    rebuildPending_ = false;
    deferred_->stop();
    sinceRebuild_.start();
    ++rebuilds_;
    const_cast<AnalysisPanel*>(this)->rebuild();
}

void AnalysisPanel::setScene(const ScenePtr& scene, double computeMilliseconds) {
    computeMs_ = computeMilliseconds;
    setScene(scene);
}

void AnalysisPanel::setComputeTime(double ms) {
    if (ms == computeMs_) return;
    computeMs_ = ms;
    if (!scene_ || rebuildPending_) return;  // a pending rebuild shows it
    rebuildRun();  // only the section that shows it
    publish();
}

QString AnalysisPanel::text() const {
    // The whole document, the sections' titles included.
    flushPending();
    QTextDocument doc;
    doc.setHtml(published_);
    return doc.toPlainText();
}

QString AnalysisPanel::html() const {
    flushPending();
    return published_;
}

void AnalysisPanel::publish() {
    auto section = [](const QString& title, const QString& body) {
        return QStringLiteral("<p style='margin-top:12px; margin-bottom:3px'><b>%1</b></p>"
                              "<div style='margin-left:8px'>%2</div>")
            .arg(title, body);
    };
    QString answers = section(tr("Motion from the initial state"), cycle_);
    if (!origin_.isEmpty()) answers += section(tr("Physical or the band's?"), origin_);
    if (!compare_.isEmpty())
        answers += section(tr("Compare: now vs reference (Δ = now − reference)"), compare_);
    const QString html = answers +
        section(tr("Frictionless loop (eq. 2)"), linear_) +
        section(tr("Sticking and equilibrium"), geometry_) + section(tr("Last run"), run_) +
        section(tr("Iteration map x\u1D62 \u2192 x\u1D62\u208A\u2081"), map_);
    if (html == published_) return;
    published_ = html;
    QScrollBar* bar = view_->verticalScrollBar();
    const int position = bar->value();
    view_->setHtml(html);
    bar->setValue(position);  // an update does not scroll the panel back to the top
}

void AnalysisPanel::rebuild() {
    if (!scene_) {
        const QString wait = tr("<i>computing\u2026</i>");
        linear_ = geometry_ = run_ = map_ = cycle_ = wait;
        origin_.clear();
        compare_.clear();
        publish();
        return;
    }
    const Scene& s = *scene_;
    const Parameters& p = s.parameters;
    const bool pid = p.control == Control::PID;

    // --- Linear analysis
    {
        QString html = QStringLiteral("<table>");
        html += row(tr("eigenvalues"), eigenvalueList(s.linear));
        html += row(tr("verdict"), verdict(s.linear));
        if (p.b != 0.0) {
            html += row(tr("with b = %1").arg(formatNumber(p.b)), eigenvalueList(s.linearViscous));
            html += row(tr("verdict"), verdict(s.linearViscous));
        }
        html += QStringLiteral("</table>");
        if (pid)
            html += tr("<small>Stable without friction while K<sub>d</sub> K<sub>p</sub> &gt; m "
                       "K<sub>i</sub>.</small>");
        linear_ = html;
    }

    // --- Geometry
    {
        const SceneGeometry& g = s.geometry;
        const SetUVerdict& u = s.friction.setU;
        QString html = QStringLiteral("<table>");
        html += row(tr("x<sub>L</sub>, x<sub>H</sub> (E<sub>PD</sub>)"),
                    interval(g.ePD.lo, g.ePD.hi, QStringLiteral("m")));
        if (g.stickingBand) {
            html += row(tr("y<sub>L</sub>, y<sub>H</sub> (E<sub>PID</sub>)"),
                        interval(g.ePID.lo, g.ePID.hi, QStringLiteral("m\u00B7s")));
            if (std::isfinite(g.breakFreeTime))
                html += row(tr("t<sub>sf</sub> from the start"),
                            tr("%1 s stuck, then breaks free").arg(formatNumber(g.breakFreeTime)));
        } else if (pid) {
            html += row(tr("sticking band"), QString::fromStdString(g.noBandReason).toHtmlEscaped());
        }
        QString uText;
        if (u.inU) {
            uText = tr("<b>in U</b>: F<sub>slip</sub> &lt; F<sub>s</sub> near v = 0");
            if (std::isfinite(u.vStar) && u.vStar > 0)
                uText += tr(" (up to v* = %1 m/s)").arg(formatNumber(u.vStar));
            uText += pid ? tr(" \u2014 limit cycles possible") : QString();
        } else {
            uText = tr("<b>not in U</b> \u2014 no limit cycle expected");
        }
        html += row(tr("set U (eq. 11)"), uText);
        html += QStringLiteral("</table>");
        if (!pid)
            html += tr("<small>PD: every trajectory ends on E<sub>PD</sub> with a bounded "
                       "steady-state error.</small>");
        geometry_ = html;
    }

    rebuildRun();
    rebuildCycle();

    // --- Iteration map
    rebuildMap();
    publish();
}

namespace {

QString verdictColour(CycleVerdict v) {
    switch (v) {
    case CycleVerdict::Settles: return ink(QColor(0x00, 0x7A, 0x4D));
    case CycleVerdict::LimitCycle: return ink(QColor(0xB3, 0x4B, 0x00));
    case CycleVerdict::Unstable: return ink(QColor(0xC0, 0x00, 0x00));
    case CycleVerdict::Undecided: return ink(QColor(0x55, 0x55, 0x55));
    }
    return ink(Qt::black);
}

QString m4(double v) { return formatNumber(v, 4); }

QString attractorName(const Attractor& a) {
    switch (a.kind) {
    case AttractorKind::Rest: return AnalysisPanel::tr("settles (comes to rest)");
    case AttractorKind::Cycle: return AnalysisPanel::tr("limit cycle, amplitude <b>%1 m</b>").arg(m4(a.amplitude));
    case AttractorKind::Growth: return AnalysisPanel::tr("grows without bound");
    }
    return {};
}

QString basinText(const Attractor& a) {
    const bool from = a.basinFrom > 0, to = std::isfinite(a.basinTo) && a.basinTo > 0;
    if (from && to) return AnalysisPanel::tr("from a stick at x between %1 and %2 m").arg(m4(a.basinFrom), m4(a.basinTo));
    if (to) return AnalysisPanel::tr("from a stick at x below %1 m").arg(m4(a.basinTo));
    if (from) return AnalysisPanel::tr("from a stick at x above %1 m").arg(m4(a.basinFrom));
    return AnalysisPanel::tr("from every stick");
}

}  // namespace

// The report's attractors (the motion's section map, whatever the start): each one with its
// basin, the basin boundaries in words, and "multistable" said plainly.
QString AnalysisPanel::attractorsHtml(const CycleReport& r) {
    if (!r.attractors || r.attractors->cancelled) return {};
    const AttractorScan& a = *r.attractors;
    QString html = QStringLiteral("<p style='margin-top:0; margin-bottom:4px'>");
    if (a.multistable())
        html += tr("<b>Multistable: %1 attractors.</b> Which one the motion reaches depends on where it "
                   "starts; this verdict is the one from the initial state.")
                    .arg(a.attractors.size());
    else if (a.attractors.size() == 1)
        html += tr("<b>One attractor, whatever the start</b>: every motion ends the same way.");
    else
        html += tr("<b>No attractor found</b> in %1 … %2 m.").arg(m4(a.from), m4(a.to));
    html += QStringLiteral("</p>");
    if (a.attractors.size() >= 1) {
        html += QStringLiteral("<table>");
        for (const Attractor& at : a.attractors) html += row(attractorName(at), basinText(at));
        int unstable = 0, jumps = 0;
        for (const FixedPoint& fp : a.fixedPoints) {
            if (fp.jump) ++jumps;
            else if (!fp.stable) ++unstable;
        }
        if (unstable + jumps > 0) {
            QStringList bounds;
            for (const FixedPoint& fp : a.fixedPoints)
                if (fp.jump || !fp.stable)
                    bounds << (fp.jump ? tr("%1 m (a jump of the map)").arg(m4(fp.x))
                                       : tr("%1 m (an unstable cycle)").arg(m4(fp.x)));
            html += row(tr("basin boundaries"), bounds.join(QStringLiteral(", ")));
        }
        html += QStringLiteral("</table>");
    }
    const std::string words = a.summary();
    if (!words.empty())
        html += QStringLiteral("<p style='margin-top:2px; margin-bottom:4px'><small>%1 "
                               "(x: where the mass sticks in S<sub>1</sub>, searched over %2 … %3 m)</small></p>")
                    .arg(QString::fromStdString(words).toHtmlEscaped(), m4(a.from), m4(a.to));
    return html;
}

namespace {

}  // namespace

void AnalysisPanel::rebuildCycle() {
    const Scene& s = *scene_;
    // --- The limit-cycle report (core/cycle.h)
    {
        QString html;
        if (s.cycleStatus != CycleStatus::Ready || !s.cycle) {
            html = tr("<i>analysing the motion…</i>");
        } else {
            const CycleReport& r = *s.cycle;
            html += QStringLiteral("<p style='margin:0'><span style='font-size:x-large; font-weight:bold; "
                                   "color:%1'>%2</span></p>")
                        .arg(verdictColour(r.verdict), qs(name(r.verdict)).toHtmlEscaped());
            html += QStringLiteral("<p style='margin-top:2px; margin-bottom:4px'>%1</p>")
                        .arg(QString::fromStdString(r.reason).toHtmlEscaped());
            // The cases a student may misread, in plain words.
            if (r.stepNoise)
                html += tr("<p style='margin-top:0; margin-bottom:4px'><small><b>Step noise, not a cycle:</b> the "
                           "fixed RK4 step repeats a pattern only a few steps long. That is how the step rounds "
                           "the stick, not how the mass moves. Take a smaller step, or the exact or "
                           "Dormand–Prince engine, for an answer.</small></p>");
            if (r.verdict == CycleVerdict::LimitCycle && !r.sticks)
                html += tr("<p style='margin-top:0; margin-bottom:4px'><small><b>It never sticks:</b> the mass "
                           "keeps moving through the whole period (it only reverses), so friction is sliding "
                           "friction all the time. The paper's map goes from stick to stick and does not see "
                           "this cycle.</small></p>");
            html += attractorsHtml(r);
            QString t = QStringLiteral("<table>");
            if (r.verdict == CycleVerdict::LimitCycle) {
                t += row(tr("amplitude x* (stick entry in S<sub>1</sub>)"),
                         QStringLiteral("<b>%1 m</b>").arg(m4(r.amplitude)));
                if (r.sticksNegative)
                    t += row(tr("stick entry with x &lt; 0"), tr("%1 m").arg(m4(r.stickXNegative)));
                t += row(tr("period"), QStringLiteral("<b>%1 s</b>").arg(m4(r.period)) +
                                           (r.sectionPeriod > 1 ? tr(" (%1 turns)").arg(r.sectionPeriod)
                                                                : QString()));
                t += row(tr("peak |x|, |v|"), tr("%1 m, %2 m/s").arg(m4(r.peakX), m4(r.peakV)));
                t += row(tr("stuck with x &gt; 0 / x &lt; 0"),
                         tr("%1 s / %2 s").arg(m4(r.dwellPositive), m4(r.dwellNegative)));
                t += row(tr("slipping after S<sub>1</sub> / S<sub>2</sub>"),
                         tr("%1 s / %2 s").arg(m4(r.slipNegative), m4(r.slipPositive)));
                if (r.multiplier)
                    t += row(tr("multiplier (map slope at x*)"),
                             tr("%1 — %2").arg(formatNumber(*r.multiplier, 3),
                                                   std::abs(*r.multiplier) < 1.0 ? tr("stable") : tr("unstable")));
                t += row(tr("turns to converge"), QString::number(r.cyclesToConverge));
            } else if (r.verdict == CycleVerdict::Unstable && r.growthRatio) {
                t += row(tr("growth per turn"), tr("× %1").arg(formatNumber(*r.growthRatio, 3)));
            }
            if (!r.sections.empty() && r.verdict != CycleVerdict::LimitCycle)
                t += row(tr("x at the last section"), tr("%1 m after %2 turns")
                                                         .arg(m4(r.sections.back()))
                                                         .arg(r.sections.size()));
            t += row(tr("simulated"), tr("%1 s").arg(formatNumber(r.timeSimulated, 3)));
            t += QStringLiteral("</table>");
            html += t;
        }
        cycle_ = html;
    }

    // --- Physical or the band's? (core bandOrigin)
    {
        QString html;
        const bool cycle = s.cycle && s.cycle->verdict == CycleVerdict::LimitCycle;
        if (cycle && s.parameters.formulation == Formulation::Ideal) {
            html = tr("<b>the ideal model's own cycle</b>: the ideal formulation has no band "
                      "(α does not enter), so nothing of it is an artefact.");
        } else if (cycle) {
            switch (s.originStatus) {
            case OriginStatus::NotWanted:
            case OriginStatus::NotApplicable: html.clear(); break;
            case OriginStatus::Computing:
                html = tr("<i>computing: the band's cycle as α → 0 beside the ideal model…</i>");
                break;
            case OriginStatus::Ready: {
                const BandOrigin& o = *s.origin;
                const AlphaPoint& ideal = o.ideal;
                const bool idealCycle = ideal.verdict == CycleVerdict::LimitCycle;
                QString words;
                switch (o.origin) {
                case CycleOrigin::Physical:
                    words = tr("<b style='color:%1'>physical</b>: as α → 0 the cycle tends to the "
                               "ideal model's (amplitude %2 m)")
                                .arg(ink(QColor(0x00, 0x7A, 0x4D)), m4(ideal.amplitude));
                    break;
                case CycleOrigin::BandArtefact:
                    words = idealCycle
                                ? tr("<b style='color:%1'>an artefact of the band</b>: the ideal model has "
                                     "no such cycle")
                                      .arg(ink(QColor(0xC0, 0x00, 0x00)))
                                : tr("<b style='color:%1'>an artefact of the band</b>: the ideal model %2")
                                      .arg(ink(QColor(0xC0, 0x00, 0x00)),
                                           qs(name(ideal.verdict)).toHtmlEscaped());
                    break;
                case CycleOrigin::Undetermined:
                    words = tr("<b>undetermined</b>: the sweep does not settle the question");
                    break;
                case CycleOrigin::NoCycle: words = tr("no cycle at this α: nothing to decide"); break;
                }
                html = QStringLiteral("<p style='margin:0'>%1</p>").arg(words);
                html += QStringLiteral("<p style='margin-top:2px'><small>%1</small></p>")
                            .arg(QString::fromStdString(o.summary).toHtmlEscaped());
                QString t = QStringLiteral("<table><tr><td style='padding-right:10px'><i>α (m/s)</i></td>"
                                           "<td><i>amplitude x*</i></td></tr>");
                auto point = [&](const QString& a, const AlphaPoint& pt) {
                    t += row(a, pt.verdict == CycleVerdict::LimitCycle
                                    ? tr("%1 m").arg(m4(pt.amplitude))
                                    : qs(name(pt.verdict)).toHtmlEscaped());
                };
                for (const AlphaPoint& pt : o.sweep) point(formatNumber(pt.alpha, 3), pt);
                point(tr("0 (ideal)"), ideal);
                t += QStringLiteral("</table>");
                html += t;
                break;
            }
            }
        }
        origin_ = html;
    }

    // --- Compare with the pinned reference
    {
        QString html;
        if (s.reference) {
            html += tr("reference: %1").arg(QString::fromStdString(s.referenceSummary).toHtmlEscaped());
            html += QStringLiteral("<table><tr><td></td><td style='padding-right:10px'><i>%1</i></td>"
                                   "<td style='padding-right:10px'><i>%2</i></td><td><i>Δ</i></td></tr>")
                        .arg(tr("now"), tr("reference"));
            for (const Difference& d : differences(s, *s.reference))
                html += QStringLiteral("<tr><td style='padding-right:10px'>%1</td><td style='padding-right:10px'>"
                                       "<b>%2</b></td><td style='padding-right:10px'>%3</td><td>%4</td></tr>")
                            .arg(d.quantity.toHtmlEscaped(), d.now.toHtmlEscaped(), d.reference.toHtmlEscaped(),
                                 d.delta.toHtmlEscaped());
            html += QStringLiteral("</table>");
        }
        compare_ = html;
    }
}

void AnalysisPanel::rebuildRun() {
    const Scene& s = *scene_;
    {
        const Trajectory& t = *s.main;
        int sticks = 0;
        for (const Event& e : t.events)
            if (e.kind == EventKind::Stick) ++sticks;
        QString html = QStringLiteral("<table>");
        html += row(tr("stop"), QStringLiteral("<b>%1</b>").arg(
                                    QString::fromStdString(describeStop(t)).toHtmlEscaped()));
        html += row(tr("integrator"), QStringLiteral("%1, %2 steps")
                                          .arg(qs(title(t.integrator)))
                                          .arg(t.steps));
        html += row(tr("events"), tr("%1 (%2 %3)")
                                      .arg(t.events.size())
                                      .arg(sticks)
                                      .arg(sticks == 1 ? tr("stick") : tr("sticks")));
        if (!s.launched.empty())
            html += row(tr("launched"), tr("%1 trajectories").arg(s.launched.size()));
        if (t.size() > 0 && t.size() < expectedSamples(s.simulation) &&
            t.stopReason == StopReason::EndTime)
            html += row(tr("drawn"), tr("%1 of %2 samples (every k-th and every mode change)")
                                         .arg(t.size())
                                         .arg(expectedSamples(s.simulation)));
        if (computeMs_ >= 0)
            html += row(tr("compute"), tr("%1 ms").arg(QString::number(computeMs_, 'f', 1)));
        html += QStringLiteral("</table>");
        run_ = html;
    }
}

void AnalysisPanel::rebuildMap() {
    const Scene& s = *scene_;
    {
        QString html;
        if (s.mapStatus == MapStatus::Unavailable) {
            html = QString::fromStdString(s.mapReason).toHtmlEscaped();
        } else if (s.mapStatus == MapStatus::NotWanted) {
            html = tr("<i>Show the iteration-map view to compute it.</i>");
        } else if (!s.map) {
            html = tr("<i>computing the iteration map\u2026</i>");
        } else {
            const MapResult& m = *s.map;
            int returned = 0;
            for (const MapPoint& pt : m.points)
                if (pt.returned) ++returned;
            const bool stale = s.mapStatus == MapStatus::Stale;
            if (stale) html += tr("<i>updating\u2026 (shown: previous parameters)</i><br>");
            html += QStringLiteral("<table>");
            html += row(tr("range"), tr("%1 \u2026 %2 m, %3 of %4 returned")
                                         .arg(formatNumber(m.options.from), formatNumber(m.options.to))
                                         .arg(returned)
                                         .arg(m.points.size()));
            if (m.fit.valid) {
                html += row(tr("fit a<sub>0</sub>, a<sub>1</sub>, a<sub>2</sub>"),
                            QStringLiteral("%1, %2, %3")
                                .arg(formatNumber(m.fit.a0), formatNumber(m.fit.a1),
                                     formatNumber(m.fit.a2)));
                if (m.fitFixed.found)
                    html += row(tr("fit fixed point"),
                                QStringLiteral("<b>%1 \u00B1 %2 m</b>")
                                    .arg(formatNumber(m.fitFixed.x), formatNumber(m.fitFixed.epsilon)));
                else
                    html += row(tr("fit fixed point"), tr("none found"));
            }
            if (m.fixedPoints.empty()) {
                html += row(tr("map fixed points"), tr("none in range"));
            } else {
                QStringList fps;
                for (const FixedPoint& f : m.fixedPoints)
                    fps << tr("x = %1 m, slope %2: <span style='color:%3'>%4</span>")
                               .arg(formatNumber(f.x, 4), formatNumber(f.slope),
                                    f.stable ? ink(QColor(0x00, 0x7A, 0x4D)) : ink(QColor(0xC0, 0x00, 0x00)),
                                    f.stable ? tr("stable limit cycle") : tr("unstable"));
                html += row(tr("map fixed points"), fps.join(QStringLiteral("<br>")));
            }
            if (s.mapScan) {
                QStringList fps;
                for (const FixedPoint& f : s.mapScan->fixedPoints)
                    fps << (f.jump ? tr("x = %1 m: a jump (basin boundary)").arg(formatNumber(f.x, 4))
                                   : tr("x = %1 m, slope %2: <span style='color:%3'>%4</span>")
                                         .arg(formatNumber(f.x, 4), formatNumber(f.slope),
                                              f.stable ? ink(QColor(0x00, 0x7A, 0x4D)) : ink(QColor(0xC0, 0x00, 0x00)),
                                              f.stable ? tr("stable limit cycle") : tr("unstable")));
                html += row(tr("wide scan %1 … %2 m").arg(formatNumber(s.mapScan->from, 2), formatNumber(s.mapScan->to, 2)),
                            (fps.isEmpty() ? tr("no fixed point") : fps.join(QStringLiteral("<br>"))) +
                                QStringLiteral("<br><small>%1</small>")
                                    .arg(QString::fromStdString(s.mapScan->summary()).toHtmlEscaped()));
            }
            {
                const QString versus = IterationMapView::paperVersusMotion(s);
                if (!versus.isEmpty()) html += row(tr("paper's map vs the motion"), versus);
            }
            if (s.paperCase) {
                const PaperCase& c = *s.paperCase;
                html += row(QStringLiteral("<span style='color:%1'>%2</span>")
                                .arg(ink(style::paperValue()), tr("paper (Table %1)").arg(c.table)),
                            QStringLiteral("<span style='color:%1'>a = %2, %3, %4; x = %5 \u00B1 %6 m</span>")
                                .arg(ink(style::paperValue()), formatNumber(c.a0), formatNumber(c.a1),
                                     formatNumber(c.a2), formatNumber(c.x), formatNumber(c.epsilon)));
            }
            html += QStringLiteral("</table>");
        }
        map_ = html;
    }
}

}  // namespace stickslip::ui
