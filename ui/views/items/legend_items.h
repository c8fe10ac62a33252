// Legends and text boxes of the Qwt views: the compact legend below a plot, the legend as a box
// in a corner of the canvas, and boxed texts that pick the variant that fits.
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

#include <map>
#include <functional>
#include <utility>
#include <vector>
#include "ui/views/items/plot_common.h"

class QwtPlot;
class QPolygonF;

namespace stickslip::ui {

// The legend below a plot, compact: as many columns as fit, small gaps, no scroll bars.
class CompactLegend : public QwtLegend {
public:
    explicit CompactLegend(QWidget* parent = nullptr);

protected:
    QWidget* createWidget(const QwtLegendData& data) const override;
};

// The legend as a translucent box in a corner of the canvas. Its picture is rendered once per
// legend change, canvas size and device transform and blitted on later paints (rich-text labels
// cost about a millisecond each to lay out); vector devices get it drawn directly.
class CanvasLegendItem : public QwtPlotLegendItem {
public:
    CanvasLegendItem(const QFont& font, Qt::Alignment alignment);
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;
    void updateLegend(const QwtPlotItem* item, const QList<QwtLegendData>& data) override;
    // Where the box is for this canvas (logical coordinates).
    QRect boxFor(const QRectF& canvasRect) const { return geometry(canvasRect); }
    // Entries rendered afresh by the last render of the picture (the others were copied from
    // the entry cache), for the tests.
    int lastEntriesRendered() const { return entriesRendered_; }
    // An entry's size from its label and icon: measured once per label (the layout asks for it on
    // every render, a rich-text layout each time).
    QSize minimumSize(const QwtLegendData& data) const override;

protected:
    // While the picture is rendered, each entry (icon and label) is taken from a cache keyed by
    // its content, so that a new scene that changes one label renders that one only.
    void drawLegendData(QPainter* painter, const QwtPlotItem* item, const QwtLegendData& data,
                        const QRectF& rect) const override;

private:
    struct Entry {
        QImage image;
        bool used = false;
    };
    mutable std::map<quint64, Entry> entries_;
    mutable std::map<quint64, QSize> sizes_;
    mutable bool renderingPicture_ = false;
    mutable int entriesRendered_ = 0;
    quint64 version_ = 0;
    mutable quint64 cachedVersion_ = ~0ull;
    mutable QRectF cachedCanvas_;
    mutable QTransform cachedDevice_;
    mutable QImage cached_;
    mutable QPoint cachedOffset_;
};

// A boxed text in a corner of the canvas with variants, longest first: at each paint it shows the
// first variant whose box fits the canvas (at most maxWidth / maxHeight of it) and, when a test
// is set, passes it (e.g. covers no data), trying the corner it was given and then the
// alternative corners; when none does, the last variant in the first corner. The picture of the
// chosen variant is cached like CanvasLegendItem's.
class AdaptiveTextBox : public QwtPlotItem {
public:
    // True when the box (device rectangle of the canvas painter) may be drawn there.
    using Test = std::function<bool(const QRectF& box, const QwtScaleMap& xMap, const QwtScaleMap& yMap)>;

    AdaptiveTextBox();
    int rtti() const override;
    void setVariants(const QList<QwtText>& variants, Qt::Alignment alignment);
    void setTest(Test test) { test_ = std::move(test); }
    void setAlternativeAlignments(const QList<Qt::Alignment>& alignments) { alternatives_ = alignments; }
    void setMaxFraction(double width, double height) {
        maxWidth_ = width;
        maxHeight_ = height;
    }
    void setMargin(int px) { margin_ = px; }
    // The box around the text: fill, border, corner radius and the padding inside it (pixels).
    void setFrame(const QBrush& fill, const QPen& border, double radius, double padding) {
        fill_ = fill;
        border_ = border;
        radius_ = radius;
        padding_ = padding;
    }
    // The variant chosen by the last paint (-1: none), for the tests.
    int lastVariant() const { return lastVariant_; }
    const QList<QwtText>& variants() const { return variants_; }

    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override;

private:
    QRectF boxFor(int variant, Qt::Alignment alignment, const QRectF& canvasRect) const;
    // The variants' text sizes, each measured once per setVariants when first needed (a rich-text
    // layout each: measured at every paint they cost more than the rest of the canvas).
    const QSizeF& textSizeOf(int variant) const;

    QList<QwtText> variants_;
    Qt::Alignment alignment_ = Qt::AlignTop | Qt::AlignLeft;
    QList<Qt::Alignment> alternatives_;
    Test test_;
    double maxWidth_ = 0.95, maxHeight_ = 0.6;
    int margin_ = 10;
    QBrush fill_ = Qt::NoBrush;
    QPen border_ = Qt::NoPen;
    double radius_ = 0.0, padding_ = 0.0;
    void drawFramed(QPainter* painter, const QwtText& text, const QRectF& box) const;
    mutable int lastVariant_ = -1;
    mutable std::vector<QSizeF> textSizes_;
    mutable int cachedVariant_ = -1;
    mutable QSizeF cachedSize_;
    mutable QTransform cachedDevice_;
    mutable QImage cached_;
};

}  // namespace stickslip::ui
