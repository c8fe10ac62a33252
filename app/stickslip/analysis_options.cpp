#include "analysis_options.h"

#include "cli_error.h"

#include "core/sweep.h"

namespace stickslip::cli {

const ParameterRow* analysisRow(const Option& option) {
    if (const ParameterRow* row = findSweepRow(option.value)) return row;
    throw UsageError("--" + option.name + " '" + option.value + "' is not a parameter that can be varied (expected one of " +
                     sweepRowList() + ")");
}

std::pair<double, double> parseRange(const Option& option) {
    const std::size_t comma = option.value.find(',');
    if (comma != std::string::npos && option.value.find(',', comma + 1) == std::string::npos) {
        const auto a = toFiniteDouble(std::string_view(option.value).substr(0, comma));
        const auto b = toFiniteDouble(std::string_view(option.value).substr(comma + 1));
        if (a && b) return {*a, *b};
    }
    throw UsageError("--" + option.name + " expects A,B (two finite numbers), got '" + option.value + "'");
}

}  // namespace stickslip::cli
