// The map's RK4 lanes (core/rk4_batch_kernel.inc) for AVX-512F.
#include "core/rk4_batch_kernel.h"

#ifdef STICKSLIP_BATCH_X86
// Compiled with -mavx512f (core/CMakeLists.txt); called only where the processor has it.
#define STICKSLIP_BATCH_KERNEL rk4BatchAvx512
#include "core/rk4_batch_kernel.inc"
#endif
