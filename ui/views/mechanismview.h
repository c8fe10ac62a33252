// mechanism: the paper's Fig. 1 at the playhead. The block on its surface, the target position
// x_d = 0, the block displaced by x to scale (a ruler in metres along the surface), the control
// force u and the friction force on the block (-F_d) as arrows to one force scale, the static
// level F_s marked on both sides as the limit the friction arrow cannot pass while stuck, and the
// block coloured and labelled by its mode (the palette's stick and slip colours).
//
// Scales are fixed per scene (the largest |x|, |u|, |F_d| and F_s of the main run), so that the
// picture does not breathe during playback: a force twice as large is an arrow twice as long.
#pragma once

#include "ui/views/paintedview.h"

#include <QLineF>
#include <QRectF>

namespace stickslip::ui {

class MechanismView : public PaintedView {
    Q_OBJECT
public:
    explicit MechanismView(QWidget* parent = nullptr);

    QString viewName() const override { return QStringLiteral("mechanism"); }
    QString viewTitle() const override { return QStringLiteral("Mechanism (block and friction)"); }
    void paint(QPainter* painter, const QRectF& target, double dpi) const override;

    // Where everything goes in `target` at the current sample (what paint() draws; for the tests).
    struct Figure {
        bool valid = false;
        PlaybackSample sample;
        QRectF drawing;        // the part of the target below the title
        double surfaceY = 0;   // the surface line
        double targetX = 0;    // x_d = 0
        double metrePx = 0;    // pixels per metre of displacement
        double newtonPx = 0;   // pixels per newton of force
        QRectF block;
        QLineF controlArrow;   // u, from the block's centre
        QLineF frictionArrow;  // -F_d, along the contact
        double staticLimitPx = 0;  // F_s in pixels: the limit marks at block centre ± this
        bool stuck = false;
    };
    Figure figure(const QRectF& target, double dpi) const;
};

}  // namespace stickslip::ui
