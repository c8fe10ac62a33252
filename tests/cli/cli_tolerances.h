// Tolerances and limits of the command-line tests, in one place.
#pragma once

namespace cli_test {

// Table 4, stiction + viscous, b = 0 (the Table 2 defaults): the paper's fit fixed point x ± ε.
constexpr double kTable4B0FixedPoint = 0.219;  // m
constexpr double kTable4B0Epsilon = 0.006;     // m, the paper's ε
// Allowed beyond the paper's ε: the paper's integrator and fit range differ from ours.
constexpr double kFixedPointSlack = 0.003;     // m

// Relative error allowed for a number printed with 10 significant digits (half a unit in the
// 10th digit, plus a last-digit difference near a rounding tie).
constexpr double kTenDigitRelativeError = 1.0e-9;

// Wall-clock limits for one process (ms): a simulation or map, and the recomputed tables.
constexpr int kProcessTimeoutMs = 120000;
constexpr int kTablesTimeoutMs = 600000;

}  // namespace cli_test
