// ScenePresenter: which scene each view draws, and in what order the views render it. The one
// place that knows the compute worker's timing (a partial scene whose map is moments away is not
// drawn twice: ComputeWorker::slowMapMs) and the views' cost (those that leave long polylines
// rasterizing on the pool render their pictures last, so that the pool has them done).
//
// The window decides which views are on screen; the presenter decides what they get:
// - present(views): the model's new scene to each of `views`, then every view's picture rendered
//   now (View::prepaint), the light ones first, those with heavyAheadSamples or more on the pool
//   last, in the pool's order;
// - push(view, force): the model's scene to one view unless it already draws it (or, for a
//   partial scene, nothing it draws would change); `force`: whenever it is a different scene
//   (an export, a copy, a view re-created);
// - the concealed scene (ui/scene/reveal.h) while the answer is hidden;
// - panelFollows(): whether the analysis panel shows the scene now (complete, or the map slow).
#pragma once

#include "ui/scene/scene.h"

#include <QHash>

#include <functional>
#include <utility>
#include <vector>

namespace stickslip::ui {

class ExplorerModel;
class View;

class ScenePresenter {
public:
    // A view that leaves at least this many samples rasterizing on the thread pool renders its
    // picture after those that leave fewer.
    static constexpr long heavyAheadSamples = 2000;

    // `revealed`: whether the views draw the answer now (false: the concealed scene, until Reveal).
    ScenePresenter(const ExplorerModel* model, std::function<bool()> revealed)
        : model_(model), revealed_(std::move(revealed)) {}

    void present(const std::vector<View*>& views);
    void push(View* view, bool force = false);
    // The view draws nothing given so far (re-created, or to be redrawn from scratch).
    void forget(View* view) { shown_.remove(view); }
    void clear() { shown_.clear(); }

    bool panelFollows() const;

private:
    const ExplorerModel* model_;
    struct Shown {
        ScenePtr scene;         // the scene the view last got
        bool complete = false;  // whether what it shows is that request's complete result
    };
    QHash<View*, Shown> shown_;
    std::function<bool()> revealed_;
};

}  // namespace stickslip::ui
