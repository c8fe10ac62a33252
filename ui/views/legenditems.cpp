#include "ui/views/legenditems.h"

#include "ui/style.h"

#include <qwt_clipper.h>
#include <qwt_graphic.h>
#include <qwt_legend_label.h>
#include <qwt_painter.h>
#include <qwt_plot.h>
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

// ---- legends ---------------------------------------------------------------------------------

CompactLegend::CompactLegend(QWidget* parent) : QwtLegend(parent) {
    setMaxColumns(0);  // as many as fit
    if (auto* grid = contentsWidget()->layout()) {
        grid->setSpacing(2);
        grid->setContentsMargins(0, 0, 0, 0);
    }
}

QWidget* CompactLegend::createWidget(const QwtLegendData& data) const {
    QWidget* w = QwtLegend::createWidget(data);
    if (auto* label = qobject_cast<QwtLegendLabel*>(w)) {
        label->setSpacing(4);
        label->setMargin(1);
        label->setIndent(2);
    }
    return w;
}

CanvasLegendItem::CanvasLegendItem(const QFont& font, Qt::Alignment alignment) {
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
    setFont(font);
    setAlignmentInCanvas(alignment);
    setMaxColumns(1);
    setMargin(4);
    setSpacing(1);
    setItemMargin(0);
    setItemSpacing(5);
    setBorderRadius(4);
    setBorderPen(QPen(style::frame(), 1.0));
    setBackgroundBrush(style::panel(215));
    setBackgroundMode(QwtPlotLegendItem::LegendBackground);
    setTextPen(QPen(style::ink()));
    setOffsetInCanvas(Qt::Horizontal | Qt::Vertical, 8);
    setZ(95);
}

void CanvasLegendItem::updateLegend(const QwtPlotItem* item, const QList<QwtLegendData>& data) {
    ++version_;
    QwtPlotLegendItem::updateLegend(item, data);
}

void CanvasLegendItem::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                            const QRectF& canvasRect) const {
    const QPaintEngine* engine = painter->paintEngine();
    const QTransform device = painter->deviceTransform();
    if (!RasterLayer::worthCaching(painter) || !engine || engine->type() != QPaintEngine::Raster ||
        device.type() > QTransform::TxScale) {
        QwtPlotLegendItem::draw(painter, xMap, yMap, canvasRect);
        return;
    }
    if (cachedVersion_ != version_ || cachedCanvas_ != canvasRect || cachedDevice_ != device) {
        cachedVersion_ = version_;
        cachedCanvas_ = canvasRect;
        cachedDevice_ = device;
        cached_ = QImage();
        const QRect box = geometry(canvasRect);
        if (!box.isEmpty()) {
            const QRect px = device.mapRect(QRectF(box)).toAlignedRect().adjusted(-2, -2, 2, 2);
            cached_ = QImage(px.size(), QImage::Format_ARGB32_Premultiplied);
            cached_.fill(0);
            if (painter->device()) {
                cached_.setDotsPerMeterX(qRound(painter->device()->logicalDpiX() / 0.0254));
                cached_.setDotsPerMeterY(qRound(painter->device()->logicalDpiY() / 0.0254));
            }
            QPainter p(&cached_);
            p.setRenderHints(painter->renderHints());
            p.setRenderHint(QPainter::Antialiasing, true);
            p.setFont(painter->font());
            p.setTransform(device * QTransform::fromTranslate(-px.left(), -px.top()));
            QwtPlotLegendItem::draw(&p, xMap, yMap, canvasRect);
            cachedOffset_ = px.topLeft();
        }
    }
    if (cached_.isNull()) return;
    painter->save();
    painter->setWorldTransform((painter->worldTransform().inverted() * device).inverted());
    painter->drawImage(cachedOffset_, cached_);
    painter->restore();
}

// ---- AdaptiveTextBox ---------------------------------------------------------------------------

AdaptiveTextBox::AdaptiveTextBox() {
    setItemAttribute(QwtPlotItem::Legend, false);
    setItemAttribute(QwtPlotItem::AutoScale, false);
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
    setZ(90);
}

int AdaptiveTextBox::rtti() const { return RttiAdaptiveTextBox; }

void AdaptiveTextBox::setVariants(const QList<QwtText>& variants, Qt::Alignment alignment) {
    bool same = variants.size() == variants_.size() && alignment == alignment_;
    for (int i = 0; same && i < variants.size(); ++i) same = variants[i] == variants_[i];
    if (same) return;
    variants_ = variants;
    alignment_ = alignment;
    textSizes_.clear();
    cachedVariant_ = -1;
    cached_ = QImage();
    itemChanged();
}

const QSizeF& AdaptiveTextBox::textSizeOf(int variant) const {
    // Measured when first asked for: a paint tries the variants longest first and stops at the
    // first that fits.
    if (textSizes_.size() != std::size_t(variants_.size()))
        textSizes_.assign(std::size_t(variants_.size()), QSizeF(-1, -1));
    QSizeF& size = textSizes_[std::size_t(variant)];
    if (!size.isValid()) size = variants_[variant].textSize();
    return size;
}

QRectF AdaptiveTextBox::boxFor(int variant, Qt::Alignment alignment, const QRectF& canvasRect) const {
    const QSizeF size = textSizeOf(variant) + QSizeF(2 * padding_, 2 * padding_);
    const QRectF area = canvasRect.adjusted(margin_, margin_, -margin_, -margin_);
    double x = area.left(), y = area.top();
    if (alignment & Qt::AlignRight) x = area.right() - size.width();
    else if (alignment & Qt::AlignHCenter) x = area.center().x() - size.width() / 2;
    if (alignment & Qt::AlignBottom) y = area.bottom() - size.height();
    else if (alignment & Qt::AlignVCenter) y = area.center().y() - size.height() / 2;
    return QRectF(QPointF(x, y), size);
}

void AdaptiveTextBox::drawFramed(QPainter* painter, const QwtText& text, const QRectF& box) const {
    if (fill_.style() != Qt::NoBrush || border_.style() != Qt::NoPen) {
        painter->save();
        painter->setRenderHint(QPainter::Antialiasing, true);
        painter->setBrush(fill_);
        painter->setPen(border_);
        const double half = 0.5 * border_.widthF();
        painter->drawRoundedRect(box.adjusted(half, half, -half, -half), radius_, radius_);
        painter->restore();
    }
    text.draw(painter, box.adjusted(padding_, padding_, -padding_, -padding_));
}

void AdaptiveTextBox::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                           const QRectF& canvasRect) const {
    lastVariant_ = -1;
    if (variants_.isEmpty()) return;
    int chosen = int(variants_.size()) - 1;
    QRectF box = boxFor(chosen, alignment_, canvasRect);
    const QList<Qt::Alignment> corners = QList<Qt::Alignment>{alignment_} + alternatives_;
    bool found = false;
    for (int i = 0; i < variants_.size() && !found; ++i) {
        for (Qt::Alignment corner : corners) {
            const QRectF b = boxFor(i, corner, canvasRect);
            if (b.width() > maxWidth_ * canvasRect.width() || b.height() > maxHeight_ * canvasRect.height())
                break;  // the same in every corner
            if (test_ && !test_(b, xMap, yMap)) continue;
            chosen = i;
            box = b;
            found = true;
            break;
        }
    }
    lastVariant_ = chosen;
    const QwtText& text = variants_[chosen];
    const QPaintEngine* engine = painter->paintEngine();
    const QTransform device = painter->deviceTransform();
    if (!RasterLayer::worthCaching(painter) || !engine || engine->type() != QPaintEngine::Raster ||
        device.type() > QTransform::TxScale) {
        drawFramed(painter, text, box);
        return;
    }
    if (cachedVariant_ != chosen || cachedSize_ != box.size() || cachedDevice_ != device) {
        cachedVariant_ = chosen;
        cachedSize_ = box.size();
        cachedDevice_ = device;
        const QTransform scale(device.m11(), 0, 0, device.m22(), 0, 0);
        const QSize px = scale.mapRect(QRectF(QPointF(0, 0), box.size())).toAlignedRect().size() + QSize(2, 2);
        cached_ = QImage(px, QImage::Format_ARGB32_Premultiplied);
        cached_.fill(0);
        if (painter->device()) {
            cached_.setDotsPerMeterX(qRound(painter->device()->logicalDpiX() / 0.0254));
            cached_.setDotsPerMeterY(qRound(painter->device()->logicalDpiY() / 0.0254));
        }
        QPainter p(&cached_);
        p.setRenderHints(painter->renderHints());
        p.setRenderHint(QPainter::Antialiasing, true);
        p.setTransform(scale);
        drawFramed(&p, text, QRectF(QPointF(0, 0), box.size()));
    }
    painter->save();
    painter->setWorldTransform((painter->worldTransform().inverted() * device).inverted());
    painter->drawImage(device.map(box.topLeft()).toPoint(), cached_);
    painter->restore();
}

}  // namespace stickslip::ui
