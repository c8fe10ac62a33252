#include "ui/views/items/direction_field_item.h"

#include "ui/style/style.h"

#include "core/direction_field.h"

#include <qwt_scale_map.h>
#include <qwt_vectorfield_symbol.h>

#include <QPen>

#include <cmath>

namespace stickslip::ui {

DirectionFieldItem::DirectionFieldItem(const QString& title) : QwtPlotVectorField(title) {
    setItemAttribute(QwtPlotItem::Legend, !title.isEmpty());
    setItemAttribute(QwtPlotItem::AutoScale, false);
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
    setLegendIconSize(QSize(22, 12));
    setSymbol(new QwtVectorFieldArrow(5.0, 1.2));
    const QColor grey = style::mix(style::background(), style::ink(), 0.4);  // light grey on white
    setPen(QPen(grey, 1.0));
    setBrush(grey);
    setIndicatorOrigin(OriginCenter);
    setMagnitudeMode(MagnitudeAsLength, true);
    setMagnitudeScaleFactor(1.0);
    setArrowLength(arrowPx_);
    setZ(7);
}

void DirectionFieldItem::setArrowLength(double px) {
    arrowPx_ = px;
    setMinArrowLength(px);
    setMaxArrowLength(px);
}

void DirectionFieldItem::setField(const DirectionField& field) {
    QVector<QwtVectorFieldSample> samples;
    samples.reserve(int(field.arrows.size()));
    for (const FieldArrow& a : field.arrows) {
        if (!std::isfinite(a.dx) || !std::isfinite(a.dv)) continue;
        samples.append(QwtVectorFieldSample(a.x, a.v, a.dx, a.dv));
    }
    setSamples(samples);
}

void DirectionFieldItem::drawSeries(QPainter* painter, const QwtScaleMap& xMap,
                                    const QwtScaleMap& yMap, const QRectF& canvasRect, int from,
                                    int to) const {
    kx_ = xMap.sDist() > 0.0 ? xMap.pDist() / xMap.sDist() : 1.0;
    ky_ = yMap.sDist() > 0.0 ? yMap.pDist() / yMap.sDist() : 1.0;
    QwtPlotVectorField::drawSeries(painter, xMap, yMap, canvasRect, from, to);
}

void DirectionFieldItem::drawSymbol(QPainter* painter, double x, double y, double vx,
                                    double vy) const {
    // The direction on screen, scaled to the arrow's length (the magnitude is the length).
    const double sx = vx * kx_, sy = vy * ky_;
    const double n = std::hypot(sx, sy);
    if (!(n > 0.0) || !std::isfinite(n)) return;
    QwtPlotVectorField::drawSymbol(painter, x, y, arrowPx_ * sx / n, arrowPx_ * sy / n);
}

}  // namespace stickslip::ui
