// Plot items for the paper's sets and levels: the sticking band S of eq. (10), translucent
// vertical bands (stick intervals, the Karnopp band |v| <= alpha) and infinite straight lines.
#pragma once

#include "ui/scene/scene.h"
#include "ui/render/polyline_raster.h"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_item.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_seriesitem.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_series_data.h>
#include <qwt_series_store.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QPen>
#include <QPointF>

#include <functional>
#include <utility>
#include <vector>
#include "ui/views/items/plot_common.h"

class QwtPlot;
class QPolygonF;

namespace stickslip::ui {

// The sticking band S of eq. (10) in the (y, x) plane (horizontal axis y, vertical axis x):
// y_L <= y + r x <= y_H with r = K_p / K_i, filled with style::stickingBandFill and bordered by its
// two lines. Infinite: drawn over whatever part of the plane is visible; not autoscaled.
class StickingBandItem : public QwtPlotItem {
public:
    StickingBandItem();
    int rtti() const override { return RttiStickingBand; }
    void setBand(double r, double yL, double yH);
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;
    QwtGraphic legendIcon(int index, const QSizeF& size) const override;

private:
    double r_ = 0.1, yL_ = -0.04, yH_ = 0.04;
};

// Translucent vertical bands over intervals of the horizontal axis (stick intervals in time, the
// Karnopp band |v| <= alpha), each at least minPixelWidth wide so that a tiny interval stays
// visible. One item for any number of intervals.
class VerticalBandsItem : public QwtPlotItem {
public:
    explicit VerticalBandsItem(const QString& title = {});
    int rtti() const override { return RttiVerticalBands; }
    void setIntervals(std::vector<std::pair<double, double>> intervals);
    void setBrush(const QBrush& brush) { brush_ = brush; }
    void setBorderPen(const QPen& pen) { pen_ = pen; }
    void setMinPixelWidth(double w) { minPixelWidth_ = w; }
    const std::vector<std::pair<double, double>>& intervals() const { return intervals_; }
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;
    QwtGraphic legendIcon(int index, const QSizeF& size) const override;

private:
    std::vector<std::pair<double, double>> intervals_;
    QBrush brush_;
    QPen pen_ = QPen(Qt::NoPen);
    double minPixelWidth_ = 0.0;
};

// A band between two values of one axis (vertical: an interval of the horizontal axis, e.g. the
// Karnopp band |v| <= alpha; horizontal: of the vertical axis): Qwt's own zone item, drawn at
// least minPixelWidth wide so that a tiny interval stays visible, with a legend swatch of its
// fill and border.
class BandZoneItem : public QwtPlotZoneItem {
public:
    explicit BandZoneItem(const QString& title = {});
    void setMinPixelWidth(double px) { minPixelWidth_ = px; }
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;
    QwtGraphic legendIcon(int index, const QSizeF& size) const override;

private:
    double minPixelWidth_ = 0.0;
};

// The straight line through `point` with direction `direction`, across the whole canvas.
class InfiniteLineItem : public QwtPlotItem {
public:
    explicit InfiniteLineItem(const QString& title = {});
    int rtti() const override { return RttiInfiniteLine; }
    void setLine(QPointF point, QPointF direction);
    void setPen(const QPen& pen) { pen_ = pen; }
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;
    QwtGraphic legendIcon(int index, const QSizeF& size) const override;

private:
    QPointF point_{0, 0}, direction_{1, 1};
    QPen pen_;
};

}  // namespace stickslip::ui
