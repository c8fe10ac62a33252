// ui/view.h: the one list of views, in display order, and the views' export through ui/export.h.
#include "ui/view.h"

#include "ui/export.h"

#include "ui/views/atlasview.h"
#include "ui/views/frictionlawview.h"
#include "ui/views/iterationmapview.h"
#include "ui/views/loopview.h"
#include "ui/views/mechanismview.h"
#include "ui/views/phase3dview.h"
#include "ui/views/phasexvview.h"
#include "ui/views/phaseyvview.h"
#include "ui/views/richtextlite.h"
#include "ui/views/stickingplaneview.h"
#include "ui/views/sweepview.h"
#include "ui/views/timeseriesview.h"


namespace stickslip::ui {

// Every view's rich texts (legend labels, axis titles, boxed numbers) go through the light engine.
View::View(QWidget* parent) : QWidget(parent) { installRichTextLite(); }

bool View::exportTo(const QString& fileName, QSize sizePx, int dpi, QString* error) const {
    return exportView(*this, fileName, sizePx, dpi, error);
}

void View::setPlayhead(double t) {
    if (t == playhead_ || (t != t && playhead_ != playhead_)) return;
    playhead_ = t;
    playheadChanged();
}

QImage View::renderImage(QSize sizePx) const { return renderViewImage(*this, sizePx); }

QStringList viewNames() {
    return {QStringLiteral("phase-xv"), QStringLiteral("sticking-plane"), QStringLiteral("phase-yv"),
            QStringLiteral("phase-3d"), QStringLiteral("time"), QStringLiteral("friction-law"),
            QStringLiteral("iteration-map"),
            QStringLiteral("mechanism"), QStringLiteral("loop"),
            QStringLiteral("sweep"), QStringLiteral("atlas")};
}

View* createView(const QString& name, QWidget* parent) {
    if (name == QLatin1String("phase-xv")) return new PhaseXVView(parent);
    if (name == QLatin1String("sticking-plane")) return new StickingPlaneView(parent);
    if (name == QLatin1String("phase-yv")) return new PhaseYVView(parent);
    if (name == QLatin1String("phase-3d")) return new Phase3DView(parent);
    if (name == QLatin1String("time")) return new TimeSeriesView(parent);
    if (name == QLatin1String("friction-law")) return new FrictionLawView(parent);
    if (name == QLatin1String("iteration-map")) return new IterationMapView(parent);
    if (name == QLatin1String("mechanism")) return new MechanismView(parent);
    if (name == QLatin1String("loop")) return new LoopView(parent);
    if (name == QLatin1String("sweep")) return new SweepView(parent);
    if (name == QLatin1String("atlas")) return new AtlasView(parent);
    return nullptr;
}

}  // namespace stickslip::ui
