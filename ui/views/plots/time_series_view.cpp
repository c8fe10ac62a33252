#include "ui/views/plots/time_series_view.h"

#include "ui/style/style.h"
#include "ui/views/items/band_line_items.h"
#include "ui/views/items/cycle_overlay.h"
#include "ui/views/items/plot_items.h"

#include "core/playback.h"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

namespace {
// Colours of the two kinematic curves: the ink (black on white) and Okabe–Ito reddish purple, apart
// from the mode colours (which appear as the ribbon and the stick shading).
QColor positionColor() { return style::seriesColor(0); }
QColor velocityColor() { return style::seriesColor(1); }

// Symmetric half-range: the largest |value| plus a margin.
double symmetricExtent(std::initializer_list<const std::vector<double>*> columns) {
    double m = 0.0;
    for (const auto* c : columns)
        for (double s : *c)
            if (std::isfinite(s)) m = std::max(m, std::abs(s));
    return m > 0.0 ? m * 1.08 : 1.0;
}

QwtPlotCurve* makeCurve(QwtPlot* plot, const QString& title, const QPen& pen, QwtAxisId yAxis,
                        double z) {
    auto* c = static_cast<SmoothCurve*>(addCurve(plot, QString(), pen, z));
    c->setColumnDecimation(true);  // functions of time: min/max per pixel column
    c->setTitle(QwtText(title, QwtText::RichText));
    c->setItemAttribute(QwtPlotItem::Legend, true);
    c->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, false);
    c->setYAxis(yAxis);
    return c;
}
}  // namespace

TimeSeriesView::TimeSeriesView(QWidget* parent) : PlotView(parent) {
    setAxisTitles(QStringLiteral("t (s)"), QStringLiteral("x (m), v (m/s)"));
    enableRightAxis(QStringLiteral("F (N): friction, u"));  // plain text: redrawn at every scene

    // No mode legend here: the ribbon along the bottom is coloured by mode, and the colours are
    // the toolbar's colour key; the legend keeps to the curves, one row.

    QColor fill = style::modeColor(Mode::Stick);
    fill.setAlpha(40);
    stick_ = new VerticalBandsItem(QStringLiteral("stuck (shaded)"));
    stick_->setBrush(fill);
    stick_->attach(plot());

    ribbon_ = new ModeRibbonItem();
    ribbon_->attach(plot());

    x_ = makeCurve(plot(), QStringLiteral("x (m)"),
                   QPen(positionColor(), style::plotPenWidth(style::trajectoryPenWidth + 0.5)), QwtAxis::YLeft, 22);
    v_ = makeCurve(plot(), QStringLiteral("v (m/s)"),
                   QPen(velocityColor(), style::plotPenWidth(style::trajectoryPenWidth + 0.5)), QwtAxis::YLeft, 21);
    control_ = makeCurve(plot(), QStringLiteral("control u (N)"),
                         QPen(style::controlForce(), style::plotPenWidth(style::trajectoryPenWidth)), QwtAxis::YRight, 18);
    QPen fd(style::frictionForce(), style::plotPenWidth(style::trajectoryPenWidth), Qt::DashLine);
    fd.setDashPattern({4.0, 2.5});
    friction_ = makeCurve(plot(), QStringLiteral("friction F<sub>d</sub> (N)"), fd,
                          QwtAxis::YRight, 19);

    // One period of the limit cycle, shaded across the plot under everything else.
    cycleSpan_ = new VerticalBandsItem();
    QColor span = overlay::cycleHighlightColor();
    span.setAlpha(55);  // a span of the whole plot's height: lighter than the band along an orbit
    cycleSpan_->setBrush(span);
    cycleSpan_->setZ(4);
    cycleSpan_->attach(plot());
    setItemShown(cycleSpan_, false);
    // The reference run, dashed in muted forms of the same colours, under the current curves.
    // Lighter and in short dashes: the friction force is already a dark grey dashed line.
    auto reference = [this](const QColor& c, double z) {
        QPen pen = overlay::referencePen(style::mix(c, QColor(0xB4, 0xB4, 0xB4), 0.6), style::plotPenWidth(style::trajectoryPenWidth + 0.5));
        pen.setDashPattern({1.4, 1.4});
        auto* curve = static_cast<SmoothCurve*>(addCurve(plot(), QString(), pen, z));
        curve->setColumnDecimation(true);
        curve->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, false);
        setItemShown(curve, false);
        return curve;
    };
    referenceX_ = reference(positionColor(), 17);
    referenceV_ = reference(velocityColor(), 16);

    setTrackerFormat([this](QPointF p) {
        const double f = plot()->invTransform(
            QwtAxis::YRight, plot()->transform(QwtAxis::YLeft, p.y()));
        return QStringLiteral("t = %1 s<br>x, v: %2 &nbsp; F: %3 N")
            .arg(num(p.x()), num(p.y()), num(f));
    });
}

QString TimeSeriesView::plotTitle(const Scene& scene) const {
    return scene.parameters.control == Control::PID ? QStringLiteral("Time series \u00b7 PID")
                                                    : QStringLiteral("Time series \u00b7 PD");
}

QString TimeSeriesView::plotDetails(const Scene&) const {
    return QStringLiteral("Position and velocity (left axis), friction and control force (right "
                          "axis); stick intervals shaded, the mode along the bottom.");
}

void TimeSeriesView::updateItems(const Scene& scene) {
    const ScenePtr& keep = this->scene();
    const Trajectory& t = *scene.main;
    x_->setData(new TrajectorySeries(keep, &t, Quantity::T, Quantity::X));
    v_->setData(new TrajectorySeries(keep, &t, Quantity::T, Quantity::V));
    friction_->setData(new TrajectorySeries(keep, &t, Quantity::T, Quantity::Friction));
    control_->setData(new TrajectorySeries(keep, &t, Quantity::T, Quantity::Control));
    ribbon_->setTrajectory(keep, &t);

    std::vector<std::pair<double, double>> stuck;
    for (const ModeRun& run : modeRuns(t))
        if (run.mode == Mode::Stick)
            stuck.emplace_back(t.t[run.begin], t.t[std::min(run.end, t.size() - 1)]);
    stick_->setIntervals(std::move(stuck));

    if (const CycleReport* c = scene.highlightedCycle(); c && scene.cycleSpanT1 > scene.cycleSpanT0) {
        cycleSpan_->setIntervals({{scene.cycleSpanT0, scene.cycleSpanT1}});
        cycleSpan_->setTitle(QwtText(overlay::cycleLegend(*c), QwtText::PlainText));
        setItemShown(cycleSpan_, true);
    } else {
        setItemShown(cycleSpan_, false);
    }
    const Trajectory* ref = scene.reference ? scene.reference->main.get() : nullptr;
    if (ref) {
        referenceX_->setData(new TrajectorySeries(keep, ref, Quantity::T, Quantity::X));
        referenceV_->setData(new TrajectorySeries(keep, ref, Quantity::T, Quantity::V));
        referenceX_->setTitle(QwtText(overlay::referenceLegend(scene) + QStringLiteral(" (x, v)"),
                                      QwtText::PlainText));
    }
    setItemShown(referenceX_, ref != nullptr);
    referenceV_->setVisible(ref != nullptr);

    const double t0 = t.size() ? t.t.front() : 0.0;
    double t1 = t.size() ? t.t.back() : scene.simulation.tEnd;
    if (ref && ref->size()) t1 = std::max(t1, ref->t.back());
    if (!(t1 > t0)) t1 = t0 + std::max(scene.simulation.tEnd, 1e-3);
    double left = symmetricExtent({&t.x, &t.v});
    if (ref) left = std::max(left, symmetricExtent({&ref->x, &ref->v}));
    bounds_ = QRectF(QPointF(t0, -left), QPointF(t1, left));
    const double right = symmetricExtent({&t.friction, &t.u});
    rightBounds_ = {-right, right};
}

void TimeSeriesView::updatePlayhead(const Scene& scene) {
    const std::optional<PlaybackSample> s = hasPlayhead() ? sampleAt(*scene.main, playhead()) : std::nullopt;
    if (!cursor_) {
        cursor_ = new QwtPlotMarker(QStringLiteral("now"));
        cursor_->setLineStyle(QwtPlotMarker::VLine);
        cursor_->setLinePen(QPen(style::ink(), 2.0, Qt::DashLine));
        cursor_->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
        cursor_->setZ(59);
        cursor_->attach(plot());
        cursorX_ = addPlayheadMarker(plot());
        addToPlayheadLayer(cursor_);
        addToPlayheadLayer(cursorX_);
    }
    cursor_->setVisible(bool(s));
    cursorX_->setVisible(bool(s));
    if (!s) return;
    cursor_->setXValue(s->t);
    QwtText label(QStringLiteral("t = %1 s").arg(QString::number(s->t, 'f', 2)));
    label.setColor(style::ink());
    label.setBackgroundBrush(style::panel(210));
    cursor_->setLabel(label);
    placePlayheadMarker(cursorX_, QPointF(s->t, s->z[1]), s->mode);
}

QRectF TimeSeriesView::dataBounds() const { return bounds_; }

std::optional<std::pair<double, double>> TimeSeriesView::rightAxisBounds() const {
    return rightBounds_;
}

}  // namespace stickslip::ui
