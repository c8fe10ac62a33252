// ui/scene/analysis_inputs.h: when two sweeps or atlases compute the same thing.
#include "ui/scene/analysis_inputs.h"

#include <tuple>

namespace stickslip::ui {

namespace {

// The parameters with the fields the computation sets itself cleared (a sweep sets the swept
// field at every value, an atlas both axes' fields at every cell).
Parameters withoutFields(Parameters p, std::initializer_list<const ParameterRow*> rows) {
    SimulationOptions unused;
    for (const ParameterRow* row : rows)
        if (row && row->parameter) row->set(p, unused, 0.0);
    return p;
}

bool sameAxis(const AtlasAxis& a, const AtlasAxis& b) {
    return a.row == b.row && a.from == b.from && a.to == b.to && a.cells == b.cells &&
           a.logarithmic == b.logarithmic;
}

bool sameCycleOptions(const CycleOptions& a, const CycleOptions& b) {
    return a.simulation == b.simulation && a.maxTime == b.maxTime && a.maxCycles == b.maxCycles &&
           a.absTolerance == b.absTolerance && a.relTolerance == b.relTolerance &&
           a.rk4NoiseTolerance == b.rk4NoiseTolerance && a.settleAmplitude == b.settleAmplitude &&
           a.accelerate == b.accelerate && a.recordPeriod == b.recordPeriod &&
           a.multiplier == b.multiplier;
}

// The result pointers cross threads in queued calls and signals.
struct Registration {
    Registration() {
        qRegisterMetaType<SweepResultPtr>();
        qRegisterMetaType<AtlasResultPtr>();
    }
};
const Registration registration;

}  // namespace

bool sameSweepInputs(const SweepInputs& a, const SweepInputs& b) {
    const SweepOptions& x = a.options;
    const SweepOptions& y = b.options;
    if (x.row != y.row) return false;
    if (withoutFields(a.parameters, {x.row}) != withoutFields(b.parameters, {y.row})) return false;
    return std::tie(x.from, x.to, x.points, x.logarithmic, x.mapFrom, x.mapTo, x.scanPoints,
                    x.orbit, x.transients, x.orbitSamples, x.orbitStart, x.threads) ==
               std::tie(y.from, y.to, y.points, y.logarithmic, y.mapFrom, y.mapTo, y.scanPoints,
                        y.orbit, y.transients, y.orbitSamples, y.orbitStart, y.threads) &&
           x.simulation == y.simulation;
}

bool sameAtlasInputs(const AtlasInputs& a, const AtlasInputs& b) {
    const AtlasOptions& x = a.options;
    const AtlasOptions& y = b.options;
    if (!sameAxis(x.x, y.x) || !sameAxis(x.y, y.y)) return false;
    if (withoutFields(a.parameters, {x.x.row, x.y.row}) != withoutFields(b.parameters, {y.x.row, y.y.row}))
        return false;
    return x.initialState == y.initialState && sameCycleOptions(x.cycle, y.cycle) &&
           x.markBand == y.markBand && x.threads == y.threads;
}

}  // namespace stickslip::ui
