// The one place that knows every view: their names in display order, and a view made by name (the
// window's docks, the headless exporter, the figures and the tests all create views here).
#pragma once

#include "ui/views/frame/view.h"

#include <QString>
#include <QStringList>

class QWidget;

namespace stickslip::ui {

// All view names in display order.
QStringList viewNames();
// Creates the view of that name (nullptr for an unknown name).
View* createView(const QString& name, QWidget* parent = nullptr);

}  // namespace stickslip::ui
