// PaintedView: a view drawn by QPainter alone (the mechanism and the loop diagram): the scene and
// the playhead stored, the widget painted by the one paint entry, nothing to zoom. Subclasses
// draw everything in paint() from the scene and the state at the playhead (core/playback.h).
#pragma once

#include "ui/views/frame/view.h"

#include "core/playback.h"

#include <QFont>

#include <optional>

namespace stickslip::ui {

class PaintedView : public View {
    Q_OBJECT
public:
    using View::View;

    void setScene(const ScenePtr& scene) override {
        scene_ = scene;
        update();
    }
    void resetZoom() override {}
    QSize sizeHint() const override { return QSize(800, 500); }
    QSize minimumSizeHint() const override { return QSize(320, 200); }

    const ScenePtr& scene() const { return scene_; }
    // The main trajectory at the playhead, or at its start when there is no playhead (a still
    // picture shows the initial state); nullopt without a trajectory.
    std::optional<PlaybackSample> currentSample() const {
        if (!scene_ || !scene_->main || scene_->main->size() == 0) return std::nullopt;
        return sampleAt(*scene_->main, hasPlayhead() ? playhead() : scene_->main->t.front());
    }

    // A font of `pointSize` points at `dpi`, in pixels (the same size on screen and in exports).
    static QFont font(double pointSize, double dpi, bool bold = false);

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    ScenePtr scene_;
};

}  // namespace stickslip::ui
