// Not a test: the cost of drawing one trajectory in a view, through the explorer's own path
// (screen-space decimation + PolylineRaster, ui/render/polyline_raster.h) against Qwt's own
// (QwtPlotCurve with FilterPointsAggressive, i.e. QwtPointMapper's aggressive filter, and with
// the default FilterPoints), on the same canvas, pen and data: the Table 2 PID orbit of 20 s
// (20 001 samples) in the (x, v) plane, 3 px wide and antialiased, into an image the size of a
// dock at 1920x1080 (600 x 450) and of a full-screen view (1600 x 1000). Every paint is of new
// data (as after a parameter change), so no cache helps.
//
// Two more rows draw the polygon the explorer's path strokes (the same screen-space decimation,
// mapPolyline) without PolylineRaster: through QPainter::drawPolyline, and as the samples of a
// QwtPlotCurve (in plot coordinates, Qwt's default FilterPoints; QwtPainter's rounding of vertices
// to whole pixels off, so that they stay where the decimation put them, and with it on, Qwt's
// default, as a note). Their times include the decimation, as the explorer's path does; what the
// decimation alone costs, and how far each picture is from the explorer's, is printed too.
//
// bench_polyline [runs [folder]]   prints the median per path and the ratios (and writes the last
//                                  picture of each path to the folder).
#include "tests/views/viewscenes.h"

#include "ui/views/items/plot_items.h"

#include <qwt_painter.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_map.h>
#include <qwt_series_data.h>

#include <QElapsedTimer>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The scales that fit `points` into an image of `size`.
void fitMaps(const QVector<QPointF>& points, QSize size, QwtScaleMap* xMap, QwtScaleMap* yMap) {
    double xLo = 1e300, xHi = -1e300, yLo = 1e300, yHi = -1e300;
    for (const QPointF& p : points) {
        xLo = std::min(xLo, p.x());
        xHi = std::max(xHi, p.x());
        yLo = std::min(yLo, p.y());
        yHi = std::max(yHi, p.y());
    }
    xMap->setScaleInterval(xLo, xHi);
    xMap->setPaintInterval(0, size.width());
    yMap->setScaleInterval(yLo, yHi);
    yMap->setPaintInterval(size.height(), 0);
}

// Median milliseconds of `paint(painter)` into an antialiased image of `size`; `prepare()` runs
// before each paint, outside the clock. The last paint's image goes to *last when given.
template <class Prepare, class Paint>
double timePaint(QSize size, int runs, Prepare&& prepare, Paint&& paint, QImage* last = nullptr) {
    std::vector<double> ms;
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    for (int r = 0; r < runs; ++r) {
        prepare();
        image.fill(Qt::white);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing, true);
        QElapsedTimer clock;
        clock.start();
        paint(&painter);
        painter.end();
        ms.push_back(double(clock.nsecsElapsed()) / 1e6);
    }
    if (last) *last = image;
    return median(ms);
}

// The share of pixels in which two images differ, and their largest difference in one channel.
QString difference(const QImage& a, const QImage& b) {
    long differ = 0;
    int largest = 0;
    for (int y = 0; y < a.height(); ++y) {
        const QRgb* p = reinterpret_cast<const QRgb*>(a.constScanLine(y));
        const QRgb* q = reinterpret_cast<const QRgb*>(b.constScanLine(y));
        for (int x = 0; x < a.width(); ++x) {
            if (p[x] == q[x]) continue;
            ++differ;
            largest = std::max({largest, std::abs(qRed(p[x]) - qRed(q[x])), std::abs(qGreen(p[x]) - qGreen(q[x])),
                                std::abs(qBlue(p[x]) - qBlue(q[x]))});
        }
    }
    return QStringLiteral("%1% of the pixels differ, by at most %2")
        .arg(100.0 * double(differ) / (double(a.width()) * a.height()), 0, 'f', 2).arg(largest);
}

// Median milliseconds of drawing `curve` into an image of `size` (fresh data every run).
double timeCurve(QwtPlotCurve& curve, const QVector<QPointF>& points, QSize size, int runs,
                 QImage* last = nullptr) {
    QwtScaleMap xMap, yMap;
    fitMaps(points, size, &xMap, &yMap);
    const QRectF canvas(QPointF(0, 0), QSizeF(size));
    return timePaint(
        size, runs, [&] { curve.setSamples(points); },  // new data: the curve's caches are invalid
        [&](QPainter* painter) { curve.draw(painter, xMap, yMap, canvas); }, last);
}

}  // namespace

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);
    const int runs = argc > 1 ? std::max(3, std::atoi(argv[1])) : 15;
    const QString folder = argc > 2 ? QString::fromLocal8Bit(argv[2]) : QString();
    const ScenePtr scene = testscenes::pidScene();
    QVector<QPointF> points;
    const Trajectory& t = *scene->main;
    points.reserve(int(t.size()));
    for (std::size_t i = 0; i < t.size(); ++i) points.append(QPointF(t.x[i], t.v[i]));
    const QPen pen(QColor(0x00, 0x72, 0xB2), 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);

    std::printf("one trajectory of %d samples, 3 px, antialiased; median of %d paints of new data\n",
                int(points.size()), runs);
    std::printf("%-12s %16s %22s %18s %22s %22s\n", "size", "explorer path", "Qwt FilterAggressive",
                "Qwt FilterPoints", "decimated drawPolyline", "decimated QwtPlotCurve");
    std::vector<QString> notes;
    for (QSize size : {QSize(600, 450), QSize(1600, 1000)}) {
        SmoothCurve own;
        own.setPen(pen);
        own.setRenderHint(QwtPlotItem::RenderAntialiased, true);
        QwtPlotCurve aggressive;
        aggressive.setPen(pen);
        aggressive.setRenderHint(QwtPlotItem::RenderAntialiased, true);
        aggressive.setPaintAttribute(QwtPlotCurve::FilterPoints, false);
        aggressive.setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, true);
        QwtPlotCurve plain;
        plain.setPen(pen);
        plain.setRenderHint(QwtPlotItem::RenderAntialiased, true);
        QImage ownImage, polylineImage, curveImage;
        const double a = timeCurve(own, points, size, runs, &ownImage);
        const double b = timeCurve(aggressive, points, size, runs);
        const double c = timeCurve(plain, points, size, runs);

        // The explorer's decimated polygon (device pixels), drawn without PolylineRaster.
        QwtScaleMap xMap, yMap;
        fitMaps(points, size, &xMap, &yMap);
        const QwtPointSeriesData series(points);
        const int last = int(points.size()) - 1;
        const QPolygonF decimated = mapPolyline(series, xMap, yMap, 0, last);
        const double decimation = timePaint(size, runs, [] {}, [&](QPainter*) {
            const QPolygonF polygon = mapPolyline(series, xMap, yMap, 0, last);
            if (polygon.isEmpty()) std::abort();
        });
        const double d = timePaint(size, runs, [] {}, [&](QPainter* painter) {
            const QPolygonF polygon = mapPolyline(series, xMap, yMap, 0, last);
            painter->setPen(pen);
            painter->setBrush(Qt::NoBrush);
            painter->drawPolyline(polygon);
        }, &polylineImage);
        // As QwtPlotCurve samples: the decimated vertices back in plot coordinates, decimated
        // again every paint (new data).
        QwtPlotCurve decimatedCurve;
        decimatedCurve.setPen(pen);
        decimatedCurve.setRenderHint(QwtPlotItem::RenderAntialiased, true);
        const QRectF canvas(QPointF(0, 0), QSizeF(size));
        auto drawDecimatedCurve = [&](QPainter* painter) {
            const QPolygonF polygon = mapPolyline(series, xMap, yMap, 0, last);
            QVector<QPointF> samples;
            samples.reserve(polygon.size());
            for (const QPointF& q : polygon)
                samples.append(QPointF(xMap.invTransform(q.x()), yMap.invTransform(q.y())));
            decimatedCurve.setSamples(samples);
            decimatedCurve.draw(painter, xMap, yMap, canvas);
        };
        const bool rounding = QwtPainter::roundingAlignment();
        QwtPainter::setRoundingAlignment(false);
        const double e = timePaint(size, runs, [] {}, drawDecimatedCurve, &curveImage);
        QwtPainter::setRoundingAlignment(true);
        QImage roundedImage;
        const double rounded = timePaint(size, runs, [] {}, drawDecimatedCurve, &roundedImage);
        QwtPainter::setRoundingAlignment(rounding);
        std::printf("%4dx%-7d %13.2f ms %19.2f ms %15.2f ms %19.2f ms %19.2f ms   (Qwt aggressive / explorer: "
                    "%.1fx; drawPolyline / explorer: %.1fx; decimated QwtPlotCurve / explorer: %.1fx)\n",
                    size.width(), size.height(), a, b, c, d, e, b / a, d / a, e / a);
        notes.push_back(QStringLiteral("%1x%2: the decimated polygon has %3 vertices; decimation alone %4 ms")
                            .arg(size.width()).arg(size.height()).arg(decimated.size())
                            .arg(decimation, 0, 'f', 2));
        if (!folder.isEmpty()) {
            const QString stem = QStringLiteral("%1/%2x%3-").arg(folder).arg(size.width()).arg(size.height());
            ownImage.save(stem + QStringLiteral("explorer.png"));
            polylineImage.save(stem + QStringLiteral("drawpolyline.png"));
            curveImage.save(stem + QStringLiteral("qwtplotcurve.png"));
            roundedImage.save(stem + QStringLiteral("qwtplotcurve-rounded.png"));
        }
        notes.push_back(QStringLiteral("%1x%2: against the explorer's pixels, drawPolyline: %3; decimated "
                                       "QwtPlotCurve: %4")
                            .arg(size.width()).arg(size.height())
                            .arg(difference(ownImage, polylineImage), difference(ownImage, curveImage)));
        notes.push_back(QStringLiteral("%1x%2: decimated QwtPlotCurve with its vertices rounded to whole pixels "
                                       "(Qwt's default): %3 ms; %4")
                            .arg(size.width()).arg(size.height()).arg(rounded, 0, 'f', 2)
                            .arg(difference(ownImage, roundedImage)));
    }
    for (const QString& n : notes) std::printf("%s\n", qPrintable(n));
    return 0;
}
