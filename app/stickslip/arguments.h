// Splitting a subcommand's arguments into options, and reading option values strictly.
#pragma once

#include "model_options.h"
#include "option_values.h"

#include <string>
#include <string_view>
#include <vector>

namespace stickslip::cli {

struct OptionSpec {
    std::string_view name;  // without the leading "--"
    bool takesValue = true;
};

// Reads "--name value" and "--name=value" (a value may start with '-', e.g. "--ic -1,0,0").
// Throws UsageError for an unknown option, a missing value, a value given to a flag, an option
// given twice ("--kp given more than once", as stickslip-explorer says), or a positional argument. `command` names the subcommand in the messages.
std::vector<Option> splitOptions(const std::vector<std::string>& args,
                                 const std::vector<OptionSpec>& allowed, std::string_view command);

// The specs of the shared model (and run) options, for splitOptions.
std::vector<OptionSpec> optionSpecsOf(const std::vector<ModelOptionSpec>& options);

// The strict value conversions (parseNumber, parseState, ...) are in option_values.h.

}  // namespace stickslip::cli
