// The interface every view of the explorer implements, so that the main window, the headless
// exporter and the tests treat them alike.
#pragma once

#include "ui/scene.h"

#include <QSize>
#include <QString>
#include <QStringList>
#include <QWidget>

namespace stickslip::ui {

class View : public QWidget {
    Q_OBJECT
public:
    using QWidget::QWidget;

    virtual QString viewName() const = 0;   // "phase-xv", "sticking-plane", ...
    virtual QString viewTitle() const = 0;  // "Phase plane (x, v)"
    // Redraw from a new scene (called on the GUI thread; must be cheap: no physics).
    virtual void setScene(const ScenePtr& scene) = 0;
    // Whether this view needs the iteration map computed (only the iteration-map view).
    virtual bool needsMap() const { return false; }
    virtual void resetZoom() = 0;
    // Render to PNG, SVG or PDF (by suffix) at sizePx pixels (PNG) or the same size at `dpi`
    // (SVG/PDF). Returns false and sets *error on failure.
    virtual bool exportTo(const QString& fileName, QSize sizePx, int dpi, QString* error) const = 0;
    // Renders into an image of the given size (clipboard, tests).
    virtual QImage renderImage(QSize sizePx) const = 0;

signals:
    // A click in a phase plane asks for a trajectory from this state.
    void launchRequested(const stickslip::State& z0);
};

// All view names in display order.
QStringList viewNames();
// Creates the view of that name (nullptr for an unknown name).
View* createView(const QString& name, QWidget* parent = nullptr);

}  // namespace stickslip::ui
