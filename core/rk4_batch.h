// The iteration map's returns on the fixed-step RK4 engine for many starts at once: the starts
// are independent, so kLanes of them are integrated side by side in Eigen arrays (vectorised
// arithmetic and exp, and independent chains of dependent operations that the processor overlaps).
// A lane that returns takes the next start.
//
// Numerical contract: each lane is core/rk4_karnopp.cpp's RK4 on the Karnopp band, step for step
// with the same arithmetic (the step k ends at t = k h, its length is k h - (k - 1) h, the first
// stage is the derivative at the previous step's end), and the same stick and break-free rules at
// step boundaries; only the exponential law's exp is Eigen's rather than the scalar engine's, a
// difference of a few units in the last place. So x_{i+1} agrees with mapNext() to within 1e-9 m
// (tests/core/tst_rk4_batch.cpp). Reversals are not tracked (the map does not use them), so the
// event limit counts stick and break-free events only.
#pragma once

#include "core/cancel.h"
#include "core/iteration_map.h"

#include <vector>

namespace stickslip::detail {

constexpr int kLanes = 8;

// mapNext(p, x, o) for every x in xs. Preconditions: p validated for the Karnopp band under PID,
// resolveIntegrator(p, o.integrator) == RK4.
std::vector<MapStep> mapNextBatchRK4(const Parameters& p, const std::vector<double>& xs,
                                     const SimulationOptions& o, const CancelToken& cancel = {});

}  // namespace stickslip::detail
