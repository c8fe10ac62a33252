#include "ui/views/view_factory.h"

#include "ui/views/analysis/atlas_view.h"
#include "ui/views/analysis/sweep_view.h"
#include "ui/views/painted/loop_view.h"
#include "ui/views/painted/mechanism_view.h"
#include "ui/views/phase3d/phase3d_view.h"
#include "ui/views/plots/friction_law_view.h"
#include "ui/views/plots/iteration_map_view.h"
#include "ui/views/plots/phase_xv_view.h"
#include "ui/views/plots/phase_yv_view.h"
#include "ui/views/plots/sticking_plane_view.h"
#include "ui/views/plots/time_series_view.h"

namespace stickslip::ui {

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
