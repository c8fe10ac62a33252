// PhasePlaneView: a projection of the phase space (y, x, v) onto two of its coordinates, shared by
// the (x, v), (y, x) and (y, v) views. It draws the main and the launched trajectories coloured by
// mode (one ModeTrajectoryItem each, reading the Trajectory arrays in place), their start points,
// the stick entries of Trajectory::events, the mode legend, and turns on click-to-launch: a click
// at (a, b) asks for a trajectory from the initial state with these two coordinates replaced.
// Subclasses add the paper's sets for their plane. Autoscaling shows the Scene's bounds of the plane.
#pragma once

#include "ui/views/items/plot_items.h"
#include "ui/views/frame/plot_view.h"

#include <memory>
#include <optional>
#include <vector>

class QwtPlotCurve;
class QwtPlotMarker;

namespace stickslip::ui {

class PhaseOverlay;

class PhasePlaneView : public PlotView {
    Q_OBJECT
public:
    PhasePlaneView(Quantity horizontal, Quantity vertical, QWidget* parent = nullptr);
    ~PhasePlaneView() override;
    // The limit cycle's highlight and the reference run (ui/views/items/cycle_overlay.h).
    const PhaseOverlay& overlay() const { return *overlay_; }

    Quantity horizontal() const { return horizontal_; }
    Quantity vertical() const { return vertical_; }
    // The initial state a click at plot coordinates `p` launches from (with `scene`'s initial state
    // supplying the coordinate not shown).
    State stateAt(QPointF p) const;

    // Symbol, name and unit of a phase coordinate: ("x", "m"), ("v", "m/s"), ("y", "m·s").
    static QString symbol(Quantity q);
    static QString unit(Quantity q);
    static QString axisTitle(Quantity q);

protected:
    void updateItems(const Scene& scene) final;
    QRectF dataBounds() const override;
    // The paper's sets of this plane (equilibria, band, notes).
    virtual void updateDecorations(const Scene& scene) = 0;
    // Size of the stick-entry markers in pixels (0 hides them).
    virtual int stickMarkerSize() const { return 7; }
    // The marker at the main trajectory's state at the playhead.
    void updatePlayhead(const Scene& scene) override;

    QPointF project(const State& z) const;
    // The text box that names the highlight and the reference (ids of subclasses stay below it).
    static constexpr int overlayKeyId = 50;
    void updateOverlayKey(const Scene& scene);
    // Whether a box (canvas coordinates) covers none of the trajectories' samples (a test for
    // setTextBox: a note must not hide the orbits).
    bool boxAvoidsTrajectories(const QRectF& box, const QwtScaleMap& xMap, const QwtScaleMap& yMap) const;

private:
    Quantity horizontal_, vertical_;
    ModeTrajectoryItem* main_ = nullptr;
    std::vector<ModeTrajectoryItem*> launched_;
    QwtPlotCurve* mainStart_ = nullptr;
    QwtPlotCurve* launchedStarts_ = nullptr;
    QwtPlotCurve* stickEntries_ = nullptr;
    QwtPlotMarker* playhead_ = nullptr;
    std::unique_ptr<PhaseOverlay> overlay_;
};

}  // namespace stickslip::ui
