// The AVX-512 lanes of core/rk4_batch.cpp: the iteration map's RK4 returns for kLanes starts at
// once in one register of 8 doubles, written with the compiler's vector types and compiled with
// -mavx512f (rk4_batch_avx512.cpp; core/CMakeLists.txt) where the compiler targets x86-64.
// rk4_batch.cpp calls it where the processor has AVX-512F, and its Eigen lanes elsewhere. (The
// same kernel compiled for AVX2 or SSE2, where the vector spans several registers, was 3 to 6
// times slower than the Eigen lanes: bench_analyses map36Kernel.)
//
// The kernels see only the plain structures below: no Eigen and no standard-library templates,
// so nothing of theirs with external linkage is compiled with instructions the processor may lack
// (the linker keeps one copy of an inline function, whichever translation unit it came from).
#pragma once

#include <cstddef>

namespace stickslip::detail {

constexpr int kLanes = 8;

enum class BatchLaw : int { Linear, Exponential };
enum class BatchStop : int { EndTime, Diverged, EventLimit, Cancelled, Observer, NonFinite };

struct BatchInput {
    // Eqs. (2)-(5): u = -K_i y - K_p x - K_d v, m v' = u - F_d.
    double Ki = 0.0, Kp = 0.0, Kd = 0.0, invM = 1.0, Fs = 0.0, alpha = 0.0;
    // The slip law's v >= 0 branch, eq. (7): Linear: F0 + b v; Exponential:
    // F_k + (F_s - F_k) exp(-v/v_0) + b v.
    BatchLaw law = BatchLaw::Linear;
    double F0 = 0.0, b = 0.0, Fk = 0.0, dF = 0.0, invV0 = 0.0;
    double h = 1e-4, tEnd = 1.0;  // step (s) and the time limit of one return
    long steps = 1;               // ceil(tEnd / h): the last step ends at tEnd
    double bound = 1e6;           // divergence bound on |y|, |x|, |v|
    long maxEvents = 0;
    const double* y0 = nullptr;   // the starts (mapStartState), `count` of each
    const double* x0 = nullptr;
    const double* v0 = nullptr;
    std::size_t count = 0;
    bool (*cancelled)(const void*) = nullptr;  // polled every 4096 steps
    const void* cancelArg = nullptr;
};

struct BatchOutput {
    int returned = 0;     // a stick entry with x > 0 was reached
    double next = 0.0;    // its x (m)
    double time = 0.0;    // its time (s)
    double xOpposite = 0.0;  // x of the first stick entry with x < 0 (0 when none)
    int endedStuck = 0;      // ended at the time or event limit stuck
    BatchStop stop = BatchStop::EndTime;
};

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define STICKSLIP_BATCH_X86 1
// Fills out[0 .. in.count). Only where the processor has AVX-512F.
void rk4BatchAvx512(const BatchInput& in, BatchOutput* out);
#endif

}  // namespace stickslip::detail
