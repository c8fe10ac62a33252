#include "ui/window/scene_presenter.h"

#include "ui/compute/compute_worker.h"
#include "ui/model/explorer_model.h"
#include "ui/model/playback_clock.h"
#include "ui/scene/reveal.h"
#include "ui/views/frame/view.h"

namespace stickslip::ui {

void ScenePresenter::present(const std::vector<View*>& views) {
    // Each view gets the scene; those with long polylines start their layers on the thread pool
    // (LayerAhead), which takes them in that order. Then every view renders its picture now, so
    // that the window's paint only copies them: first those with little or nothing on the pool,
    // while the pool starts on the others', then the others in the pool's order, so that their
    // layers are most likely done (one not started yet the view paints itself).
    std::vector<View*> light, heavy;
    for (View* v : views) {
        push(v);
        (v->aheadSamples() >= heavyAheadSamples ? heavy : light).push_back(v);
    }
    if (heavy.empty()) return;
    light.insert(light.end(), heavy.begin(), heavy.end());
    for (View* v : light)
        if (v->isVisible()) v->prepaint();
}

void ScenePresenter::push(View* v, bool force) {
    const ScenePtr scene = model_->scene();
    if (!scene) return;
    const bool complete = model_->sceneComplete();
    Shown& shown = shown_[v];
    if (shown.scene == scene) return;
    // The complete scene again with "real or the band's?" added: no view draws that; with the
    // map's wide scan added, only the views that show the map do.
    if (!force && scene->originUpdate && (!scene->mapScanUpdate || !v->needsMap()) && shown.scene &&
        shown.complete && shown.scene->generation == scene->generation) {
        shown.scene = scene;
        return;
    }
    if (!force && shown.scene) {
        if (!v->needsMap()) {
            // A complete scene differs from the partial one of its request only in the map: a
            // view without the map already shows it.
            if (complete && !shown.complete && shown.scene->generation == scene->generation) {
                shown.complete = true;
                return;
            }
        } else if (!complete && model_->lastComputeMilliseconds() < ComputeWorker::slowMapMs) {
            return;  // the new map is moments away: one redraw, with it
        }
    }
    shown.scene = scene;
    shown.complete = complete;
    v->setPlayhead(model_->playback()->time());
    v->setScene(revealed_() ? scene : concealedScene(scene));
}

bool ScenePresenter::panelFollows() const {
    // The panel's numbers follow the complete scene (its map section needs the map), or the
    // partial one when the map is slow to come.
    return model_->sceneComplete() || model_->lastComputeMilliseconds() >= ComputeWorker::slowMapMs;
}

}  // namespace stickslip::ui
