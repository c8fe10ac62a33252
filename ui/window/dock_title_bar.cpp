#include "ui/window/dock_title_bar.h"

#include "ui/style/style.h"

#include <QApplication>
#include <QDockWidget>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QStyle>
#include <QToolButton>

namespace stickslip::ui {

// A dock's title bar: the title in bold, tinted while its view is the current one (the one
// export and copy act on), and buttons to show the view alone, float it or hide it. Mouse events
// it does not use go on to the QDockWidget, which drags and docks as usual.
DockTitleBar::DockTitleBar(QDockWidget* dock, const std::function<void()>& showAlone, const QString& closeTip)
    : QWidget(dock) {
    setObjectName(QStringLiteral("titlebar_") + dock->objectName());
    setAutoFillBackground(true);
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(8, 2, 2, 2);
    row->setSpacing(2);
    title_ = new QLabel(dock->windowTitle(), this);
    title_->setObjectName(QStringLiteral("title"));
    QFont f = title_->font();
    f.setBold(true);
    title_->setFont(f);
    title_->setTextFormat(Qt::PlainText);
    title_->setMinimumWidth(40);
    row->addWidget(title_, 1);
    auto button = [this, row](QStyle::StandardPixmap icon, const QString& tip,
                              const QString& name) {
        auto* b = new QToolButton(this);
        b->setObjectName(name);
        b->setIcon(style()->standardIcon(icon, nullptr, this));
        b->setToolTip(tip);
        b->setAutoRaise(true);
        b->setFocusPolicy(Qt::NoFocus);
        b->setIconSize(QSize(14, 14));
        row->addWidget(b);
        return b;
    };
    if (showAlone) {
        QToolButton* alone = button(QStyle::SP_TitleBarMaxButton,
                                    QObject::tr("Show this view alone; again to go back "
                                                "(Ctrl+M, or double-click the title)"),
                                    QStringLiteral("button_alone"));
        connect(alone, &QToolButton::clicked, this, showAlone);
    }
    QToolButton* floating = button(QStyle::SP_TitleBarNormalButton,
                                   QObject::tr("Float this panel in its own window, or dock it again"),
                                   QStringLiteral("button_float"));
    connect(floating, &QToolButton::clicked, dock, [dock] { dock->setFloating(!dock->isFloating()); });
    QToolButton* close = button(QStyle::SP_TitleBarCloseButton,
                                closeTip.isEmpty() ? QObject::tr("Hide this panel (the View menu shows it again)")
                                                   : closeTip,
                                QStringLiteral("button_close"));
    connect(close, &QToolButton::clicked, dock, &QDockWidget::close);
    connect(dock, &QWidget::windowTitleChanged, title_, &QLabel::setText);
    setCurrent(false);
}

void DockTitleBar::setCurrent(bool current) {
    current_ = current;
    applyColours();
    title_->setToolTip(current ? QObject::tr("The current view: Export and Copy act on it")
                               : QObject::tr("Click into the view to make it the current one"));
}

void DockTitleBar::applyColours() {
    // From the application's palette, so that a dark desktop theme gives a dark bar with light
    // text: the bar a step away from the window colour, the current view's tinted with the
    // highlight colour; the text is the palette's, or black or white where that reads better.
    const QPalette app = QApplication::palette(this);
    const QColor window = app.color(QPalette::Window);
    const bool dark = window.lightness() < 128;
    QColor bg = dark ? window.lighter(135) : window.darker(108);
    if (current_) bg = style::mix(bg, app.color(QPalette::Highlight), dark ? 0.45 : 0.30);
    const QColor text = style::readableOn(bg, app.color(QPalette::WindowText));
    applying_ = true;
    QPalette p = palette();
    p.setColor(QPalette::Window, bg);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::ButtonText, text);
    setPalette(p);
    applying_ = false;
}

void DockTitleBar::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (event->type() == QEvent::ApplicationPaletteChange ||
        (event->type() == QEvent::PaletteChange && !applying_))
        applyColours();
}

}  // namespace stickslip::ui
