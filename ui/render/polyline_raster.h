// Fast painting of long, wide, antialiased polylines (trajectories of 20,000 samples and more).
//
// QPainter strokes a wide antialiased polyline by building its outline (a round or bevel join at
// every vertex) and filling it: about a microsecond per vertex, 20-30 ms for one orbit. This file
// has the two things the plot items use instead:
//
// - Screen-space decimation (Decimator, decimatePolyline, decimateColumns): the samples mapped to
//   device pixels, dropping those that land within half a pixel of the last kept one or within a
//   sixth of a pixel of the straight segment that replaces them, after keeping only the first,
//   lowest, highest and last sample of each pixel column for a function of time. First and last
//   points and the extremes of what was dropped are always kept, so the drawn line stays within a
//   fraction of a pixel of the full one.
// - PolylineRaster: draws polylines with round caps and joins straight into an image layer of the
//   raster paint engine. Each stroke is the union of its segments' capsules, with the coverage of
//   a pixel taken from its distance to the polyline (a one-pixel antialiasing ramp, as QPainter's
//   coverage of a straight edge), so a stroke never darkens where it overlaps itself, exactly as
//   QPainter's one-path stroke; later strokes are composited over earlier ones in order. A few
//   tens of nanoseconds per covered pixel.
//
// PolylineRaster works for painters on a raster device (widgets, pixmaps, images) with
// antialiasing and a world transform without rotation; anything else (SVG, PDF) keeps QPainter's
// own stroking, of the decimated polyline, so that vector output stays vector.
#pragma once

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QPolygonF>
#include <QRect>
#include <QRectF>
#include <QTransform>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

class QPainter;
class QPen;
class QwtScaleMap;

namespace stickslip::ui {

// Streaming screen-space decimation of a polyline in device pixels. A point is dropped when
// - it lies within `radius` of the last kept point (the dropped points' extremes, those reaching
//   beyond the box of the two kept points around them by more than radius / 2, are kept: the tip
//   of a turn), or
// - the polyline from the last kept point to it stays within `deviation` of the straight chord
//   (sleeve fitting: every dropped point within `deviation` of the segment that replaces it).
// The first and the last point are always kept. Points must come in sample order (`index`
// increasing); the result is appended to `out`.
class Decimator {
public:
    Decimator(QPolygonF* out, double radius, double deviation)
        : out_(out), radius2_(radius * radius), slack_(0.5 * radius), eps_(deviation) {}
    inline void add(const QPointF& p, int index);
    inline void finish();

private:
    struct Tagged {
        QPointF p;
        int i = -1;
    };
    inline void keep(const QPointF& p);
    inline void flushNear(const QPointF& to);
    static void appendInOrder(Tagged* t, int n, QPolygonF* out);

    QPolygonF* out_;
    double radius2_, slack_, eps_;
    bool have_ = false;
    QPointF anchor_;                       // the last kept point
    bool near_ = false;                    // points dropped within radius of the anchor
    Tagged ext_[4], lastNear_;             // their min x, max x, min y, max y, and the last one
    bool sleeve_ = false;                  // a chord is being extended
    QPointF left_, right_;                 // its admissible directions (unit vectors)
    Tagged candidate_;                     // its current end
    double maxDistance_ = 0.0;
};

// Decimation of samples [from, to] of a series: `sample(i, &x, &y)` gives sample i in plot
// coordinates (false: skip it), `toDevice(x, y)` its device position (non-finite: skipped).
// decimatePolyline feeds every sample to a Decimator; decimateColumns, for a series whose device x
// does not decrease with i (a function of time), only the first, the lowest, the highest and the
// last sample of each pixel column, in sample order. Both append to `out`.
template <class Sample, class ToDevice>
void decimatePolyline(Sample&& sample, int from, int to, ToDevice&& toDevice, double radius,
                      double deviation, QPolygonF* out);
template <class Sample, class ToDevice>
void decimateColumns(Sample&& sample, int from, int to, ToDevice&& toDevice, double radius,
                     double deviation, QPolygonF* out);

// A rendered layer kept by a plot item between paints: its pixels are reused (no allocation per
// paint), and a repaint with the same key (scales, canvas, device transform, data and style) only
// blits them (on widgets; an export renders once).
struct RasterLayer {
    struct Key {
        double maps[8] = {};
        QRectF canvas;
        QTransform device;
        quint64 content = 0;  // data and style, as the item sees them
        bool operator==(const Key& o) const;
    };
    // The key of a painting of `content` through the scale maps (everything of them that decides
    // where a sample lands) onto `canvas`, on a device of transform `device`.
    static Key keyFor(const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF& canvas,
                      const QTransform& device, quint64 content);
    QImage image;    // ARGB32_Premultiplied; transparent outside `dirty`
    QRect dirty;     // painted pixels, in image coordinates
    QPoint origin;   // device position of the image's pixel (0, 0)
    Key key;
    bool valid = false;  // image holds the painting for `key`

    void invalidate() { valid = false; }
    // Blits the layer when it holds the painting for `key` on a device worth caching for.
    bool blitIfValid(QPainter* painter, const Key& k) const;
    // Whether the painter's device is a widget or a pixmap (a widget's backing store).
    static bool worthCaching(const QPainter* painter);
};

class PolylineRaster {
public:
    // Whether polylines can be drawn on `painter` this way (see above).
    static bool usable(const QPainter* painter);

    // Starts painting `layer` afresh over `logicalRect` of the painter (clipped to its clip).
    PolylineRaster(QPainter* painter, const QRectF& logicalRect, RasterLayer* layer);
    // Starts painting `layer` afresh over `deviceRect` without a painter (any thread): logical
    // coordinates are device pixels, the opacity is 1. finish() then only marks the layer valid.
    PolylineRaster(const QRectF& deviceRect, RasterLayer* layer);

    // The painter's logical coordinates to device pixels, and the device width of `pen`.
    const QTransform& transform() const { return transform_; }
    double deviceWidth(const QPen& pen) const;

    // One stroke: the union of round-capped, round-joined segments through `points` (device
    // pixels), `width` device pixels wide, composited over what the layer holds.
    void stroke(const QPointF* points, int count, const QColor& color, double width);
    void stroke(const QPolygonF& points, const QColor& color, double width) {
        stroke(points.constData(), int(points.size()), color, width);
    }
    // A dashed polyline: `pattern` alternates dash and gap lengths in units of `width`, as
    // QPen::dashPattern(), starting with a dash at the first point; every dash is one stroke whose
    // round ends reach as far as a square cap's.
    void strokeDashed(const QPolygonF& points, const QColor& color, double width,
                      const QList<qreal>& pattern);

    // Draws the layer onto the painter and marks it valid for `key`.
    void finish(const RasterLayer::Key& key);

    // Draws the painted part of `layer` at its device position (bypassing the world transform).
    static void blit(QPainter* painter, const RasterLayer& layer);

private:
    void begin(QRectF device);
    struct Ink {
        float alpha255;  // 255 x the colour's alpha x the painter's opacity
        float r, g, b;
    };
    void segment(const QPointF& a, const QPointF& b, double radius, std::uint32_t id, const Ink& ink);

    QPainter* painter_;  // null when painting ahead (no painter)
    QTransform transform_;
    RasterLayer* layer_;
    std::vector<std::uint32_t>* marks_;  // stroke id << 8 | its coverage, per pixel
};

// A layer painted ahead of its paint, on the layers' own thread pool: once a view knows its
// scales and canvas (PlotView::setScene), the orbits of all its items are rasterized in parallel
// with each other, with the other views' and with the compute worker, and the GUI thread's paint
// only blits them. The painting is the same function as the paint's own, in the same device
// pixels (a paint whose device transform is an integer translation of the ahead painting takes it
// shifted), so the pixels are identical.
//
// The pool's threads run at idle priority: the GUI thread (laying out and painting the canvases
// meanwhile) and the display server it waits for take a core from them at once, instead of
// queueing behind them for a time slice. When a paint needs a layer, it paints one that has not
// started itself; one that is running it waits for, at most adoptWaitMs (a machine busy with
// other work may starve idle threads), and then paints the layer itself.
class LayerAhead {
public:
    // How long a paint waits for a layer being painted ahead before painting it itself.
    static constexpr int adoptWaitMs = 8;

    // Starts `draw` on the pool over `canvas` (logical coordinates = device pixels) for `key`
    // (key.device the identity). Whatever `draw` reads must stay alive in its captures; it may
    // run on two threads at once (the pool's and the paint's, after adoptWaitMs).
    static std::shared_ptr<LayerAhead> start(const QRectF& canvas, const RasterLayer::Key& key,
                                             std::function<void(PolylineRaster&)> draw);
    ~LayerAhead();

    // When this painting is the one `painter` needs for `key` (same scales, canvas and content,
    // a device transform that only translates by whole pixels): takes it (painting it now when
    // it has not started; waiting for it when it runs, as above), moves it into `layer`, valid
    // for `key`, and returns true. False: the caller paints the layer.
    bool adoptInto(RasterLayer* layer, const QPainter* painter, const RasterLayer::Key& key);

    // Whether views paint ahead (by default on machines of two cores or more; off, every layer
    // is painted by its paint, one view after another).
    static void setEnabled(bool on);
    static bool enabled();
    // Paintings started and adopted since the program started (benchmarks, tests).
    static unsigned long startedCount();
    static unsigned long adoptedCount();
    // The pool's threads (tests).
    static int poolThreads();

private:
    enum State : int { Queued, Running, Done, Taken };
    LayerAhead() = default;
    void paint();           // draws into layer_ on the calling thread
    RasterLayer::Key key_;  // what it paints (set before the job starts, never changed)
    QRectF canvas_;
    std::function<void(PolylineRaster&)> draw_;
    RasterLayer layer_;     // the painter's (pool or paint) until state_ is Done or Taken
    std::atomic<int> state_{Queued};
    std::mutex mutex_;      // with finished_: Running -> Done
    std::condition_variable finished_;
};

// ---- implementation of the inline parts --------------------------------------------------------

inline void Decimator::appendInOrder(Tagged* t, int n, QPolygonF* out) {
    for (int k = 1; k < n; ++k)  // insertion sort of at most four
        for (int m = k; m > 0 && t[m - 1].i > t[m].i; --m) std::swap(t[m - 1], t[m]);
    int last = -1;
    for (int k = 0; k < n; ++k)
        if (t[k].i >= 0 && t[k].i != last) {
            out->append(t[k].p);
            last = t[k].i;
        }
}

inline void Decimator::keep(const QPointF& p) {
    out_->append(p);
    anchor_ = p;
    have_ = true;
    near_ = false;
    sleeve_ = false;
}

inline void Decimator::flushNear(const QPointF& to) {
    if (!near_) return;
    const QPointF& a = anchor_;
    const double x0 = std::min(a.x(), to.x()) - slack_, x1 = std::max(a.x(), to.x()) + slack_;
    const double y0 = std::min(a.y(), to.y()) - slack_, y1 = std::max(a.y(), to.y()) + slack_;
    Tagged kept[4];
    int n = 0;
    for (const Tagged& e : ext_)
        if (e.p.x() < x0 || e.p.x() > x1 || e.p.y() < y0 || e.p.y() > y1) kept[n++] = e;
    if (n) appendInOrder(kept, n, out_);
}

inline void Decimator::add(const QPointF& p, int index) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return;
    if (!have_) {
        keep(p);
        return;
    }
    const double dx = p.x() - anchor_.x(), dy = p.y() - anchor_.y();
    const double d2 = dx * dx + dy * dy;
    if (!sleeve_) {
        if (d2 < radius2_) {  // near the anchor: dropped, its extremes remembered
            const Tagged t{p, index};
            if (!near_) {
                for (Tagged& e : ext_) e = t;
                near_ = true;
            } else {
                if (p.x() < ext_[0].p.x()) ext_[0] = t;
                if (p.x() > ext_[1].p.x()) ext_[1] = t;
                if (p.y() < ext_[2].p.y()) ext_[2] = t;
                if (p.y() > ext_[3].p.y()) ext_[3] = t;
            }
            lastNear_ = t;
            return;
        }
        // The first point beyond the radius starts a chord.
        const double d = std::sqrt(d2);
        const double ux = dx / d, uy = dy / d;
        const double s = std::min(1.0, eps_ / d), c = std::sqrt(1.0 - s * s);
        left_ = QPointF(ux * c - uy * s, ux * s + uy * c);    // u turned by +asin(eps / d)
        right_ = QPointF(ux * c + uy * s, -ux * s + uy * c);  // and by -asin(eps / d)
        sleeve_ = true;
        candidate_ = {p, index};
        maxDistance_ = d;
        return;
    }
    const double d = std::sqrt(d2);
    const double ux = dx / d, uy = dy / d;
    auto cross = [](double ax, double ay, double bx, double by) { return ax * by - ay * bx; };
    const bool inside = d >= maxDistance_ - eps_ && d > 0.0 &&
                        cross(right_.x(), right_.y(), ux, uy) >= 0.0 &&
                        cross(ux, uy, left_.x(), left_.y()) >= 0.0;
    if (inside) {
        const double s = std::min(1.0, eps_ / d), c = std::sqrt(1.0 - s * s);
        const QPointF l(ux * c - uy * s, ux * s + uy * c), r(ux * c + uy * s, -ux * s + uy * c);
        if (cross(left_.x(), left_.y(), l.x(), l.y()) < 0.0) left_ = l;     // l is clockwise of left
        if (cross(right_.x(), right_.y(), r.x(), r.y()) > 0.0) right_ = r;  // r is counter-clockwise
        candidate_ = {p, index};
        maxDistance_ = std::max(maxDistance_, d);
        return;
    }
    // p leaves the sleeve: the chord ends at the last point inside it, and p starts the next one.
    flushNear(candidate_.p);
    keep(candidate_.p);
    add(p, index);
}

inline void Decimator::finish() {
    if (!have_) return;
    if (sleeve_) {
        flushNear(candidate_.p);
        keep(candidate_.p);
    } else if (near_) {
        flushNear(lastNear_.p);
        if (out_->constLast() != lastNear_.p) keep(lastNear_.p);
    }
    have_ = false;
}

template <class Sample, class ToDevice>
void decimatePolyline(Sample&& sample, int from, int to, ToDevice&& toDevice, double radius,
                      double deviation, QPolygonF* out) {
    Decimator dec(out, radius, deviation);
    for (int i = from; i <= to; ++i) {
        double x, y;
        if (sample(i, &x, &y)) dec.add(toDevice(x, y), i);
    }
    dec.finish();
}

template <class Sample, class ToDevice>
void decimateColumns(Sample&& sample, int from, int to, ToDevice&& toDevice, double radius,
                     double deviation, QPolygonF* out) {
    Decimator dec(out, radius, deviation);
    struct Pt {
        QPointF p;
        int i;
    };
    bool open = false;
    long column = 0;
    Pt first{}, lo{}, hi{}, last{};
    auto flush = [&] {
        if (!open) return;
        Pt t[4] = {first, lo, hi, last};
        for (int k = 1; k < 4; ++k)
            for (int m = k; m > 0 && t[m - 1].i > t[m].i; --m) std::swap(t[m - 1], t[m]);
        int prev = -1;
        for (const Pt& q : t)
            if (q.i != prev) {
                dec.add(q.p, q.i);
                prev = q.i;
            }
    };
    for (int i = from; i <= to; ++i) {
        double x, y;
        if (!sample(i, &x, &y)) continue;
        const QPointF p = toDevice(x, y);
        if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
        const long c = static_cast<long>(std::floor(p.x()));
        const Pt t{p, i};
        if (!open || c != column) {
            flush();
            open = true;
            column = c;
            first = lo = hi = last = t;
            continue;
        }
        if (p.y() < lo.p.y()) lo = t;
        if (p.y() > hi.p.y()) hi = t;
        last = t;
    }
    flush();
    dec.finish();
}

}  // namespace stickslip::ui
