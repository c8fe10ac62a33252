#include "option_values.h"

#include "usage_error.h"

#include <charconv>
#include <cmath>

namespace stickslip::cli {
namespace {

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

// std::from_chars takes a leading '-' but not '+'; one '+' is allowed here as people write it.
std::string_view withoutPlus(std::string_view text) {
    if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
    return text;
}

}  // namespace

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
