// The Scene's direction field drawn with Qwt's QwtPlotVectorField: every arrow of one length in
// pixels (the direction of motion, not its speed), pointing along the field as it looks on the
// plot's scales (QwtPlotVectorField alone takes the direction in data units, which with x in m and
// v in m/s would point the wrong way). Points where the state rests (zero vector) are not drawn.
#pragma once

#include <qwt_plot_vectorfield.h>

namespace stickslip {
struct DirectionField;
}

namespace stickslip::ui {

class DirectionFieldItem : public QwtPlotVectorField {
public:
    explicit DirectionFieldItem(const QString& title = {});
    void setField(const DirectionField& field);
    void setArrowLength(double px);

    void drawSeries(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                    const QRectF& canvasRect, int from, int to) const override;

protected:
    void drawSymbol(QPainter* painter, double x, double y, double vx, double vy) const override;

private:
    double arrowPx_ = 18.0;
    mutable double kx_ = 1.0, ky_ = 1.0;  // pixels per unit of the current paint
};

}  // namespace stickslip::ui
