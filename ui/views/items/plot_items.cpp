#include "ui/views/items/plot_common.h"
#include "ui/views/items/trajectory_items.h"

#include "ui/style/style.h"

#include <qwt_clipper.h>
#include <qwt_graphic.h>
#include <qwt_legend_label.h>
#include <qwt_painter.h>
#include <qwt_plot.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <QPaintEngine>
#include <QLayout>
#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>
#include <cstring>


namespace stickslip::ui {

const std::vector<double>& column(const Trajectory& t, Quantity q) {
    switch (q) {
    case Quantity::T: return t.t;
    case Quantity::Y: return t.y;
    case Quantity::X: return t.x;
    case Quantity::V: return t.v;
    case Quantity::Friction: return t.friction;
    case Quantity::Control: return t.u;
    }
    return t.t;
}

int stateIndex(Quantity q) {
    switch (q) {
    case Quantity::Y: return 0;
    case Quantity::X: return 1;
    case Quantity::V: return 2;
    default: return -1;
    }
}


std::vector<ModeRun> modeRuns(const Trajectory& t) {
    std::vector<ModeRun> runs;
    const size_t n = std::min(t.mode.size(), t.t.size());
    size_t i = 0;
    while (i < n) {
        size_t j = i + 1;
        while (j < n && t.mode[j] == t.mode[i]) ++j;
        runs.push_back({i, j, t.mode[i]});
        i = j;
    }
    return runs;
}

// ---- factories -------------------------------------------------------------------------------

std::vector<QwtPlotCurve*> addModeLegend(QwtPlot* plot) {
    std::vector<QwtPlotCurve*> curves;
    for (Mode m : {Mode::Stick, Mode::SlipPositive, Mode::SlipNegative}) {
        auto* c = new QwtPlotCurve(style::modeLabel(m));
        c->setPen(QPen(style::modeColor(m), style::plotPenWidth(3.0)));
        c->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
        c->setItemAttribute(QwtPlotItem::AutoScale, false);
        c->setLegendIconSize(legendIconSize());
        c->attach(plot);
        curves.push_back(c);
    }
    return curves;
}

QwtPlotCurve* addCurve(QwtPlot* plot, const QString& title, const QPen& pen, double z) {
    auto* c = new SmoothCurve(title);
    c->setPen(pen);
    c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    c->setItemAttribute(QwtPlotItem::Legend, !title.isEmpty());
    c->setItemAttribute(QwtPlotItem::AutoScale, false);
    c->setLegendAttribute(QwtPlotCurve::LegendShowLine, pen.style() != Qt::NoPen);
    c->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    c->setLegendIconSize(legendIconSize());
    c->setZ(z);
    c->attach(plot);
    return c;
}

QwtSymbol* makeSymbol(QwtSymbol::Style s, const QColor& fill, const QColor& outline, int sizePx,
                      double outlineWidth) {
    // The theme's marker scale (projector: larger) and the window's presentation scale.
    const int size = style::plotMarkerSize(sizePx);
    return new QwtSymbol(s, fill.isValid() ? QBrush(fill) : QBrush(Qt::NoBrush),
                         QPen(outline, outlineWidth * style::textScale()), QSize(size, size));
}

void setPoints(QwtPlotCurve* curve, const std::vector<QPointF>& points) {
    curve->setSamples(QVector<QPointF>(points.begin(), points.end()));
}

void setItemShown(QwtPlotItem* item, bool shown) {
    item->setVisible(shown);
    item->setItemAttribute(QwtPlotItem::Legend, shown && !item->title().isEmpty());
}

}  // namespace stickslip::ui

namespace stickslip::ui {

QwtPlotMarker* addPlayheadMarker(QwtPlot* plot) {
    auto* m = new QwtPlotMarker(QStringLiteral("now"));
    m->setZ(60);
    m->setItemAttribute(QwtPlotItem::Legend, false);
    m->setSymbol(makeSymbol(QwtSymbol::Ellipse, style::modeColor(Mode::Stick), style::ink(), playheadMarkerSize, 2.5));
    m->setVisible(false);
    m->attach(plot);
    return m;
}

void placePlayheadMarker(QwtPlotMarker* marker, QPointF p, Mode mode) {
    const QColor fill = style::modeColor(mode);
    if (!marker->symbol() || marker->symbol()->brush().color() != fill)
        marker->setSymbol(makeSymbol(QwtSymbol::Ellipse, fill, style::ink(), playheadMarkerSize, 2.5));
    marker->setValue(p);
    marker->setVisible(true);
}

}  // namespace stickslip::ui
