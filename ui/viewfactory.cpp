// viewNames() and createView() of ui/view.h: the one list of views, in display order.
#include "ui/view.h"

#include "ui/views/frictionlawview.h"
#include "ui/views/iterationmapview.h"
#include "ui/views/phasexvview.h"
#include "ui/views/phaseyvview.h"
#include "ui/views/stickingplaneview.h"
#include "ui/views/timeseriesview.h"

#if __has_include("ui/views/phase3dview.h")
#include "ui/views/phase3dview.h"
#define STICKSLIP_HAVE_PHASE3D 1
#endif

namespace stickslip::ui {

QStringList viewNames() {
    QStringList names{QStringLiteral("phase-xv"), QStringLiteral("sticking-plane"),
                      QStringLiteral("phase-yv")};
#ifdef STICKSLIP_HAVE_PHASE3D
    names << QStringLiteral("phase-3d");
#endif
    names << QStringLiteral("time") << QStringLiteral("friction-law")
          << QStringLiteral("iteration-map");
    return names;
}

View* createView(const QString& name, QWidget* parent) {
    if (name == QLatin1String("phase-xv")) return new PhaseXVView(parent);
    if (name == QLatin1String("sticking-plane")) return new StickingPlaneView(parent);
    if (name == QLatin1String("phase-yv")) return new PhaseYVView(parent);
#ifdef STICKSLIP_HAVE_PHASE3D
    if (name == QLatin1String("phase-3d")) return new Phase3DView(parent);
#endif
    if (name == QLatin1String("time")) return new TimeSeriesView(parent);
    if (name == QLatin1String("friction-law")) return new FrictionLawView(parent);
    if (name == QLatin1String("iteration-map")) return new IterationMapView(parent);
    return nullptr;
}

}  // namespace stickslip::ui
