// What the plot items of the Qwt views share: the quantities of a Trajectory, the items' rtti
// values, the legend icon size, runs of equal mode, and small factories for legend swatches,
// segments and marker sets.
#pragma once

#include "ui/scene/scene.h"
#include "ui/render/polyline_raster.h"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_item.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_seriesitem.h>
#include <qwt_series_data.h>
#include <qwt_series_store.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QPen>
#include <QPointF>

#include <functional>
#include <utility>
#include <vector>

class QwtPlot;
class QPolygonF;

class QwtPlotMarker;

namespace stickslip::ui {

// The quantities a Trajectory stores per sample.
enum class Quantity { T, Y, X, V, Friction, Control };
const std::vector<double>& column(const Trajectory& t, Quantity q);
// Index of a phase-space quantity in State (y, x, v): 0, 1, 2; -1 for the others.
int stateIndex(Quantity q);

// Rtti values of the items below (Qwt reserves values >= Rtti_PlotUserItem for applications).
enum ItemRtti {
    RttiModeTrajectory = QwtPlotItem::Rtti_PlotUserItem + 1,
    RttiStickingBand,
    RttiVerticalBands,
    RttiInfiniteLine,
    RttiModeRibbon,
    RttiAdaptiveTextBox,
};

// The size of a legend entry's icon (pixels at 96 dpi).
inline QSize legendIconSize() { return QSize(22, 12); }

// Runs of equal Mode in a trajectory: (first sample, one past the last sample, mode).
struct ModeRun {
    size_t begin = 0, end = 0;
    Mode mode = Mode::Stick;
};
std::vector<ModeRun> modeRuns(const Trajectory& t);

// Three legend-only curves, one per Mode (stick, slip+, slip-) in style colours: the one mode
// legend every view shows. Returns them so a view can hide them.
std::vector<QwtPlotCurve*> addModeLegend(QwtPlot* plot);

// A curve of the given points (small sets: segments, markers, cobwebs) attached to `plot`.
QwtPlotCurve* addCurve(QwtPlot* plot, const QString& title, const QPen& pen, double z);
QwtSymbol* makeSymbol(QwtSymbol::Style style, const QColor& fill, const QColor& outline,
                      int sizePx, double outlineWidth = 1.5);
void setPoints(QwtPlotCurve* curve, const std::vector<QPointF>& points);
// The playback marker of the 2-D views: a large ring in the mode's colour with a black outline,
// drawn above every curve; hidden until placed.
QwtPlotMarker* addPlayheadMarker(QwtPlot* plot);
// Places it at `p` in the colour of `mode` (the symbol is replaced only when the mode changes).
void placePlayheadMarker(QwtPlotMarker* marker, QPointF p, Mode mode);
constexpr int playheadMarkerSize = 18;

// Shows or hides an item together with its legend entry.
void setItemShown(QwtPlotItem* item, bool shown);

}  // namespace stickslip::ui
