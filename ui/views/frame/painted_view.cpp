#include "ui/views/frame/painted_view.h"

#include "ui/style/style.h"

#include <QApplication>
#include <QPainter>

#include <algorithm>

namespace stickslip::ui {

QFont PaintedView::font(double pointSize, double dpi, bool bold) {
    QFont f = QApplication::font();
    f.setPixelSize(std::max(1, qRound(pointSize * dpi / 72.0)));
    f.setBold(bold);
    return f;
}

void PaintedView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    // The window's presentation mode: text and lines larger (style::textScale()).
    paint(&painter, QRectF(rect()), (logicalDpiY() > 0 ? logicalDpiY() : 96.0) * style::textScale());
}

}  // namespace stickslip::ui
