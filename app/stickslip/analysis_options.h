// Option values of the analysis commands (cycle, sweep, atlas): parameter names and ranges.
#pragma once

#include "option_values.h"

#include "core/parameter_table.h"

#include <utility>

namespace stickslip::cli {

// The row named by the option's value (key "Kp" or option "kp"), among the rows a sweep or an
// atlas can vary; throws UsageError naming the allowed ones.
const ParameterRow* analysisRow(const Option& option);
// "A,B": two finite numbers (throws UsageError otherwise; A < B is the caller's check).
std::pair<double, double> parseRange(const Option& option);

}  // namespace stickslip::cli
