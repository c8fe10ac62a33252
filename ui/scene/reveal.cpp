#include "ui/scene/reveal.h"

namespace stickslip::ui {

ScenePtr concealedScene(const ScenePtr& scene) {
    if (!scene) return nullptr;
    auto hidden = std::make_shared<Scene>(*scene);
    hidden->main = std::make_shared<const Trajectory>();
    hidden->launched.clear();
    hidden->launchedStarts.clear();
    if (hidden->map) {
        hidden->map->fixedPoints.clear();
        hidden->map->fitFixed = FitFixedPoint{};
    }
    hidden->cobweb = Cobweb{};
    hidden->paperCase.reset();  // the paper's fixed point would give the answer away
    hidden->showCycle = false;  // so would the limit cycle's highlight
    return hidden;
}

bool isConcealed(const Scene& scene) {
    return scene.main->size() == 0 && scene.launched.empty() &&
           (!scene.map || (scene.map->fixedPoints.empty() && !scene.map->fitFixed.found)) &&
           scene.cobweb.path.empty();
}

}  // namespace stickslip::ui
