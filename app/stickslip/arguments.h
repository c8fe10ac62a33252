// Splitting a subcommand's arguments into options, and reading option values strictly.
#pragma once

#include "core/parameters.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stickslip::cli {

struct OptionSpec {
    std::string_view name;  // without the leading "--"
    bool takesValue = true;
};

struct Option {
    std::string name;   // without the leading "--"
    std::string value;  // empty for a flag
};

// Reads "--name value" and "--name=value" (a value may start with '-', e.g. "--ic -1,0,0").
// Throws UsageError for an unknown option, a missing value, a value given to a flag, or a
// positional argument. `command` names the subcommand in the messages.
std::vector<Option> splitOptions(const std::vector<std::string>& args,
                                 const std::vector<OptionSpec>& allowed, std::string_view command);

// Strict conversions: the whole text must be the value (no trailing garbage, no spaces), numbers
// must be finite. Throw UsageError naming the option ("--m expects a number, got '1.0x'").
double parseNumber(const Option& option);
int parseCount(const Option& option);
State parseState(const Option& option);  // "Y,X,V"

// The text to number conversions themselves, without an option to blame.
std::optional<double> toFiniteDouble(std::string_view text);
std::optional<int> toInt(std::string_view text);

}  // namespace stickslip::cli
