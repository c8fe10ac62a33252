// Phase3DView: the PID phase space (y, x, v) of the paper (Fig. 6), drawn with QPainter through
// an Eigen orbit camera. No OpenGL: the one paint routine renders the widget, offscreen images, SVG
// and PDF alike.
//
// What it shows
// - The orbits of the Scene (main trajectory and launched ones), each segment coloured by its mode
//   (style::modeColor) with depth cueing: farther segments lighter and thinner.
// - Each axis normalised to the unit cube (y, x and v have very different scales), with back
//   planes, a light grid and tick labels in true units (1-2-5 steps).
// - In the v = 0 plane: the sticking band S = {|K_i y + K_p x| <= F_s} (eq. 10) clipped to the box,
//   labelled S1 (x > 0) and S2 (x < 0), and E_PID = {x = 0, v = 0, y_L <= y <= y_H} (eq. 9).
//   Under PD the same strip is E_PD (|x| <= F_s/K_p, any y) and a note points to the (x, v) view.
// - Stick-entry markers (Trajectory::events), start markers, the mode legend.
//
// Interaction: left-drag or the arrow keys rotate, the wheel or +/- zoom, a double-click or Home
// resets the view (resetZoom()), P toggles perspective/orthographic, Shift+click launches a
// trajectory from the point of the v = 0 plane under the cursor.
#pragma once

#include "ui/views/frame/view.h"
#include "ui/views/phase3d/camera3d.h"

#include <QImage>
#include <QPoint>

#include <memory>

class QPainter;

namespace stickslip::ui {

namespace phase3d {
struct Geometry;
}

class Phase3DView : public View {
    Q_OBJECT
public:
    explicit Phase3DView(QWidget* parent = nullptr);
    ~Phase3DView() override;

    QString viewName() const override { return QStringLiteral("phase-3d"); }
    QString viewTitle() const override { return QStringLiteral("Phase portrait (y, x, v)"); }
    void setScene(const ScenePtr& scene) override;
    void resetZoom() override;

    // View::paint, the paint routine behind the widget and every export: draws the whole view
    // into `rect` of the painter's device; text and line widths are sized for `dpi` (96 = as on
    // screen).
    void paint(QPainter* painter, const QRectF& rect, double dpi) const override;

    const Camera3D& camera() const { return camera_; }
    void setCamera(const Camera3D& camera);

    // The mode legend (on by default; off e.g. for a figure that has its own caption).
    bool legendVisible() const { return legendVisible_; }
    void setLegendVisible(bool visible);

    // Above this many samples in all orbits, the polylines are decimated in device space
    // (sub-pixel steps dropped; mode changes and events kept).
    static constexpr std::size_t decimationThreshold = 20000;

    struct RenderStats {
        std::size_t samples = 0;    // samples in all orbits
        std::size_t drawn = 0;      // vertices actually drawn
        double milliseconds = 0.0;  // time of the last paint()
    };
    RenderStats lastRenderStats() const { return stats_; }
    // How many times the widget rendered its picture (everything but the playhead marker): once
    // per scene, size, camera or legend change that is painted, never for a playhead move.
    int pictureRenders() const { return pictureRenders_; }

    using Geometry = phase3d::Geometry;  // the scene normalised to the cube (phase3dgeometry.h)

    QSize sizeHint() const override { return QSize(800, 600); }
    QSize minimumSizeHint() const override { return QSize(320, 240); }

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    // The keys of keyPressEvent stay the view's while it has the focus: the window's plain-key
    // shortcuts (Home: playback to the start) give way to them.
    bool event(QEvent* event) override;

protected:
    void playheadChanged() override { update(); }
    void changeEvent(QEvent* event) override;

private:
    // paint() in two parts: the picture, and the playhead marker over it.
    void paintPicture(QPainter* painter, const QRectF& rect, double dpi) const;
    void paintPlayhead(QPainter* painter, const QRectF& rect, double dpi) const;
    // What the picture is drawn from: the scene, camera and legend (a version bumped on any change
    // of them or of the widget's palette, font or style), the size and the device pixel ratio.
    struct PictureKey {
        quint64 version = 0;
        QSize size;
        qreal ratio = 1.0;
        bool operator==(const PictureKey& o) const {
            return version == o.version && size == o.size && ratio == o.ratio;
        }
    };
    quint64 pictureVersion_ = 1;
    mutable QImage picture_;
    mutable PictureKey pictureKey_;
    mutable int pictureRenders_ = 0;

    static QString navigationHelp();
    void launchAt(const QPointF& devicePos);

    ScenePtr scene_;
    std::unique_ptr<Geometry> geometry_;
    Camera3D camera_ = Camera3D::defaultView();
    bool legendVisible_ = true;
    bool dragging_ = false;
    bool dragMoved_ = false;
    QPoint pressPos_;
    QPoint lastPos_;
    mutable RenderStats stats_;
};

}  // namespace stickslip::ui
