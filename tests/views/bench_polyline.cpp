// Not a test: the cost of drawing one trajectory in a view, through the explorer's own path
// (screen-space decimation + PolylineRaster, ui/render/polyline_raster.h) against Qwt's own
// (QwtPlotCurve with FilterPointsAggressive, i.e. QwtPointMapper's aggressive filter, and with
// the default FilterPoints), on the same canvas, pen and data: the Table 2 PID orbit of 20 s
// (20 001 samples) in the (x, v) plane, 3 px wide and antialiased, into an image the size of a
// dock at 1920x1080 (600 x 450) and of a full-screen view (1600 x 1000). Every paint is of new
// data (as after a parameter change), so no cache helps.
//
// bench_polyline [runs]   prints the median per path and the ratio.
#include "tests/views/viewscenes.h"

#include "ui/views/items/plot_items.h"

#include <qwt_plot_curve.h>
#include <qwt_scale_map.h>

#include <QElapsedTimer>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>

#include <algorithm>
#include <cstdio>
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

// Median milliseconds of drawing `curve` into an image of `size` (fresh data every run).
double timeCurve(QwtPlotCurve& curve, const QVector<QPointF>& points, QSize size, int runs,
                 QImage* last = nullptr) {
    double xLo = 1e300, xHi = -1e300, yLo = 1e300, yHi = -1e300;
    for (const QPointF& p : points) {
        xLo = std::min(xLo, p.x());
        xHi = std::max(xHi, p.x());
        yLo = std::min(yLo, p.y());
        yHi = std::max(yHi, p.y());
    }
    QwtScaleMap xMap, yMap;
    xMap.setScaleInterval(xLo, xHi);
    xMap.setPaintInterval(0, size.width());
    yMap.setScaleInterval(yLo, yHi);
    yMap.setPaintInterval(size.height(), 0);
    std::vector<double> ms;
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    for (int r = 0; r < runs; ++r) {
        curve.setSamples(points);  // new data: the curve's caches are invalid
        image.fill(Qt::white);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing, true);
        QElapsedTimer clock;
        clock.start();
        curve.draw(&painter, xMap, yMap, QRectF(QPointF(0, 0), QSizeF(size)));
        painter.end();
        ms.push_back(double(clock.nsecsElapsed()) / 1e6);
    }
    if (last) *last = image;
    return median(ms);
}

}  // namespace

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);
    const int runs = argc > 1 ? std::max(3, std::atoi(argv[1])) : 15;
    const ScenePtr scene = testscenes::pidScene();
    QVector<QPointF> points;
    const Trajectory& t = *scene->main;
    points.reserve(int(t.size()));
    for (std::size_t i = 0; i < t.size(); ++i) points.append(QPointF(t.x[i], t.v[i]));
    const QPen pen(QColor(0x00, 0x72, 0xB2), 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);

    std::printf("one trajectory of %d samples, 3 px, antialiased; median of %d paints of new data\n",
                int(points.size()), runs);
    std::printf("%-12s %16s %22s %18s\n", "size", "explorer path", "Qwt FilterAggressive", "Qwt FilterPoints");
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
        const double a = timeCurve(own, points, size, runs);
        const double b = timeCurve(aggressive, points, size, runs);
        const double c = timeCurve(plain, points, size, runs);
        std::printf("%4dx%-7d %13.2f ms %19.2f ms %15.2f ms   (Qwt aggressive / explorer: %.1fx)\n",
                    size.width(), size.height(), a, b, c, b / a);
    }
    return 0;
}
