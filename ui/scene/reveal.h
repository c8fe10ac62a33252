// Predict, then reveal: in presentation mode the views first get the scene without its answer,
// so that the class can guess before the teacher reveals it (R).
#pragma once

#include "ui/scene/scene.h"

namespace stickslip::ui {

// A copy of `scene` without the orbit (the main and launched trajectories, and so the marks of
// their sticks) and without the map's answer (its fixed points, the fit's fixed point and the
// cobweb). What the class predicts from stays: the parameters, the initial state, the paper's sets
// (E_PD, E_PID, the sticking band), the friction law and the map's points. The plot bounds stay
// those of the motion, so revealing does not move the axes. Null for a null scene.
ScenePtr concealedScene(const ScenePtr& scene);

// Whether a scene is a concealed one (no orbit, no fixed points) – for tests and views' notes.
bool isConcealed(const Scene& scene);

}  // namespace stickslip::ui
