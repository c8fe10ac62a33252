#include "ui/render/polyline_raster.h"

#include <qwt_scale_map.h>

#include <QPaintDevice>
#include <QPaintEngine>
#include <QPainter>
#include <QPen>
#include <QThread>
#include <QThreadPool>

#include <array>
#include <chrono>
#include <iterator>
#include <limits>

namespace stickslip::ui {

namespace {

// Layers are at most this many pixels on a side (a sanity bound; exports are at most 20000).
constexpr int maxLayerSide = 20000;

// Per-thread scratch buffer, reused from paint to paint: for every layer pixel one word, the id of
// the stroke that last touched it (the upper 24 bits) and that stroke's coverage there (the lower
// 8): one load and one store per pixel. Stroke ids only grow, so a mark left by an earlier stroke
// (or paint) never matches the current one: nothing has to be cleared.
struct Scratch {
    std::vector<std::uint32_t> marks;
    std::uint32_t nextId = 1;
};
constexpr std::uint32_t maxStrokeId = 0xFFFFFFu;

// 1 / (255 - p) for the coverage p a stroke already put on a pixel (p < 255 where it is used).
const float* reciprocal255Minus() {
    static const auto table = [] {
        std::array<float, 256> t{};
        for (int p = 0; p < 255; ++p) t[std::size_t(p)] = 1.0f / float(255 - p);
        return t;
    }();
    return table.data();
}

std::atomic<unsigned long> aheadStarted{0}, aheadAdopted{0};
// With one core the pool's thread would only queue behind the GUI thread. With two, the map is
// computed beside the trajectories and both are done when the views paint: the second core is
// free for the layers (README, Speed).
std::atomic<bool> aheadEnabled{QThread::idealThreadCount() >= 2};

// The layers' own pool (LayerAhead), its threads at idle priority.
QThreadPool* aheadPool() {
    static QThreadPool* pool = [] {
        auto* p = new QThreadPool();
        p->setMaxThreadCount(std::max(1, QThread::idealThreadCount()));
        p->setThreadPriority(QThread::IdlePriority);
        p->setExpiryTimeout(-1);
        return p;
    }();
    return pool;
}

Scratch& scratch() {
    thread_local Scratch s;
    return s;
}

}  // namespace

bool PolylineRaster::usable(const QPainter* painter) {
    if (!painter || !painter->isActive()) return false;
    const QPaintEngine* engine = painter->paintEngine();
    if (!engine || engine->type() != QPaintEngine::Raster) return false;
    if (!painter->testRenderHint(QPainter::Antialiasing)) return false;
    if (painter->compositionMode() != QPainter::CompositionMode_SourceOver) return false;
    const QTransform t = painter->deviceTransform();
    if (t.type() > QTransform::TxScale) return false;
    // Equal scales in x and y (a round pen stays round).
    return std::abs(std::abs(t.m11()) - std::abs(t.m22())) <= 1e-6 * std::abs(t.m11());
}

PolylineRaster::PolylineRaster(QPainter* painter, const QRectF& logicalRect, RasterLayer* layer)
    : painter_(painter), transform_(painter->deviceTransform()), layer_(layer) {
    QRectF device = transform_.mapRect(logicalRect);
    if (painter->hasClipping()) device &= transform_.mapRect(painter->clipBoundingRect());
    begin(device);
}

PolylineRaster::PolylineRaster(const QRectF& deviceRect, RasterLayer* layer)
    : painter_(nullptr), layer_(layer) {
    begin(deviceRect);
}

void PolylineRaster::begin(QRectF device) {
    RasterLayer* layer = layer_;
    QRect r = device.toAlignedRect();
    r.setWidth(std::clamp(r.width(), 0, maxLayerSide));
    r.setHeight(std::clamp(r.height(), 0, maxLayerSide));
    layer->valid = false;
    layer->origin = r.topLeft();
    QImage& image = layer->image;
    if (r.isEmpty()) {
        image = QImage();
    } else if (image.size() != r.size() || image.format() != QImage::Format_ARGB32_Premultiplied) {
        image = QImage(r.size(), QImage::Format_ARGB32_Premultiplied);
        image.fill(0);
    } else if (!layer->dirty.isEmpty()) {  // clear what the last paint left
        const QRect d = layer->dirty & image.rect();
        for (int y = d.top(); y <= d.bottom(); ++y)
            std::fill_n(reinterpret_cast<std::uint32_t*>(image.scanLine(y)) + d.left(), d.width(), 0u);
    }
    layer->dirty = QRect();
    Scratch& s = scratch();
    const std::size_t n = std::size_t(r.width()) * std::size_t(r.height());
    if (s.marks.size() < n) s.marks.assign(n, 0);  // fresh zeros: no stroke has id 0
    marks_ = &s.marks;
}

double PolylineRaster::deviceWidth(const QPen& pen) const {
    double w = pen.widthF();
    if (w <= 0.0) w = 1.0;
    if (!pen.isCosmetic()) w *= std::sqrt(std::abs(transform_.m11() * transform_.m22()));
    return w;
}

void PolylineRaster::stroke(const QPointF* points, int count, const QColor& color, double width) {
    if (layer_->image.isNull() || count < 1 || !(width > 0.0)) return;
    Scratch& s = scratch();
    if (s.nextId > maxStrokeId) {  // wrapped (after 16 million strokes): start again
        std::fill(s.marks.begin(), s.marks.end(), 0u);
        s.nextId = 1;
    }
    const std::uint32_t id = s.nextId++;
    const float alpha = float(color.alphaF() * (painter_ ? painter_->opacity() : 1.0));
    if (!(alpha > 0.0f)) return;
    const Ink ink{255.0f * alpha, float(color.red()), float(color.green()), float(color.blue())};
    const double radius = 0.5 * width + 0.5;
    const QPointF o(layer_->origin);
    if (count == 1) {
        segment(points[0] - o, points[0] - o, radius, id, ink);
        return;
    }
    for (int k = 0; k + 1 < count; ++k) segment(points[k] - o, points[k + 1] - o, radius, id, ink);
}

void PolylineRaster::strokeDashed(const QPolygonF& points, const QColor& color, double width,
                                  const QList<qreal>& pattern) {
    double total = 0.0;
    for (qreal p : pattern) total += std::max<qreal>(p, 0.0);
    if (pattern.size() < 2 || !(total > 0.0)) {
        stroke(points, color, width);
        return;
    }
    int entry = 0;                                  // even: dash, odd: gap
    double left = std::max<qreal>(pattern[0], 0.0) * width;  // of the current entry
    QPolygonF dash;
    auto flush = [&] {
        if (dash.size() >= 2) stroke(dash, color, width);
        dash.clear();
    };
    for (int k = 0; k + 1 < points.size(); ++k) {
        QPointF a = points[k];
        const QPointF b = points[k + 1];
        double length = std::hypot(b.x() - a.x(), b.y() - a.y());
        if (!(length > 0.0)) continue;
        const QPointF unit = (b - a) / length;
        while (length > 0.0) {
            const double step = std::min(left, length);
            const QPointF end = a + unit * step;
            if (entry % 2 == 0) {
                if (dash.isEmpty()) dash << a;
                dash << end;
            }
            a = end;
            length -= step;
            left -= step;
            if (left <= 1e-9) {
                if (entry % 2 == 0) flush();
                entry = (entry + 1) % int(pattern.size());
                left = std::max<qreal>(pattern[entry], 0.0) * width;
            }
        }
    }
    flush();
}

void PolylineRaster::segment(const QPointF& a, const QPointF& b, double R, std::uint32_t id,
                             const Ink& ink) {
    QImage& image = layer_->image;
    const int W = image.width(), H = image.height();
    const double ax = a.x(), ay = a.y(), bx = b.x(), by = b.y();
    const double minY = std::min(ay, by) - R, maxY = std::max(ay, by) + R;
    const double minX = std::min(ax, bx) - R, maxX = std::max(ax, bx) + R;
    if (maxY < 0.0 || maxX < 0.0 || minY > H || minX > W) return;
    const int j0 = std::max(0, int(std::ceil(minY - 0.5)));
    const int j1 = std::min(H - 1, int(std::floor(maxY - 0.5)));
    if (j0 > j1) return;

    const double dx = bx - ax, dy = by - ay;
    const double L2 = dx * dx + dy * dy;
    const bool point = L2 < 1e-18;
    const double L = point ? 0.0 : std::sqrt(L2);
    const double invL2 = point ? 0.0 : 1.0 / L2;  // the pixel loop multiplies: no division there
    const double ux = point ? 1.0 : dx / L, uy = point ? 0.0 : dy / L;
    const bool alongX = std::abs(ux) > 1e-12, alongY = std::abs(uy) > 1e-12;
    const double invUx = alongX ? 1.0 / ux : 0.0, invUy = alongY ? 1.0 / uy : 0.0;
    const double R2 = R * R;
    const double inner = R - 1.0;
    const double inner2 = inner > 0.0 ? inner * inner : -1.0;
    const float alpha255 = ink.alpha255;
    const int full = int(1.0 * alpha255 + 0.5f);  // a fully covered pixel's (as c8 below)

    auto* bits = reinterpret_cast<std::uint32_t*>(image.bits());
    const qsizetype stride = image.bytesPerLine() / 4;
    std::uint32_t* marks = marks_->data();
    const std::uint32_t mine = id << 8;
    const float cr = ink.r, cg = ink.g, cb = ink.b;
    // The compositing below of coverage `full` over a transparent pixel, once per segment.
    const std::uint32_t fullPixel = [&] {
        const float f = float(full) / 255.0f;
        const auto channel = [f](float src) { return std::uint32_t(src * f + 0.5f); };
        return (channel(255.0f) << 24) | (channel(cr) << 16) | (channel(cg) << 8) | channel(cb);
    }();

    int touchedX0 = W, touchedX1 = -1;
    for (int j = j0; j <= j1; ++j) {
        const double cy = j + 0.5;
        // The row's span of the capsule: the two end discs and the band between them.
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (int e = 0; e < 2; ++e) {
            const double ex = e ? bx : ax, ey = e ? by : ay;
            const double t = cy - ey;
            if (std::abs(t) <= R) {
                const double h = std::sqrt(R2 - t * t);
                lo = std::min(lo, ex - h);
                hi = std::max(hi, ex + h);
            }
        }
        const double ry = cy - ay;
        if (!point) {
            double blo = -std::numeric_limits<double>::infinity(), bhi = -blo;
            bool empty = false;
            if (alongX) {  // 0 <= along-segment coordinate <= L
                const double x1 = ax - ry * uy * invUx, x2 = ax + (L - ry * uy) * invUx;
                blo = std::max(blo, std::min(x1, x2));
                bhi = std::min(bhi, std::max(x1, x2));
            } else {
                const double sAlong = ry * uy;
                empty = sAlong < 0.0 || sAlong > L;
            }
            if (alongY) {  // |across-segment coordinate| <= R
                const double x1 = ax + (ry * ux - R) * invUy, x2 = ax + (ry * ux + R) * invUy;
                blo = std::max(blo, std::min(x1, x2));
                bhi = std::min(bhi, std::max(x1, x2));
            } else {
                empty = empty || std::abs(ry * ux) > R;
            }
            if (!empty && blo <= bhi) {
                lo = std::min(lo, blo);
                hi = std::max(hi, bhi);
            }
        }
        if (!(lo <= hi)) continue;
        const int i0 = std::max(0, int(std::ceil(lo - 0.5)));
        const int i1 = std::min(W - 1, int(std::floor(hi - 0.5)));
        if (i0 > i1) continue;
        touchedX0 = std::min(touchedX0, i0);
        touchedX1 = std::max(touchedX1, i1);
        const double py = ry;
        const double pyDy = py * dy;
        std::uint32_t* row = bits + qsizetype(j) * stride;
        const std::size_t base = std::size_t(j) * std::size_t(W);
        for (int i = i0; i <= i1; ++i) {
            // A pixel this stroke already covers fully (most of a stroke's inside: its short
            // segments overlap) needs no distance: nothing can be added there.
            const std::size_t k = base + std::size_t(i);
            const std::uint32_t mark = marks[k];
            const int prev = (mark & ~0xFFu) == mine ? int(mark & 0xFFu) : 0;
            if (prev >= full) continue;
            const double px = i + 0.5 - ax;
            double t = (px * dx + pyDy) * invL2;  // 0 for a point
            t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
            const double qx = px - t * dx, qy = py - t * dy;
            const double d2 = qx * qx + qy * qy;
            double cov;
            if (d2 <= inner2) {
                cov = 1.0;
            } else {
                if (d2 >= R2) continue;
                cov = R - std::sqrt(d2);
                if (cov > 1.0) cov = 1.0;
            }
            const int c8 = int(cov * alpha255 + 0.5f);
            if (c8 <= 0) continue;
            if (c8 <= prev) continue;
            marks[k] = mine | std::uint32_t(c8);
            const std::uint32_t d = row[i];
            // A pixel nothing covered yet, fully covered now (most of a wide stroke's inside): the
            // ink itself, at its alpha.
            if (d == 0 && c8 == full) {
                row[i] = fullPixel;
                continue;
            }
            // Over-compositing of this stroke's extra coverage: with A1 what it already put here and
            // A2 what it now covers, d = d (1 - f) + c f with f = (A2 - A1) / (1 - A1).
            const float f = float(c8 - prev) * reciprocal255Minus()[std::size_t(prev)];
            const float da = float(d >> 24), dr = float((d >> 16) & 0xFF), dg = float((d >> 8) & 0xFF),
                        db = float(d & 0xFF);
            const auto mix = [f](float dst, float src) { return std::uint32_t(dst + (src - dst) * f + 0.5f); };
            row[i] = (mix(da, 255.0f) << 24) | (mix(dr, cr) << 16) | (mix(dg, cg) << 8) | mix(db, cb);
        }
    }
    if (touchedX1 >= touchedX0) layer_->dirty |= QRect(QPoint(touchedX0, j0), QPoint(touchedX1, j1));
}

void PolylineRaster::blit(QPainter* painter, const RasterLayer& layer) {
    if (layer.image.isNull() || layer.dirty.isEmpty()) return;
    painter->save();
    // World transform W and device transform T = W B: drawing with world B^-1 is drawing in
    // device pixels.
    const QTransform base = painter->worldTransform().inverted() * painter->deviceTransform();
    painter->setWorldTransform(base.inverted());
    painter->drawImage(QPointF(layer.origin + layer.dirty.topLeft()), layer.image, QRectF(layer.dirty));
    painter->restore();
}

void PolylineRaster::finish(const RasterLayer::Key& key) {
    layer_->key = key;
    if (!painter_) {  // painted ahead: LayerAhead::adoptInto decides where it is valid
        layer_->valid = true;
        return;
    }
    blit(painter_, *layer_);
    layer_->valid = RasterLayer::worthCaching(painter_);
}

std::shared_ptr<LayerAhead> LayerAhead::start(const QRectF& canvas, const RasterLayer::Key& key,
                                              std::function<void(PolylineRaster&)> draw) {
    std::shared_ptr<LayerAhead> ahead(new LayerAhead());
    ++aheadStarted;
    ahead->key_ = key;
    ahead->canvas_ = canvas;
    ahead->draw_ = std::move(draw);
    // The job holds the object, so an ahead painting nobody adopts any more finishes harmlessly.
    aheadPool()->start([ahead] {
        int queued = Queued;
        if (!ahead->state_.compare_exchange_strong(queued, Running)) return;  // taken by a paint
        ahead->paint();
        {
            const std::lock_guard<std::mutex> lock(ahead->mutex_);
            ahead->state_ = Done;
        }
        ahead->finished_.notify_all();
    });
    return ahead;
}

LayerAhead::~LayerAhead() = default;

void LayerAhead::paint() {
    PolylineRaster raster(canvas_, &layer_);
    draw_(raster);
    raster.finish(key_);
}

bool LayerAhead::adoptInto(RasterLayer* layer, const QPainter* painter, const RasterLayer::Key& key) {
    const QTransform& t = key.device;
    if (t.type() > QTransform::TxTranslate || t.dx() != std::round(t.dx()) ||
        t.dy() != std::round(t.dy()))
        return false;
    if (!painter || painter->opacity() != 1.0) return false;
    RasterLayer::Key same = key;
    same.device = key_.device;
    if (!(same == key_)) return false;
    int queued = Queued;
    if (state_.compare_exchange_strong(queued, Taken)) {
        paint();  // not started yet: painted here, now
    } else {
        std::unique_lock<std::mutex> lock(mutex_);
        if (!finished_.wait_for(lock, std::chrono::milliseconds(adoptWaitMs),
                                [this] { return state_.load() == Done; }))
            return false;  // still running on a thread that does not get a core
    }
    if (!layer_.valid) return false;
    *layer = std::move(layer_);
    layer_ = RasterLayer();
    layer->origin += QPoint(int(t.dx()), int(t.dy()));
    layer->key = key;
    layer->valid = RasterLayer::worthCaching(painter);
    ++aheadAdopted;
    return true;
}

void LayerAhead::setEnabled(bool on) { aheadEnabled = on; }
bool LayerAhead::enabled() { return aheadEnabled.load(); }
unsigned long LayerAhead::startedCount() { return aheadStarted.load(); }
unsigned long LayerAhead::adoptedCount() { return aheadAdopted.load(); }
int LayerAhead::poolThreads() { return aheadPool()->maxThreadCount(); }

bool RasterLayer::Key::operator==(const Key& o) const {
    for (int k = 0; k < 8; ++k)
        if (maps[k] != o.maps[k]) return false;
    return canvas == o.canvas && device == o.device && content == o.content;
}

RasterLayer::Key RasterLayer::keyFor(const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF& canvas,
                                     const QTransform& device, quint64 content) {
    Key key;
    const double maps[8] = {xMap.s1(), xMap.s2(), xMap.p1(), xMap.p2(),
                            yMap.s1(), yMap.s2(), yMap.p1(), yMap.p2()};
    std::copy(std::begin(maps), std::end(maps), std::begin(key.maps));
    key.canvas = canvas;
    key.device = device;
    key.content = content;
    return key;
}

bool RasterLayer::blitIfValid(QPainter* painter, const Key& k) const {
    if (!valid || !(key == k) || !worthCaching(painter)) return false;
    PolylineRaster::blit(painter, *this);
    return true;
}

bool RasterLayer::worthCaching(const QPainter* painter) {
    const QPaintDevice* d = painter ? painter->device() : nullptr;
    return d && (d->devType() == QInternal::Pixmap || d->devType() == QInternal::Widget);
}

}  // namespace stickslip::ui
