#include "core/cobweb.h"

#include <algorithm>
#include <cmath>

namespace stickslip {

MapInterpolant::MapInterpolant(const MapResult& map) {
    for (const MapPoint& p : map.points)
        if (p.returned && std::isfinite(p.next)) points_.emplace_back(p.x, p.next);
    std::sort(points_.begin(), points_.end());
}

bool MapInterpolant::covers(double x) const {
    return points_.size() >= 2 && x >= points_.front().first && x <= points_.back().first;
}

double MapInterpolant::operator()(double x) const {
    if (points_.empty()) return 0.0;
    auto it = std::lower_bound(points_.begin(), points_.end(), x,
                               [](const std::pair<double, double>& p, double v) { return p.first < v; });
    if (it == points_.begin()) return points_.front().second;
    if (it == points_.end()) return points_.back().second;
    const auto& b = *it;
    const auto& a = *(it - 1);
    const double w = b.first > a.first ? (x - a.first) / (b.first - a.first) : 0.0;
    return a.second + w * (b.second - a.second);
}

Cobweb cobweb(const MapResult& map, double x0, const CobwebOptions& options) {
    const MapInterpolant interp(map);
    Cobweb web;
    web.onPoints = interp.covers(x0);
    if (!web.onPoints && !map.fit.valid) return web;
    const double range = std::max(map.options.to - map.options.from, 1e-9);
    double x = x0;
    web.path.emplace_back(x, x);
    for (int k = 0; k < options.maxSteps; ++k) {
        if (web.onPoints && !interp.covers(x)) break;
        const double next = web.onPoints ? interp(x) : map.fit(x);
        if (!std::isfinite(next)) break;
        if (!web.onPoints && (next < map.options.from - options.fitReach * range ||
                              next > map.options.to + options.fitReach * range))
            break;
        web.path.emplace_back(x, next);
        web.path.emplace_back(next, next);
        ++web.steps;
        if (std::abs(next - x) < options.tolerance * range) break;
        x = next;
    }
    return web;
}

}  // namespace stickslip
