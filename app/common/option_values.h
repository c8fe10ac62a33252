// Option values as both command lines read them: strictly (the whole text is the value, numbers
// are finite), with messages that name the option.
#pragma once

#include "core/parameters.h"

#include <optional>
#include <string>
#include <string_view>

namespace stickslip::cli {

struct Option {
    std::string name;   // without the leading "--"
    std::string value;  // empty for a flag
};

// Throw UsageError naming the option ("--m expects a finite number, got '1.0x'").
double parseNumber(const Option& option);
int parseCount(const Option& option);
State parseState(const Option& option);  // "Y,X,V"

// The text to number conversions themselves, without an option to blame. One leading '+' is
// allowed; no spaces, no trailing text.
std::optional<double> toFiniteDouble(std::string_view text);
std::optional<int> toInt(std::string_view text);

}  // namespace stickslip::cli
