#include "ui/views/paintedview.h"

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
    paint(&painter, QRectF(rect()), logicalDpiY() > 0 ? logicalDpiY() : 96.0);
}

}  // namespace stickslip::ui
