// The interface every view of the explorer implements, so that the main window, the headless
// exporter and the tests treat them alike.
#pragma once

#include "ui/scene/scene.h"

#include <QImage>
#include <QRectF>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <limits>

class QPainter;

namespace stickslip::ui {

class View : public QWidget {
    Q_OBJECT
public:
    explicit View(QWidget* parent = nullptr);

    virtual QString viewName() const = 0;   // "phase-xv", "sticking-plane", ...
    virtual QString viewTitle() const = 0;  // "Phase plane (x, v)"
    // Redraw from a new scene (called on the GUI thread; must be cheap: no physics).
    virtual void setScene(const ScenePtr& scene) = 0;
    // Whether this view needs the iteration map computed (only the iteration-map view).
    virtual bool needsMap() const { return false; }
    // How many samples its last setScene left rasterizing on the thread pool for its coming paint
    // (ui/render/polyline_raster.h, LayerAhead); 0: none.
    virtual long aheadSamples() const { return 0; }
    // Renders what the coming paint will show now, so that the paint only copies it (the window
    // calls it while the pool rasterizes layers; a view without a picture of its own does nothing).
    virtual void prepaint() {}
    virtual void resetZoom() = 0;

    // The playback time (s) at which the view draws its marker on the orbit (ui/model/playback_clock.h: the
    // model's clock sets it on every view at once); NaN, the default, draws none. The marker is
    // read from the scene's main trajectory at t (core/playback.h), never computed.
    void setPlayhead(double t);
    double playhead() const { return playhead_; }
    bool hasPlayhead() const { return playhead_ == playhead_; }

    // The one paint entry of every view: draws the whole view (title, plot, legend, notes) into
    // `target` of the painter's device, with text and line widths sized for `dpi` (96: as on
    // screen). Export to files, the clipboard and the headless command line all call it through
    // ui/output/export.h; it never changes what the widget shows.
    virtual void paint(QPainter* painter, const QRectF& target, double dpi) const = 0;

protected:
    // The playhead moved: redraw what depends on it (default: update()).
    virtual void playheadChanged() { update(); }

signals:
    // A click in a phase plane asks for a trajectory from this state.
    void launchRequested(const stickslip::State& z0);

private:
    double playhead_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace stickslip::ui
