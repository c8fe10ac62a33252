// Not a test: the stick intervals of the time series (translucent vertical bands, one per stick of
// the Table 2 PID orbit, 20 s) drawn three ways on a 900 x 450 canvas, median of `runs`:
//  - VerticalBandsItem, the explorer's item: one item, one row of pixels composited and stretched;
//  - one QwtPlotZoneItem per interval;
//  - QwtPlotZoneItems of the intervals merged where they meet within a pixel.
//   bench_bands [runs]
#include "tests/views/viewscenes.h"

#include "ui/style/style.h"
#include "ui/views/items/band_line_items.h"
#include "ui/views/items/plot_common.h"

#include <qwt_plot_zoneitem.h>
#include <qwt_scale_map.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

using namespace stickslip;
using namespace stickslip::ui;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    const int runs = argc > 1 ? std::max(1, atoi(argv[1])) : 51;
    const ScenePtr scene = testscenes::pidScene("table2");
    const Trajectory& t = *scene->main;
    std::vector<std::pair<double, double>> stuck;
    for (const ModeRun& run : modeRuns(t))
        if (run.mode == Mode::Stick) stuck.emplace_back(t.t[run.begin], t.t[std::min(run.end, t.size() - 1)]);

    const QRectF canvas(0, 0, 900, 450);
    QwtScaleMap xMap, yMap;
    xMap.setPaintInterval(canvas.left(), canvas.right());
    xMap.setScaleInterval(t.t.front(), t.t.back());
    yMap.setPaintInterval(canvas.bottom(), canvas.top());
    yMap.setScaleInterval(-1, 1);
    QColor fill = style::modeColor(Mode::Stick);
    fill.setAlpha(40);

    VerticalBandsItem ours;
    ours.setBrush(fill);
    ours.setIntervals(stuck);
    std::vector<std::unique_ptr<QwtPlotZoneItem>> zones, merged;
    for (const auto& [a, b] : stuck) {
        zones.push_back(std::make_unique<QwtPlotZoneItem>());
        zones.back()->setOrientation(Qt::Vertical);
        zones.back()->setBrush(fill);
        zones.back()->setInterval(a, b);
    }
    // Merged where the gap between two intervals is under a pixel.
    const double pixel = (t.t.back() - t.t.front()) / canvas.width();
    for (const auto& [a, b] : stuck) {
        if (!merged.empty() && a - merged.back()->interval().maxValue() < pixel) {
            merged.back()->setInterval(merged.back()->interval().minValue(), b);
            continue;
        }
        merged.push_back(std::make_unique<QwtPlotZoneItem>());
        merged.back()->setOrientation(Qt::Vertical);
        merged.back()->setBrush(fill);
        merged.back()->setInterval(a, b);
    }

    QImage image(canvas.size().toSize(), QImage::Format_ARGB32_Premultiplied);
    auto time = [&](const std::function<void(QPainter*)>& draw) {
        std::vector<double> ms;
        for (int k = 0; k < runs; ++k) {
            image.fill(Qt::white);
            QPainter p(&image);
            QElapsedTimer clock;
            clock.start();
            draw(&p);
            ms.push_back(double(clock.nsecsElapsed()) / 1e6);
        }
        return median(ms);
    };
    const double a = time([&](QPainter* p) { ours.draw(p, xMap, yMap, canvas); });
    const double b = time([&](QPainter* p) {
        for (const auto& z : zones) z->draw(p, xMap, yMap, canvas);
    });
    const double c = time([&](QPainter* p) {
        for (const auto& z : merged) z->draw(p, xMap, yMap, canvas);
    });
    std::printf("%zu stick intervals on a %dx%d canvas, median of %d runs:\n", stuck.size(),
                int(canvas.width()), int(canvas.height()), runs);
    std::printf("  VerticalBandsItem (one row composited, stretched)  %.3f ms\n", a);
    std::printf("  one QwtPlotZoneItem per interval                   %.3f ms\n", b);
    std::printf("  QwtPlotZoneItems merged within a pixel (%zu)        %.3f ms\n", merged.size(), c);
    return 0;
}
