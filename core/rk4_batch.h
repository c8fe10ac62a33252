// The iteration map's returns on the fixed-step RK4 engine for many starts at once: the starts
// are independent, so kLanes of them are integrated side by side: in one AVX-512 register where
// the processor has AVX-512F (core/rk4_batch_kernel.h, chosen at run time), otherwise in Eigen
// arrays vectorised with the build's instruction set (four SSE2 registers on x86-64); either way
// the independent chains of dependent operations overlap in the processor. A lane that returns
// takes the next start.
//
// Numerical contract: each lane is core/rk4_karnopp.cpp's RK4 on the Karnopp band, step for step
// with the same arithmetic (the step k ends at t = k h, its length is k h - (k - 1) h, the first
// stage is the derivative at the previous step's end), and the same stick and break-free rules at
// step boundaries; only the exponential law's exp is Eigen's or the AVX-512 kernel's own rather
// than the C library's, a difference of a few units in the last place. So x_{i+1} agrees with mapNext() to within 1e-9 m
// (tests/core/tst_rk4_batch.cpp). Reversals are not tracked (the map does not use them), so the
// event limit counts stick and break-free events only.
#pragma once

#include "core/cancel.h"
#include "core/iteration_map.h"
#include "core/rk4_batch_kernel.h"

#include <vector>

namespace stickslip::detail {

// The kernels (core/rk4_batch_kernel.h). Best: the widest this processor runs.
enum class BatchIsa { Best, Baseline, Avx512 };
bool available(BatchIsa isa);       // whether this build and this processor run it
const char* name(BatchIsa isa);     // "best", "baseline", "avx512f"
BatchIsa bestBatchIsa();            // what Best is here (never Best)

// mapNext(p, x, o) for every x in xs. Preconditions: p validated for the Karnopp band under PID,
// resolveIntegrator(p, o.integrator) == RK4, available(isa).
std::vector<MapStep> mapNextBatchRK4(const Parameters& p, const std::vector<double>& xs,
                                     const SimulationOptions& o, const CancelToken& cancel = {},
                                     BatchIsa isa = BatchIsa::Best);

}  // namespace stickslip::detail
