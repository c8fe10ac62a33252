#include "ui/views/analysis/sweep_view.h"

#include "ui/scene/parameter_text.h"
#include "ui/style/style.h"
#include "ui/views/items/plot_items.h"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLineEdit>

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

namespace {
QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

QString unitSuffix(const ParameterRow& row) {
    return row.unit.empty() ? QString() : QStringLiteral(" ") + qs(row.unit);
}
QString rich(const ParameterRow& row) { return row.richSymbol.empty() ? qs(row.symbol) : qs(row.richSymbol); }
}  // namespace

SweepView::SweepView(QWidget* parent) : AnalysisPlotView(parent) {
    QHBoxLayout* first = addControlRow();
    addLabel(first, tr("sweep"));
    param_ = addParameterChooser(first, QStringLiteral("sweepParameter"),
                                 tr("The parameter swept (the others stay as the panel sets them)"));
    from_ = addNumberField(first, QStringLiteral("sweepFrom"), tr("First value of the sweep"));
    addLabel(first, QStringLiteral("–"));
    to_ = addNumberField(first, QStringLiteral("sweepTo"), tr("Last value of the sweep"));
    first->addStretch(1);
    QHBoxLayout* second = addControlRow();
    points_ = addNumberField(second, QStringLiteral("sweepPoints"),
                             tr("Number of values, 2 to %1").arg(kMaxSweepPoints), 4);
    addLabel(second, tr("points"));
    log_ = addCheck(second, QStringLiteral("sweepLog"), tr("log"),
                    tr("Values spaced geometrically (both ends above 0)"));
    second->addStretch(1);
    addRunControls();

    stableLegend_ = addCurve(plot(), tr("stable fixed point (limit cycle)"),
                             QPen(style::analysis::fixedPointBranch(), 3.0), 30);
    unstableLegend_ = addCurve(plot(), tr("unstable fixed point"),
                               QPen(style::analysis::fixedPointBranch(), 2.0, Qt::DashLine), 30);
    for (QwtPlotCurve* c : {stableLegend_, unstableLegend_}) {
        c->setItemAttribute(QwtPlotItem::Legend, true);
        c->setItemAttribute(QwtPlotItem::AutoScale, false);
    }
    orbit_ = addCurve(plot(), tr("orbit: stick x after transients"), QPen(Qt::NoPen), 20);
    orbit_->setStyle(QwtPlotCurve::NoCurve);
    orbit_->setSymbol(makeSymbol(QwtSymbol::Ellipse, style::stickMarker(), style::stickMarker().darker(130), 5, 0.5));
    orbit_->setItemAttribute(QwtPlotItem::Legend, true);
    settled_ = addCurve(plot(), tr("orbit settles"), QPen(Qt::NoPen), 21);
    settled_->setStyle(QwtPlotCurve::NoCurve);
    settled_->setSymbol(makeSymbol(QwtSymbol::Triangle, style::analysis::settles().darker(130), style::ink(), 10, 1.0));
    settled_->setItemAttribute(QwtPlotItem::Legend, true);
    // Core's OrbitEnd::NoReturn: one return not reached within the time limit; said as what is known.
    noReturn_ = addCurve(plot(), tr("orbit: no return in time"), QPen(Qt::NoPen), 21);
    noReturn_->setStyle(QwtPlotCurve::NoCurve);
    noReturn_->setSymbol(makeSymbol(QwtSymbol::Diamond, Qt::white, Qt::black, 9, 1.0));
    noReturn_->setItemAttribute(QwtPlotItem::Legend, true);
    leaves_ = addCurve(plot(), tr("orbit diverges"), QPen(Qt::NoPen), 21);
    leaves_->setStyle(QwtPlotCurve::NoCurve);
    leaves_->setSymbol(makeSymbol(QwtSymbol::DTriangle, style::analysis::unstable(), style::ink(), 10, 1.0));
    leaves_->setItemAttribute(QwtPlotItem::Legend, true);
    folds_ = addCurve(plot(), tr("fold: a stable and an unstable cycle meet"), QPen(Qt::NoPen), 40);
    folds_->setStyle(QwtPlotCurve::NoCurve);
    folds_->setSymbol(makeSymbol(QwtSymbol::Diamond, style::background(), style::ink(), 13, 2.0));
    folds_->setItemAttribute(QwtPlotItem::Legend, true);
    folds_->setItemAttribute(QwtPlotItem::AutoScale, false);
    // The legend in the upper right corner of the canvas (a legend below the plot folds away in
    // a dock); the fixed points fall with the gain there in most sweeps.
    setCanvasLegend(Qt::AlignTop | Qt::AlignRight);

    marker_ = new QwtPlotMarker();
    marker_->setLineStyle(QwtPlotMarker::VLine);
    marker_->setLinePen(QPen(style::ink(), 2.0, Qt::DashDotLine));
    marker_->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
    marker_->setLabelOrientation(Qt::Horizontal);
    marker_->setZ(50);
    marker_->setItemAttribute(QwtPlotItem::Legend, true);
    marker_->setLegendIconSize(legendIconSize());
    marker_->attach(plot());
    marker_->hide();

    veil_ = addVeil();

    settings_ = defaultSettings(findSweepRow("Kp"), Parameters{});
    settingsToControls();
    updateAxisTitles();
    setTrackerFormat([this](QPointF p) {
        const ParameterRow* row = settings_.row;
        if (!row) return QString();
        return QStringLiteral("%1 = %2%3, x = %4 m<br><small>click: set %1</small>")
            .arg(rich(*row), num(p.x()), unitSuffix(*row), num(p.y()));
    });
    redraw();
}

SweepView::Settings SweepView::defaultSettings(const ParameterRow* row, const Parameters& p) {
    Settings s;
    s.row = row;
    s.points = defaultPoints;
    if (!row) return s;
    SimulationOptions unused;
    const double v = row->value(p, unused);
    if (v > 0) {
        s.logarithmic = true;
        s.from = 0.25 * v;
        s.to = 4.0 * v;
        // Within the row's range where it allows a decade or more around the value.
        if (row->min > 0 && s.from < row->min && v / row->min >= 3.0) s.from = row->min;
        if (s.to > row->max && row->max / v >= 3.0) s.to = row->max;
    } else {
        s.logarithmic = false;
        s.from = row->min;
        s.to = row->max;
    }
    return s;
}

void SweepView::settingsToControls(const Settings& s) {
    chooseRow(param_, s.row);
    setFieldValue(from_, s.from);
    setFieldValue(to_, s.to);
    points_->setText(QString::number(s.points));
    points_->setModified(false);
    log_->setChecked(s.logarithmic);
    for (QLineEdit* f : {from_, to_, points_}) markField(f, false);
}

std::optional<SweepView::Settings> SweepView::settingsFromControls(QString* why, QWidget** field) const {
    Settings s;
    s.row = chosenRow(param_);
    s.from = fieldValue(from_);
    s.to = fieldValue(to_);
    bool ok = false;
    s.points = points_->text().trimmed().toInt(&ok);
    s.logarithmic = log_->isChecked();
    if (!std::isfinite(s.from)) {
        *why = tr("from: \"%1\" is not a number").arg(from_->text());
        *field = from_;
        return std::nullopt;
    }
    if (!std::isfinite(s.to)) {
        *why = tr("to: \"%1\" is not a number").arg(to_->text());
        *field = to_;
        return std::nullopt;
    }
    if (!ok) {
        *why = tr("points: \"%1\" is not a whole number").arg(points_->text());
        *field = points_;
        return std::nullopt;
    }
    return s;
}

void SweepView::settingEdited(QWidget* which) {
    Settings s;
    if (which == param_) {
        // A new parameter: the defaults around its current value.
        const Parameters p = scene() ? scene()->parameters : Parameters{};
        s = defaultSettings(chosenRow(param_), p);
        settingsToControls(s);
    } else {
        QString why;
        QWidget* field = which;
        const std::optional<Settings> parsed = settingsFromControls(&why, &field);
        if (!parsed) {
            // Refused where typed: the last accepted settings back, the field marked, the reason said.
            settingsToControls();
            if (auto* f = qobject_cast<QLineEdit*>(field ? field : which)) markField(f, true);
            setStatus(tr("Refused: %1").arg(why), true);
            return;
        }
        s = *parsed;
    }
    edited_ = which;
    emit settingsEdited(s);
}

void SweepView::acceptEdit(const Settings& s) {
    settings_ = s;
    for (QLineEdit* f : {from_, to_, points_}) markField(f, false);
    setStatus(QString());
    updateAxisTitles();
}

void SweepView::refuseEdit(const QString& why, const QString& parameter) {
    QWidget* field = edited_;
    if (parameter == QLatin1String("points")) field = points_;
    else if (parameter == QLatin1String("log")) field = log_;
    refuseInForm(why, field, [this] { settingsToControls(); });
}

QString SweepView::formRefusal(const Settings& s) {
    return formRefusalOf([this, &s] { settingsToControls(s); },
                         [this] {
                             QString why;
                             QWidget* field = nullptr;
                             return settingsFromControls(&why, &field) ? QString() : why;
                         },
                         [this] { settingsToControls(); });
}

void SweepView::refuseSettings(const QString& why) { refuseInForm(why, nullptr, [this] { settingsToControls(); }); }

void SweepView::showSettings(const Settings& s) {
    settings_ = s;
    settingsToControls();
    settingsInitialised_ = true;
    updateAxisTitles();
}

std::optional<SweepInputs> SweepView::currentInputs() const {
    if (!scene()) return std::nullopt;
    SweepInputs in;
    in.parameters = scene()->parameters;
    in.options = defaultSweepOptions();
    in.options.row = settings_.row;
    in.options.from = settings_.from;
    in.options.to = settings_.to;
    in.options.points = settings_.points;
    in.options.logarithmic = settings_.logarithmic;
    // The model's numerics: its integrator and step (each return's time limit is the sweep's).
    in.options.simulation.integrator = scene()->simulation.integrator;
    in.options.simulation.step = scene()->simulation.step;
    return in;
}

bool SweepView::resultCurrent() const {
    const std::optional<SweepInputs> in = currentInputs();
    return result_ && resultInputs_ && in && !result_->cancelled && sameSweepInputs(*resultInputs_, *in);
}

void SweepView::showResult(const SweepResultPtr& result, const SweepInputs& inputs) {
    result_ = result;
    resultInputs_ = inputs;
    ++resultsShown_;
    updateAxisTitles();
    refresh();
    emit resultShown();
}

void SweepView::replotNow() { plot()->replot(); }

void SweepView::sceneArrived(const Scene& scene) {
    if (!settingsInitialised_) {
        settingsInitialised_ = true;
        settings_ = defaultSettings(settings_.row, scene.parameters);
        settingsToControls();
        updateAxisTitles();
    }
}

void SweepView::updateAxisTitles() {
    const ParameterRow* row = result_ && resultCurrent() ? result_->options.row : settings_.row;
    if (!row) return;
    const QString unit = row->unit.empty() ? QString() : QStringLiteral(" (%1)").arg(qs(row->unit));
    setAxisTitles(QStringLiteral("%1%2: swept").arg(rich(*row), unit),
                  QStringLiteral("x at stick entry in S<sub>1</sub> (m)"),
                  QStringLiteral("%1%2").arg(rich(*row), unit), QStringLiteral("x in S<sub>1</sub> (m)"));
}

void SweepView::updateMarker(const Scene& scene) {
    const ParameterRow* row = result_ ? result_->options.row : settings_.row;
    if (!row) return;
    SimulationOptions unused;
    const double v = row->value(scene.parameters, unused);
    const bool onAxis = !logAxis_ || v > 0;
    marker_->setVisible(onAxis);
    marker_->setXValue(v);
    // The value in the legend (a label at the line would meet the legend box in a corner).
    const QString title = tr("now %1 = %2%3").arg(rich(*row), num(v), unitSuffix(*row));
    if (marker_->title().text() != title) marker_->setTitle(QwtText(title, QwtText::RichText));
}

void SweepView::redraw() {
    const SweepResult* r = result_.get();
    const bool current = resultCurrent();
    const ParameterRow* row = r ? r->options.row : settings_.row;
    const bool logarithmic = r ? r->options.logarithmic : settings_.logarithmic;
    if (logarithmic != logAxis_) {
        logAxis_ = logarithmic;
        if (logarithmic) plot()->setAxisScaleEngine(QwtAxis::XBottom, readableLogScale());
        else plot()->setAxisScaleEngine(QwtAxis::XBottom, new QwtLinearScaleEngine());
    }

    // Branches, split into runs of equal stability (a run ends on the point where it changes,
    // so the line is continuous).
    std::size_t used = 0;
    double yMax = 0.0;
    auto curve = [this, &used]() {
        if (used == branchCurves_.size()) {
            QwtPlotCurve* c = addCurve(plot(), QString(), QPen(), 32);
            c->setItemAttribute(QwtPlotItem::Legend, false);
            c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
            branchCurves_.push_back(c);
        }
        return branchCurves_[used++];
    };
    std::vector<QPointF> orbit, settled, noReturn, leaves;
    if (r) {
        for (const Branch& b : r->branches) {
            std::size_t i = 0;
            while (i < b.points.size()) {
                const bool stable = b.points[i].stable;
                std::vector<QPointF> run;
                std::size_t j = i;
                for (; j < b.points.size() && b.points[j].stable == stable; ++j)
                    run.emplace_back(b.points[j].value, b.points[j].x);
                if (j < b.points.size()) run.emplace_back(b.points[j].value, b.points[j].x);
                for (const QPointF& q : run) yMax = std::max(yMax, q.y());
                QwtPlotCurve* c = curve();
                c->setPen(stable ? QPen(style::analysis::fixedPointBranch(), 3.0)
                                 : QPen(style::analysis::fixedPointBranch(), 2.0, Qt::DashLine));
                // A single point: drawn as a dot.
                c->setSymbol(run.size() == 1 ? makeSymbol(QwtSymbol::Ellipse, stable ? style::equilibriumSet() : style::background(),
                                                          style::equilibriumSet(), 8, 1.5)
                                             : nullptr);
                setPoints(c, run);
                c->show();
                i = j;
            }
        }
        for (const OrbitColumn& col : r->orbit) {
            for (double x : col.xs) {
                orbit.emplace_back(col.value, x);
                yMax = std::max(yMax, x);
            }
            if (col.end == OrbitEnd::Settles && col.xs.empty()) settled.emplace_back(col.value, 0.0);
            if (col.end == OrbitEnd::Leaves && col.xs.empty()) leaves.emplace_back(col.value, 0.0);
            if (col.end == OrbitEnd::NoReturn && col.xs.empty()) noReturn.emplace_back(col.value, 0.0);
        }
    }
    for (std::size_t k = used; k < branchCurves_.size(); ++k) branchCurves_[k]->hide();
    // Folds: a diamond where the pair meets, its value beside it (above when the branches near it
    // lie below the fold's x, else below; towards the middle of the swept range).
    std::vector<QPointF> folds;
    std::size_t labels = 0;
    if (r && row) {
        for (const Fold& f : r->folds) {
            folds.emplace_back(f.value, f.x);
            if (labels == foldLabels_.size()) {
                auto* m = new QwtPlotMarker();
                m->setLineStyle(QwtPlotMarker::NoLine);
                m->setZ(41);
                m->setItemAttribute(QwtPlotItem::Legend, false);
                m->attach(plot());
                foldLabels_.push_back(m);
            }
            QwtPlotMarker* m = foldLabels_[labels++];
            m->setValue(f.value, f.x);
            // Above the diamond (below it in the top quarter), away from the row of orbit-end
            // symbols at x = 0; on the side where the pair does not exist (the branches run on
            // the other), unless that is the edge of the swept range.
            const double lo = std::min(r->options.from, r->options.to), hi = std::max(r->options.from, r->options.to);
            const double along = logarithmic && lo > 0 && f.value > 0 ? std::log(f.value / lo) / std::log(hi / lo)
                                                                      : (f.value - lo) / (hi - lo);
            bool left = f.cyclesAbove;
            if (along < 0.2) left = false;
            if (along > 0.8) left = true;
            const Qt::Alignment vertical = f.x > 0.75 * yMax ? Qt::AlignBottom : Qt::AlignTop;
            m->setLabelAlignment(vertical | (left ? Qt::AlignLeft : Qt::AlignRight));
            m->setSpacing(9);
            const QString text = f.located ? tr("fold %1 = %2").arg(rich(*row), num(f.value))
                                           : tr("fold %1 ≈ %2").arg(rich(*row), num(f.value));
            QwtText label(text, QwtText::RichText);
            label.setColor(style::ink());
            QColor fill = style::panel(225);
            label.setBackgroundBrush(fill);
            label.setBorderRadius(3);
            m->setLabel(label);
            m->show();
        }
    }
    for (std::size_t k = labels; k < foldLabels_.size(); ++k) foldLabels_[k]->hide();
    setPoints(folds_, folds);
    setItemShown(folds_, !folds.empty());
    setPoints(orbit_, orbit);
    setPoints(settled_, settled);
    setItemShown(orbit_, !orbit.empty());
    setItemShown(settled_, !settled.empty());
    setPoints(noReturn_, noReturn);
    setItemShown(noReturn_, !noReturn.empty());
    setPoints(leaves_, leaves);
    setItemShown(leaves_, !leaves.empty());
    bool anyStable = false, anyUnstable = false;
    if (r)
        for (const Branch& b : r->branches)
            for (const BranchPoint& q : b.points) (q.stable ? anyStable : anyUnstable) = true;
    setItemShown(stableLegend_, anyStable || !r);
    setItemShown(unstableLegend_, anyUnstable);
    if (scene()) updateMarker(*scene());

    // The region: the swept range and x from 0 to the largest point.
    const double from = r ? r->options.from : settings_.from, to = r ? r->options.to : settings_.to;
    const double lo = std::min(from, to), hi = std::max(from, to);
    // Without a point: x up to 1.5 times the end of the scene's E_PD, F_s/K_p (eq. 8).
    const double top = yMax > 0 ? yMax * 1.12 : (scene() ? 1.5 * scene()->geometry.ePD.hi : 0.6);
    if (logarithmic && lo > 0) {
        const double f = std::pow(hi / lo, 0.03);
        bounds_ = QRectF(QPointF(lo / f, 0.0), QPointF(hi * f, top));
    } else {
        const double m = 0.03 * (hi - lo);
        bounds_ = QRectF(QPointF(lo - m, 0.0), QPointF(hi + m, top));
    }

    // The state of the result, over the plot.
    veil_->setVisible(r && !current);
    if (!reason_.isEmpty()) {
        veil_->setVisible(bool(r));
        setMessage(tr("No sweep for these parameters<br><small>%1</small>").arg(reason_.toHtmlEscaped()));
    } else if (jobRunning()) {
        setMessage(r ? tr("updating…<br><small>shown: the previous sweep</small>") : tr("computing the sweep…"));
    } else if (!r) {
        setMessage(tr("no sweep yet: press Run"));
    } else if (r->cancelled) {
        veil_->setVisible(true);
        setMessage(tr("cancelled<br><small>press Run to compute the sweep</small>"));
    } else if (!current) {
        setMessage(autoRun() ? tr("updating…") : tr("the model changed: press Run"));
    } else if (r->branches.empty() && orbit.empty()) {
        setMessage(tr("no fixed point and no returning orbit over this range"));
    } else {
        setMessage(QString());
    }
    (void)row;
}

QString SweepView::plotTitle(const Scene& scene) const {
    const ParameterRow* row = settings_.row;
    return tr("Sweep of %1 · %2").arg(row ? rich(*row) : QString(), qs(title(scene.parameters.law)));
}

QString SweepView::plotDetails(const Scene&) const {
    const SweepResult* r = result_.get();
    if (!r) return {};
    const SweepOptions& o = r->options;
    QString s = tr("The iteration map's fixed points (g = map(x) − x scanned at every value, every root kept) over %1 values of %2 (%3), %4 returns "
                   "computed; the orbit diagram: %5 iterates kept after %6.")
                    .arg(r->values.size())
                    .arg(o.row ? rich(*o.row) : QString(), o.logarithmic ? tr("logarithmic") : tr("linear"))
                    .arg(r->mapEvaluations)
                    .arg(o.orbitSamples)
                    .arg(o.transients);
    for (const Fold& f : r->folds)
        s += tr(" Fold at %1 = %2%3: %4 meet at x = %5 m; %6.")
                 .arg(o.row ? rich(*o.row) : QString(), num(f.value), o.row ? unitSuffix(*o.row) : QString(),
                      f.stable[0] != f.stable[1] ? tr("a stable and an unstable cycle") : tr("two cycles"), num(f.x),
                      f.cyclesAbove ? tr("they exist above it (hunting appears as the value rises)")
                                    : tr("they exist below it (hunting ends as the value rises)"));
    if (!r->skipped.empty()) s += tr(" %1 values skipped (refused by the model).").arg(r->skipped.size());
    return s;
}

bool SweepView::grabsAt(QPointF px) const {
    if (!marker_->isVisible() || !scene()) return false;
    const double x = plot()->transform(QwtAxis::XBottom, marker_->xValue());
    return std::abs(px.x() - x) <= grabTolerancePx;
}

void SweepView::dragTo(QPointF p) {
    if (logAxis_ && !(p.x() > 0)) return;
    marker_->setXValue(roundClicked(p.x()));
    replotNow();
}

void SweepView::clicked(QPointF p) {
    const ParameterRow* row = result_ ? result_->options.row : settings_.row;
    if (!row || !scene()) return;
    const double v = roundClicked(p.x());
    const QString refused = outsideRange(*row, v);
    if (!refused.isEmpty()) {
        setStatus(refused, true);
        updateMarker(*scene());  // a dragged line goes back
        replotNow();
        return;
    }
    setStatus(tr("%1 set to %2%3 (Edit ▸ Undo puts it back)")
                  .arg(qs(row->symbol), QLocale::c().toString(v, 'g', 4), unitSuffix(*row)));
    emit valuesRequested({qs(row->key)}, {v});
}

}  // namespace stickslip::ui
