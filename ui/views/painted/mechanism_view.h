// mechanism: the paper's Fig. 1 at the playhead. The block on its surface, the target position
// x_d = 0, the block displaced by x to scale (a ruler in metres along the surface), the control
// force u and the friction force on the block (-F_d) as arrows to one force scale, and the block
// coloured and labelled by its mode (the palette's stick and slip colours). Below the ruler a
// force gauge in newtons, fixed in the picture: u and -F_d as bars from one zero to the arrows'
// scale, between the static limits ±F_s that the friction cannot pass while stuck. The limits are
// forces, so they are on the gauge, not on the ruler of positions nor moving with the block.
//
// Scales are fixed per scene (the largest |x|, |u|, |F_d| and F_s of the main run), so that the
// picture does not breathe during playback: a force twice as large is an arrow twice as long.
// The block, the arrows and the surface grow with the view (at 16:9 and at 4:3 they span most of
// it); the picture and its legend are centred in the height together.
#pragma once

#include "ui/views/frame/painted_view.h"

#include <QLineF>
#include <QList>
#include <QRectF>
#include <QStringList>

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
        double staticLimitPx = 0;  // F_s in pixels: the limit marks at gaugeZeroX ± this
        // The force gauge (empty when the view is too small for it): its zero, and the bars of u
        // and of the friction on the block (-F_d), as the arrows from that zero.
        QRectF gauge;
        double gaugeZeroX = 0;
        QLineF gaugeControl, gaugeFriction;
        bool stuck = false;
        double arrowWidth = 0;     // the arrows' shaft, pixels
        // Every text of the picture and where it goes (they never overlap; the tests check).
        QList<QRectF> labels;
        QStringList labelNames;    // "title", "status", "target", "displacement", "-Fs", "+Fs",
                                   // "ruler 0.1", "unit", "gauge 2", "gauge unit", "legend 1" ...
        QStringList labelTexts;
    };
    Figure figure(const QRectF& target, double dpi) const;
};

}  // namespace stickslip::ui
