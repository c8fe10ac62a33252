#include "arguments.h"

#include "cli_error.h"

#include <charconv>
#include <cmath>

namespace stickslip::cli {
namespace {

const OptionSpec* findSpec(const std::vector<OptionSpec>& allowed, std::string_view name) {
    for (const OptionSpec& spec : allowed)
        if (spec.name == name) return &spec;
    return nullptr;
}

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

}  // namespace

std::vector<Option> splitOptions(const std::vector<std::string>& args,
                                 const std::vector<OptionSpec>& allowed, std::string_view command) {
    std::vector<Option> options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg.size() >= 2 && arg[0] == '-' && arg.compare(0, 2, "--") != 0) {
            throw UsageError("unknown option '" + arg + "' for '" + std::string(command) +
                             "' (options are written --name; see stickslip --help)");
        }
        if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
            throw UsageError("unexpected argument " + quoted(arg) + " for '" + std::string(command) +
                             "' (options start with --; see stickslip --help)");
        }
        const std::size_t equals = arg.find('=');
        const std::string name = arg.substr(2, equals == std::string::npos ? std::string::npos
                                                                            : equals - 2);
        const OptionSpec* spec = findSpec(allowed, name);
        if (!spec) {
            throw UsageError("unknown option " + quoted("--" + name) + " for '" +
                             std::string(command) + "' (see stickslip --help)");
        }
        Option option{name, {}};
        if (equals != std::string::npos) {
            if (!spec->takesValue) throw UsageError("option --" + name + " takes no value");
            option.value = arg.substr(equals + 1);
        } else if (spec->takesValue) {
            if (i + 1 >= args.size()) throw UsageError("option --" + name + " needs a value");
            option.value = args[++i];
        }
        options.push_back(std::move(option));
    }
    return options;
}

// std::from_chars takes a leading '-' but not '+'; one '+' is allowed here as people write it.
static std::string_view withoutPlus(std::string_view text) {
    if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
    return text;
}

std::optional<double> toFiniteDouble(std::string_view text) {
    text = withoutPlus(text);
    double value = 0.0;
    const auto [end, error] =
        std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::general);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
        !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<int> toInt(std::string_view text) {
    text = withoutPlus(text);
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size())
        return std::nullopt;
    return value;
}

double parseNumber(const Option& option) {
    if (const auto value = toFiniteDouble(option.value)) return *value;
    throw UsageError("--" + option.name + " expects a finite number, got " + quoted(option.value));
}

int parseCount(const Option& option) {
    if (const auto value = toInt(option.value)) return *value;
    throw UsageError("--" + option.name + " expects a whole number, got " + quoted(option.value));
}

State parseState(const Option& option) {
    State z = State::Zero();
    std::string_view rest = option.value;
    for (int k = 0; k < 3; ++k) {
        const std::size_t comma = rest.find(',');
        const bool last = k == 2;
        if (last != (comma == std::string_view::npos)) break;  // too few or too many parts
        const auto value = toFiniteDouble(rest.substr(0, comma));
        if (!value) break;
        z[k] = *value;
        if (last) return z;
        rest.remove_prefix(comma + 1);
    }
    throw UsageError("--" + option.name + " expects three finite numbers Y,X,V (m·s, m, m/s), got " +
                     quoted(option.value));
}

}  // namespace stickslip::cli
