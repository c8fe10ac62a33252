// Fast decimal formatting of doubles for the command line's CSV and JSON output.
#pragma once

#include <cstddef>
#include <string>

namespace stickslip::cli {

// Longest text formatShortG10 and formatRoundTrip write ("-1.234567891e-308" plus margin).
inline constexpr std::size_t kMaxNumberChars = 32;

// Writes v with 10 significant digits in the style of printf("%.10g"): trailing zeros dropped,
// fixed notation for decimal exponents -4..9, otherwise d.ddde±XX; "nan", "inf", "-inf".
// Faster than std::to_chars(v, general, 10), which is what makes a 200,000-row CSV
// cheap (bench_core's csvNumbers rows measure both). The last digit can differ from printf's
// (and std::to_chars's) correctly rounded one only when the value lies within about 1e-6 of a
// rounding tie in that digit (the relative error stays below 5e-10 + 1e-15): a CSV written with
// the library's digits would differ in those places.
// `out` must have room for kMaxNumberChars characters; returns the end of the text.
char* formatShortG10(char* out, double v);

// Shortest text that reads back as exactly v (std::to_chars); "nan", "inf", "-inf".
char* formatRoundTrip(char* out, double v);

// Conveniences for text that is not performance-critical.
std::string roundTrip(double v);
// printf-style "%.<digits>g"
std::string significant(double v, int digits);

}  // namespace stickslip::cli
