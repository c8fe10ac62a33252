// DockTitleBar: a dock's title bar: the title in bold, tinted while its view is the current one
// (the one export and copy act on), and buttons to show the view alone, float it or hide it.
// Mouse events it does not use go on to the QDockWidget, which drags and docks as usual.
#pragma once

#include <QWidget>

#include <QString>

#include <functional>

class QDockWidget;
class QLabel;

namespace stickslip::ui {

class DockTitleBar : public QWidget {
public:
    // `showAlone` (may be empty: no such button) is called by the "show alone" button;
    // `closeTip` is the close button's tooltip (empty: the panels' "Hide this panel …").
    DockTitleBar(QDockWidget* dock, const std::function<void()>& showAlone, const QString& closeTip = {});
    void setCurrent(bool current);

protected:
    void changeEvent(QEvent* event) override;

private:
    void applyColours();

    QLabel* title_ = nullptr;
    bool current_ = false;
    bool applying_ = false;
};

}  // namespace stickslip::ui
