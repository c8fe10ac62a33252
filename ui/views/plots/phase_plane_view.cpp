#include "ui/views/plots/phase_plane_view.h"

#include "ui/style/style.h"
#include "ui/views/items/cycle_overlay.h"

#include "core/playback.h"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_map.h>
#include <qwt_symbol.h>

#include <algorithm>

namespace stickslip::ui {

PhasePlaneView::PhasePlaneView(Quantity horizontal, Quantity vertical, QWidget* parent)
    : PlotView(parent), horizontal_(horizontal), vertical_(vertical) {
    auto shortTitle = [](Quantity q) { return QStringLiteral("%1 (%2)").arg(symbol(q), unit(q)); };
    setAxisTitles(axisTitle(horizontal), axisTitle(vertical), shortTitle(horizontal), shortTitle(vertical));

    addModeLegend(plot());

    main_ = new ModeTrajectoryItem(QStringLiteral("trajectory"));
    main_->setPenWidth(style::plotPenWidth(style::trajectoryPenWidth + 0.5));
    main_->attach(plot());

    stickEntries_ = addCurve(plot(), QStringLiteral("stick entry"), QPen(Qt::NoPen), 30);
    stickEntries_->setStyle(QwtPlotCurve::NoCurve);

    mainStart_ = addCurve(plot(), QStringLiteral("start"), QPen(Qt::NoPen), 32);
    mainStart_->setStyle(QwtPlotCurve::NoCurve);
    mainStart_->setSymbol(makeSymbol(QwtSymbol::Ellipse, style::ink(), style::background(), 12, 2.0));

    launchedStarts_ = addCurve(plot(), QStringLiteral("launched"), QPen(Qt::NoPen), 31);
    launchedStarts_->setStyle(QwtPlotCurve::NoCurve);
    launchedStarts_->setSymbol(
        makeSymbol(QwtSymbol::Ellipse, style::launchedAccent(), style::ink(), 10, 1.5));

    playhead_ = addPlayheadMarker(plot());
    addToPlayheadLayer(playhead_);
    overlay_ = std::make_unique<PhaseOverlay>(plot(), horizontal, vertical);

    setTrackerFormat([this](QPointF p) {
        return QStringLiteral("%1 = %2 %3, %4 = %5 %6<br><i>click to launch</i>")
            .arg(symbol(horizontal_), num(p.x()), unit(horizontal_), symbol(vertical_),
                 num(p.y()), unit(vertical_));
    });
    enableClickLaunch([this](QPointF p) { return stateAt(p); });
}

PhasePlaneView::~PhasePlaneView() = default;

QString PhasePlaneView::symbol(Quantity q) {
    switch (q) {
    case Quantity::Y: return QStringLiteral("y");
    case Quantity::X: return QStringLiteral("x");
    case Quantity::V: return QStringLiteral("v");
    case Quantity::T: return QStringLiteral("t");
    case Quantity::Friction: return QStringLiteral("F<sub>d</sub>");
    case Quantity::Control: return QStringLiteral("u");
    }
    return {};
}

QString PhasePlaneView::unit(Quantity q) {
    switch (q) {
    case Quantity::Y: return QStringLiteral("m·s");
    case Quantity::X: return QStringLiteral("m");
    case Quantity::V: return QStringLiteral("m/s");
    case Quantity::T: return QStringLiteral("s");
    case Quantity::Friction:
    case Quantity::Control: return QStringLiteral("N");
    }
    return {};
}

QString PhasePlaneView::axisTitle(Quantity q) {
    if (q == Quantity::Y) return QStringLiteral("y = ∫x dt (m·s)");
    return QStringLiteral("%1 (%2)").arg(symbol(q), unit(q));
}

State PhasePlaneView::stateAt(QPointF p) const {
    State z = scene() ? scene()->initialState : State(0.0, 0.0, 0.0);
    const int h = stateIndex(horizontal_), v = stateIndex(vertical_);
    if (h >= 0) z[h] = p.x();
    if (v >= 0) z[v] = p.y();
    return z;
}

bool PhasePlaneView::boxAvoidsTrajectories(const QRectF& box, const QwtScaleMap& xMap,
                                           const QwtScaleMap& yMap) const {
    if (!scene()) return true;
    const QRectF r = box.adjusted(-4, -4, 4, 4);
    auto clear = [&](const Trajectory& t) {
        const std::vector<double>& a = column(t, horizontal_);
        const std::vector<double>& b = column(t, vertical_);
        const size_t n = std::min(a.size(), b.size());
        const size_t step = std::max<size_t>(1, n / 4000);
        for (size_t i = 0; i < n; i += step)
            if (r.contains(xMap.transform(a[i]), yMap.transform(b[i]))) return false;
        return true;
    };
    for (const Trajectory* t : scene()->trajectories())
        if (!clear(*t)) return false;
    return true;
}

QPointF PhasePlaneView::project(const State& z) const {
    return QPointF(z[stateIndex(horizontal_)], z[stateIndex(vertical_)]);
}

void PhasePlaneView::updateItems(const Scene& scene) {
    const ScenePtr& keep = this->scene();
    main_->setTrajectory(keep, scene.main.get(), horizontal_, vertical_);

    // One item per launched trajectory, reused across scenes.
    while (launched_.size() < scene.launched.size()) {
        auto* item = new ModeTrajectoryItem(QStringLiteral("launched"));
        item->setPenWidth(style::plotPenWidth(style::trajectoryPenWidth - 0.5));
        item->setZ(19);
        item->attach(plot());
        launched_.push_back(item);
    }
    for (size_t i = 0; i < launched_.size(); ++i) {
        if (i < scene.launched.size()) {
            launched_[i]->setTrajectory(keep, scene.launched[i].get(), horizontal_, vertical_);
            launched_[i]->show();
        } else {
            launched_[i]->hide();
        }
    }

    setPoints(mainStart_, {project(scene.initialState)});
    std::vector<QPointF> starts;
    starts.reserve(scene.launchedStarts.size());
    for (const State& z : scene.launchedStarts) starts.push_back(project(z));
    setPoints(launchedStarts_, starts);
    setItemShown(launchedStarts_, !starts.empty());

    const int markerSize = stickMarkerSize();
    std::vector<QPointF> sticks;
    if (markerSize > 0) {
        auto collect = [&](const Trajectory& t) {
            for (const Event& e : t.events)
                if (e.kind == EventKind::Stick) sticks.push_back(project(e.z));
        };
        for (const Trajectory* t : scene.trajectories()) collect(*t);
        // Set once: a new symbol is a legend change (a relayout) at every scene.
        if (!stickEntries_->symbol() || stickEntries_->symbol()->size().width() != style::plotMarkerSize(markerSize))
            stickEntries_->setSymbol(
                makeSymbol(QwtSymbol::Ellipse, style::stickMarker(), style::ink(), markerSize, 1.2));
    }
    setPoints(stickEntries_, sticks);
    setItemShown(stickEntries_, !sticks.empty());

    overlay_->update(keep, scene);
    updateOverlayKey(scene);
    updateDecorations(scene);
}

void PhasePlaneView::updateOverlayKey(const Scene& scene) {
    // The phase planes fold their legend away (the toolbar's colour key names the modes): the
    // highlight and the reference are named in a small key of their own, where no orbit runs.
    QStringList full, brief;
    if (const CycleReport* c = scene.highlightedCycle()) {
        const QString swatch = QStringLiteral("<span style='color:%1'>━━</span> ")
                                   .arg(style::mix(overlay::cycleHighlightColor(), Qt::white, 0.35).name());
        full << swatch + overlay::cycleLegend(*c).toHtmlEscaped();
        brief << swatch + QStringLiteral("cycle, T = %1 s").arg(num(c->period));
    }
    if (scene.reference) {
        const QString swatch = QStringLiteral("<span style='color:%1'>╌╌</span> ")
                                   .arg(overlay::referenceColor(Mode::SlipPositive).name());
        full << swatch + overlay::referenceLegend(scene).toHtmlEscaped();
        brief << swatch + QStringLiteral("reference (dashed)");
    }
    setTextBox(overlayKeyId, Qt::AlignTop | Qt::AlignRight, full.join(QStringLiteral("<br>")),
               {brief.join(QStringLiteral("<br>"))},
               [this](const QRectF& box, const QwtScaleMap& xMap, const QwtScaleMap& yMap) {
                   return boxAvoidsTrajectories(box, xMap, yMap);
               },
               {Qt::AlignTop | Qt::AlignLeft, Qt::AlignBottom | Qt::AlignLeft, Qt::AlignBottom | Qt::AlignRight});
}

void PhasePlaneView::updatePlayhead(const Scene& scene) {
    const std::optional<PlaybackSample> s = hasPlayhead() ? sampleAt(*scene.main, playhead()) : std::nullopt;
    if (!s) {
        playhead_->setVisible(false);
        return;
    }
    placePlayheadMarker(playhead_, project(s->z), s->mode);
}

QRectF PhasePlaneView::dataBounds() const {
    // The region the scene suggests for this plane: the motion, the starts and the paper's sets.
    if (!scene()) return QRectF();
    const Scene& s = *scene();
    const PlaneBounds* b = nullptr;
    if (horizontal_ == Quantity::X && vertical_ == Quantity::V) b = &s.boundsXV;
    else if (horizontal_ == Quantity::Y && vertical_ == Quantity::X) b = &s.boundsYX;
    else if (horizontal_ == Quantity::Y && vertical_ == Quantity::V) b = &s.boundsYV;
    if (!b || !b->valid) return QRectF();
    QRectF r(QPointF(b->xLo, b->yLo), QPointF(b->xHi, b->yHi));
    // The reference run is drawn whole: the picture includes it.
    if (const QRectF f = overlay::referenceBounds(s, horizontal_, vertical_); s.reference && !f.isNull())
        r = QRectF(QPointF(std::min(r.left(), f.left()), std::min(r.top(), f.top())),
                   QPointF(std::max(r.right(), f.right()), std::max(r.bottom(), f.bottom())));
    return r;
}

}  // namespace stickslip::ui
