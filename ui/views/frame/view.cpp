#include "ui/views/frame/view.h"

#include "ui/render/rich_text_lite.h"

namespace stickslip::ui {

// Every view's rich texts (legend labels, axis titles, boxed numbers) go through the light engine.
View::View(QWidget* parent) : QWidget(parent) { installRichTextLite(); }

void View::setPlayhead(double t) {
    if (t == playhead_ || (t != t && playhead_ != playhead_)) return;
    playhead_ = t;
    playheadChanged();
}

}  // namespace stickslip::ui
