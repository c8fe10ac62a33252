// The limit cycle's highlight and the pinned reference run, as plot items of their own (drawn
// under the current runs, so the views' trajectory items and their caches are untouched).
//
// - CycleHighlightItem: one period of the limit cycle (Scene::cycle->periodSamples) as a thick,
//   translucent band under the orbit; legend "limit cycle (period T s)".
// - ReferenceTrajectoryItem: the reference's run in the mode colours, desaturated and dashed;
//   legend "reference: <summary>".
// - PhaseOverlay: both for one projection of the phase space (the three phase planes).
// Pen widths are pixels at 96 dpi: exports scale them with the painter, as every other item.
#pragma once

#include "ui/scene/scene.h"
#include "ui/views/items/plot_common.h"
#include "ui/render/polyline_raster.h"
#include "ui/views/items/trajectory_items.h"

#include <qwt_plot_item.h>

#include <QColor>
#include <QPen>
#include <QPointF>
#include <QRectF>
#include <QString>

#include <memory>
#include <vector>

class QwtPlot;

namespace stickslip::ui {

namespace overlay {
// A violet that none of the mode, band or fit colours use, translucent so the orbit shows through.
QColor cycleHighlightColor();
constexpr double cycleHighlightWidth = 13.0;  // px at 96 dpi: about six orbit widths
// The mode colour, desaturated towards grey and lightened: the same meaning, muted.
QColor referenceColor(Mode mode);
QColor referenceGrey();                        // for the reference's single-colour items
QPen referencePen(const QColor& colour, double width);  // dashed
QString cycleLegend(const CycleReport& cycle);          // "limit cycle (period 1.52 s)"
QString referenceLegend(const Scene& scene);            // "reference: b = 2 N·s/m" (what differs)
// The reference's bounds in a plane of the scene (invalid when it has none).
QRectF referenceBounds(const Scene& scene, Quantity horizontal, Quantity vertical);
}  // namespace overlay

enum OverlayRtti {
    RttiCycleHighlight = QwtPlotItem::Rtti_PlotUserItem + 40,
    RttiReferenceTrajectory,
};

class CycleHighlightItem : public QwtPlotItem, public PaintsAhead {
public:
    CycleHighlightItem();
    int rtti() const override { return RttiCycleHighlight; }
    void setPoints(std::vector<QPointF> points);
    const std::vector<QPointF>& points() const { return *points_; }
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;
    int paintAhead(const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF& canvasRect) override;
    QwtGraphic legendIcon(int index, const QSizeF& size) const override;

private:
    // Shared with a painting ahead, which may outlive a setPoints.
    std::shared_ptr<const std::vector<QPointF>> points_;
    quint64 serial_ = 0;          // changes with the points (the raster layer's key)
    mutable RasterLayer layer_;   // wide strokes are slow in QPainter: PolylineRaster, cached
    mutable std::shared_ptr<LayerAhead> ahead_;
};

class ReferenceTrajectoryItem : public QwtPlotItem {
public:
    ReferenceTrajectoryItem();
    int rtti() const override { return RttiReferenceTrajectory; }
    // `keepAlive` holds the trajectory's arrays; null clears.
    void setTrajectory(ScenePtr keepAlive, const Trajectory* trajectory, Quantity horizontal,
                       Quantity vertical);
    void setPenWidth(double width) { width_ = width; }
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;
    QwtGraphic legendIcon(int index, const QSizeF& size) const override;

private:
    ScenePtr keepAlive_;
    const Trajectory* trajectory_ = nullptr;
    Quantity horizontal_ = Quantity::X, vertical_ = Quantity::V;
    double width_ = 2.0;
    quint64 serial_ = 0;
    mutable RasterLayer layer_;
};

// The highlight and the reference of a phase plane (horizontal, vertical) on `plot`.
class PhaseOverlay {
public:
    PhaseOverlay(QwtPlot* plot, Quantity horizontal, Quantity vertical);
    void update(const ScenePtr& keepAlive, const Scene& scene);
    CycleHighlightItem* highlight() const { return highlight_; }
    ReferenceTrajectoryItem* reference() const { return reference_; }

private:
    Quantity horizontal_, vertical_;
    CycleHighlightItem* highlight_ = nullptr;
    ReferenceTrajectoryItem* reference_ = nullptr;
};

}  // namespace stickslip::ui
