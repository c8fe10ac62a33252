// The Scene's own functions: bounds that grow by points and by other bounds, the list of its
// trajectories.
#include "ui/scene/scene.h"

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

void PlaneBounds::include(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    if (!valid) {
        xLo = xHi = x;
        yLo = yHi = y;
        valid = true;
        return;
    }
    xLo = std::min(xLo, x);
    xHi = std::max(xHi, x);
    yLo = std::min(yLo, y);
    yHi = std::max(yHi, y);
}

void PlaneBounds::include(const PlaneBounds& o) {
    if (!o.valid) return;
    include(o.xLo, o.yLo);
    include(o.xHi, o.yHi);
}

std::vector<const Trajectory*> Scene::trajectories() const {
    std::vector<const Trajectory*> all;
    all.reserve(1 + launched.size());
    all.push_back(main.get());
    for (const TrajectoryPtr& t : launched) all.push_back(t.get());
    return all;
}

}  // namespace stickslip::ui
