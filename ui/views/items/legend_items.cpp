#include "ui/views/items/legend_items.h"

#include "ui/style/style.h"

#include <qwt_clipper.h>
#include <qwt_graphic.h>
#include <qwt_legend_label.h>
#include <qwt_painter.h>
#include <qwt_painter_command.h>
#include <qwt_plot.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <QPaintEngine>
#include <QPainterPath>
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
            for (auto& [key, entry] : entries_) entry.used = false;
            entriesRendered_ = 0;
            renderingPicture_ = true;
            QwtPlotLegendItem::draw(&p, xMap, yMap, canvasRect);
            renderingPicture_ = false;
            for (auto e = entries_.begin(); e != entries_.end();)  // keep what this picture shows
                e = e->second.used ? std::next(e) : entries_.erase(e);
            cachedOffset_ = px.topLeft();
        }
    }
    if (cached_.isNull()) return;
    painter->save();
    painter->setWorldTransform((painter->worldTransform().inverted() * device).inverted());
    painter->drawImage(cachedOffset_, cached_);
    painter->restore();
}

namespace {

// FNV-1a over the words of what an entry shows.
struct Signature {
    quint64 h = 1469598103934665603ull;
    void add(quint64 v) {
        for (int k = 0; k < 8; ++k) {
            h ^= (v >> (8 * k)) & 0xFFu;
            h *= 1099511628211ull;
        }
    }
    void add(double v) {
        quint64 bits = 0;
        std::memcpy(&bits, &v, sizeof bits);
        add(bits);
    }
    void add(const QString& s) {
        add(quint64(s.size()));
        for (const QChar c : s) add(quint64(c.unicode()));
    }
    void add(const QColor& c) { add(quint64(c.rgba64())); }
    void add(const QPen& pen) {
        add(pen.color());
        add(pen.widthF());
        add(quint64(pen.style()) | quint64(pen.capStyle()) << 8 | quint64(pen.joinStyle()) << 16 |
            quint64(pen.isCosmetic()) << 24 | quint64(pen.brush().style()) << 32);
        if (pen.style() == Qt::CustomDashLine)
            for (const qreal d : pen.dashPattern()) add(double(d));
    }
    void add(const QBrush& brush) {
        add(brush.color());
        add(quint64(brush.style()));
    }
};

// Everything a legend icon paints: its commands (paths, images, state changes), so that an
// entry's cached picture is reused only for the same icon.
void addIcon(Signature& s, const QwtGraphic& icon) {
    s.add(icon.defaultSize().width());
    s.add(icon.defaultSize().height());
    for (const QwtPainterCommand& c : icon.commands()) {
        s.add(quint64(c.type()) + 7);
        switch (c.type()) {
        case QwtPainterCommand::Path: {
            const QPainterPath& path = *c.path();
            s.add(quint64(path.fillRule()));
            for (int i = 0; i < path.elementCount(); ++i) {
                const QPainterPath::Element e = path.elementAt(i);
                s.add(quint64(e.type));
                s.add(e.x);
                s.add(e.y);
            }
            break;
        }
        case QwtPainterCommand::Pixmap:
            s.add(quint64(c.pixmapData()->pixmap.cacheKey()));
            s.add(c.pixmapData()->rect.x()), s.add(c.pixmapData()->rect.y());
            s.add(c.pixmapData()->rect.width()), s.add(c.pixmapData()->rect.height());
            break;
        case QwtPainterCommand::Image:
            s.add(quint64(c.imageData()->image.cacheKey()));
            s.add(c.imageData()->rect.x()), s.add(c.imageData()->rect.y());
            s.add(c.imageData()->rect.width()), s.add(c.imageData()->rect.height());
            break;
        case QwtPainterCommand::State: {
            const QwtPainterCommand::StateData& d = *c.stateData();
            s.add(quint64(d.flags));
            s.add(d.pen);
            s.add(d.brush);
            s.add(quint64(d.renderHints) | quint64(d.compositionMode) << 16);
            s.add(d.opacity);
            for (const double m : {d.transform.m11(), d.transform.m12(), d.transform.m21(),
                                   d.transform.m22(), d.transform.dx(), d.transform.dy()})
                s.add(m);
            break;
        }
        default:
            break;
        }
    }
}

}  // namespace

QSize CanvasLegendItem::minimumSize(const QwtLegendData& data) const {
    Signature s;
    const QwtText title = data.title();
    s.add(title.text());
    s.add(quint64(title.renderFlags()));
    s.add(font().key());
    s.add(quint64(data.icon().defaultSize().width()) << 32 | quint64(data.icon().defaultSize().height()));
    s.add(quint64(itemMargin()) | quint64(itemSpacing()) << 16);
    auto found = sizes_.find(s.h);
    if (found != sizes_.end()) return found->second;
    if (sizes_.size() > 256) sizes_.clear();  // labels of many scenes: start again
    const QSize size = QwtPlotLegendItem::minimumSize(data);
    sizes_.emplace(s.h, size);
    return size;
}

void CanvasLegendItem::drawLegendData(QPainter* painter, const QwtPlotItem* item,
                                      const QwtLegendData& data, const QRectF& rect) const {
    const QTransform device = painter->deviceTransform();
    const QRectF target = device.mapRect(rect);
    const auto whole = [](double v) { return std::abs(v - std::round(v)) < 1e-9; };
    if (!renderingPicture_ || device.type() > QTransform::TxScale || !whole(target.x()) ||
        !whole(target.y()) || !whole(target.width()) || !whole(target.height()) || target.isEmpty()) {
        QwtPlotLegendItem::drawLegendData(painter, item, data, rect);
        return;
    }
    Signature s;
    addIcon(s, data.icon());
    const QwtText title = data.title();
    s.add(title.text());
    s.add(quint64(title.renderFlags()));
    s.add(title.color());
    s.add(quint64(reinterpret_cast<quintptr>(item)));  // its title's text format is the item's
    s.add(rect.width()), s.add(rect.height());
    s.add(device.m11()), s.add(device.m22());
    s.add(font().key());
    s.add(textPen());
    s.add(quint64(itemMargin()) | quint64(itemSpacing()) << 16);
    s.add(quint64(painter->renderHints()));
    Entry& entry = entries_[s.h];
    if (entry.image.isNull()) {
        entry.image = QImage(target.size().toSize(), QImage::Format_ARGB32_Premultiplied);
        entry.image.fill(0);
        if (painter->device()) {
            entry.image.setDotsPerMeterX(qRound(painter->device()->logicalDpiX() / 0.0254));
            entry.image.setDotsPerMeterY(qRound(painter->device()->logicalDpiY() / 0.0254));
        }
        QPainter p(&entry.image);
        p.setRenderHints(painter->renderHints());
        p.setFont(painter->font());
        p.setTransform(device * QTransform::fromTranslate(-target.x(), -target.y()));
        QwtPlotLegendItem::drawLegendData(&p, item, data, rect);
        ++entriesRendered_;
    }
    entry.used = true;
    painter->save();
    painter->setWorldTransform((painter->worldTransform().inverted() * device).inverted());
    painter->drawImage(target.topLeft(), entry.image);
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
