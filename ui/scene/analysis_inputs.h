// What the sweep and atlas views draw besides the Scene: a result of core/sweep.h
// continueFixedPoints or core/atlas.h gainAtlas, and the inputs it was computed from. The jobs
// that compute them (ui/compute/analysis_jobs.h) and the views that draw them
// (ui/views/analysis/) share these types; neither needs the other.
//
// A result is shared (SweepResultPtr, AtlasResultPtr) and never changed once delivered: a view
// keeps the one it draws, a partial atlas is a copy of the cells computed so far.
#pragma once

#include "core/atlas.h"
#include "core/sweep.h"

#include <QMetaType>

#include <memory>

namespace stickslip::ui {

using SweepResultPtr = std::shared_ptr<const SweepResult>;
using AtlasResultPtr = std::shared_ptr<const AtlasResult>;

// What a sweep is computed from: the base parameters and the sweep's options.
struct SweepInputs {
    Parameters parameters;
    SweepOptions options;
};
// What an atlas is computed from.
struct AtlasInputs {
    Parameters parameters;
    AtlasOptions options;
};

// Whether two sweeps (atlases) compute the same thing: every input compared, except the field of
// the parameter swept (of the two axes), which each value (cell) sets for itself.
bool sameSweepInputs(const SweepInputs& a, const SweepInputs& b);
bool sameAtlasInputs(const AtlasInputs& a, const AtlasInputs& b);

}  // namespace stickslip::ui

Q_DECLARE_METATYPE(stickslip::ui::SweepResultPtr)
Q_DECLARE_METATYPE(stickslip::ui::AtlasResultPtr)
