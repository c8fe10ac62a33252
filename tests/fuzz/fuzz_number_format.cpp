// Fuzz target: the number formatting of the command line's CSV and JSON writers
// (app/stickslip/number_format.h, json_writer.h). The input is read as doubles, 8 bytes each.
//   formatRoundTrip (events CSV, JSON): the text reads back as exactly the same double;
//     "nan", "inf", "-inf" for the non-finite ones.
//   formatShortG10 (samples CSV): the text is within the documented relative error
//     5e-10 + 1e-15 of the value; "nan", "inf", "-inf".
//   JsonWriter::value: the same text as formatRoundTrip, and null for a non-finite number.
#include "fuzz_check.h"

#include "json_writer.h"
#include "number_format.h"

#include <cmath>
#include <cstring>
#include <string>

namespace {

using namespace stickslip;

std::string hexOf(double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%a (%.17g)", v, v);
    return buffer;
}

void checkNonFinite(const std::string& text, double v, const char* writer) {
    const char* expected = std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    STICKSLIP_FUZZ_EXPECT(text == expected, std::string(writer) + " writes " + hexOf(v) + " as '" + text +
                                                "', documented: '" + expected + "'");
}

void checkOne(double v) {
    char buffer[cli::kMaxNumberChars + 8];
    std::memset(buffer, 'x', sizeof buffer);

    char* end = cli::formatRoundTrip(buffer, v);
    STICKSLIP_FUZZ_EXPECT(end > buffer && std::size_t(end - buffer) <= cli::kMaxNumberChars,
                          "formatRoundTrip stays within kMaxNumberChars for " + hexOf(v));
    const std::string full(buffer, end);
    if (!std::isfinite(v)) {
        checkNonFinite(full, v, "formatRoundTrip");
    } else {
        char* parsedEnd = nullptr;
        const double back = std::strtod(full.c_str(), &parsedEnd);
        STICKSLIP_FUZZ_EXPECT(*parsedEnd == '\0', "formatRoundTrip's text '" + full + "' is one number");
        STICKSLIP_FUZZ_EXPECT(std::memcmp(&back, &v, sizeof v) == 0,
                              "formatRoundTrip's '" + full + "' reads back as " + hexOf(back) +
                                  ", expected exactly " + hexOf(v));
    }

    end = cli::formatShortG10(buffer, v);
    STICKSLIP_FUZZ_EXPECT(end > buffer && std::size_t(end - buffer) <= cli::kMaxNumberChars,
                          "formatShortG10 stays within kMaxNumberChars for " + hexOf(v));
    const std::string short10(buffer, end);
    if (!std::isfinite(v)) {
        checkNonFinite(short10, v, "formatShortG10");
    } else {
        char* parsedEnd = nullptr;
        const long double back = std::strtold(short10.c_str(), &parsedEnd);
        STICKSLIP_FUZZ_EXPECT(*parsedEnd == '\0', "formatShortG10's text '" + short10 + "' is one number");
        const long double exact = v;
        const long double error = std::fabs(back - exact);
        const long double bound = (5e-10L + 1e-15L) * std::fabs(exact);
        STICKSLIP_FUZZ_EXPECT(error <= bound,
                              "formatShortG10's '" + short10 + "' is off " + hexOf(double(error / std::fabs(exact))) +
                                  " relative from " + hexOf(v) + ", documented at most 5e-10 + 1e-15");
        std::size_t digits = 0;  // significant: from the first non-zero digit to the exponent
        bool leading = true;
        for (char c : short10) {
            if (c == 'e') break;
            if (c < '0' || c > '9') continue;
            if (leading && c == '0') continue;
            leading = false;
            ++digits;
        }
        STICKSLIP_FUZZ_EXPECT(digits <= 10, "formatShortG10 writes at most 10 significant digits: '" + short10 + "'");
    }

    cli::JsonWriter json;
    json.beginArray().value(v).endArray();
    const std::string expected = std::isfinite(v) ? "[" + full + "]" : std::string("[null]");
    std::string text = json.text();
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    std::string compact;
    for (char c : text)
        if (c != '\n' && c != ' ') compact.push_back(c);
    STICKSLIP_FUZZ_EXPECT(compact == expected, "JsonWriter writes " + hexOf(v) + " as '" + compact +
                                                   "', expected '" + expected + "'");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > fuzz::kMaxInputBytes) return 0;
    for (std::size_t i = 0; i + sizeof(double) <= size; i += sizeof(double)) {
        double v;
        std::memcpy(&v, data + i, sizeof v);
        checkOne(v);
    }
    return 0;
}
