#include "number_format.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace stickslip::cli {
namespace {

// Exactly representable powers of ten, 10^0 .. 10^22.
constexpr double kExactPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                  1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                  1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr std::uint64_t kTenDigitsLow = 1000000000ULL;    // 10^9
constexpr std::uint64_t kTenDigitsHigh = 10000000000ULL;  // 10^10

char* writeNonFinite(char* out, double v) {
    const char* text = std::isnan(v) ? "nan" : (v < 0 ? "-inf" : "inf");
    const std::size_t n = std::strlen(text);
    std::memcpy(out, text, n);
    return out + n;
}

// v * 10^(9 - e10) rounded to an integer; false when the power is not exactly representable.
bool scaledMantissa(double v, int e10, std::uint64_t& m) {
    const int k = 9 - e10;
    double scaled;
    if (k >= 0 && k <= 22) scaled = v * kExactPow10[k];
    else if (k < 0 && -k <= 22) scaled = v / kExactPow10[-k];
    else return false;
    // Signed conversion: one instruction, and scaled < 2^63 whenever it matters.
    m = static_cast<std::uint64_t>(static_cast<std::int64_t>(scaled + 0.5));
    return true;
}

char* writeExponent(char* out, int e) {
    *out++ = 'e';
    *out++ = e < 0 ? '-' : '+';
    unsigned a = static_cast<unsigned>(e < 0 ? -e : e);
    if (a >= 100) {
        *out++ = static_cast<char>('0' + a / 100);
        a %= 100;
    }
    std::memcpy(out, kDigitPairs + 2 * a, 2);
    return out + 2;
}

#if defined(__GNUC__) && defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
// The digits are computed in registers and stored straight to their places: building them in a
// stack buffer with small stores and copying it with a wide load stalls on store forwarding.

// The 8 decimal digits of n < 10^8 as byte values 0..9, the most significant in the low byte
// (SWAR: both halves of 4 digits, then pairs, then single digits, divided at once).
inline std::uint64_t eightDigitValues(std::uint32_t n) {
    std::uint64_t x = (n / 10000) | (static_cast<std::uint64_t>(n % 10000) << 32);
    const std::uint64_t hundreds = ((x * 10486) >> 20) & 0x0000007F0000007FULL;  // lane / 100
    x = hundreds | ((x - hundreds * 100) << 16);
    const std::uint64_t tens = ((x * 103) >> 10) & 0x000F000F000F000FULL;  // lane / 10
    return tens | ((x - tens * 10) << 8);
}

inline void store8(char* p, std::uint64_t v) { std::memcpy(p, &v, 8); }

// m in [10^9, 10^10) with decimal exponent e10, as printf's "%.10g" writes it. Writes up to 16
// characters past `out` whatever the length.
char* writeTenDigits(char* out, std::uint64_t m, int e10) {
    const auto top = static_cast<std::uint32_t>(m / 100000000);  // digits 0 and 1
    const auto rest = static_cast<std::uint32_t>(m % 100000000);  // digits 2 .. 9
    const std::uint64_t values = eightDigitValues(rest);
    int trailingZeros;
    if (rest != 0) trailingZeros = __builtin_clzll(values) / 8;  // zero bytes at the top
    else trailingZeros = 8 + (top % 10 == 0 ? 1 : 0);
    const int count = 10 - trailingZeros;  // significant digits
    const std::uint64_t last8 = values | 0x3030303030303030ULL;
    const char first = kDigitPairs[2 * top];
    const char second = kDigitPairs[2 * top + 1];

    if (e10 >= 0 && e10 < 10) {  // ddd.ddd
        const int whole = e10 + 1;
        out[0] = first;
        out[1] = second;
        store8(out + 2, last8);
        if (count <= whole) return out + whole;
        // The digits from `whole` on, once more, one place to the right of the point.
        if (whole == 1) {
            out[2] = second;
            store8(out + 3, last8);
        } else {
            store8(out + whole + 1, last8 >> (8 * (whole - 2)));
        }
        out[whole] = '.';
        return out + count + 1;
    }
    if (e10 < 0 && e10 >= -4) {      // 0.000ddd
        const int prefix = 1 - e10;  // "0." and -e10 - 1 zeros
        store8(out, 0x303030302E30ULL);  // "0.0000"
        out[prefix] = first;
        out[prefix + 1] = second;
        store8(out + prefix + 2, last8);
        return out + prefix + count;
    }
    out[0] = first;  // d.ddde±XX
    out[1] = '.';
    out[2] = second;
    store8(out + 3, last8);
    return writeExponent(out + (count > 1 ? count + 1 : 1), e10);
}
#else
// Portable version: the ten digits through a buffer.
char* writeTenDigits(char* out, std::uint64_t m, int e10) {
    char digits[32];
    std::memset(digits, '0', sizeof digits);
    for (int i = 9; i >= 0; --i) {
        digits[i] = static_cast<char>('0' + m % 10);
        m /= 10;
    }
    int count = 10;
    while (count > 1 && digits[count - 1] == '0') --count;
    if (e10 >= 0 && e10 < 10) {
        const int whole = e10 + 1;
        std::memcpy(out, digits, 16);
        if (count <= whole) return out + whole;
        out[whole] = '.';
        std::memcpy(out + whole + 1, digits + whole, 16);
        return out + count + 1;
    }
    if (e10 < 0 && e10 >= -4) {
        std::memcpy(out, "0.00000", 8);
        out += 1 - e10;
        std::memcpy(out, digits, 16);
        return out + count;
    }
    *out = digits[0];
    out[1] = '.';
    std::memcpy(out + 2, digits + 1, 16);
    out += count > 1 ? count + 1 : 1;
    return writeExponent(out, e10);
}
#endif

}  // namespace

char* formatShortG10(char* out, double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    // Before the sign: a NaN with its sign bit set is "nan" as documented, not "-nan".
    if (((bits >> 52) & 0x7ff) == 0x7ff) return writeNonFinite(out, v);
    if (bits >> 63) {
        *out++ = '-';
        bits &= ~(1ULL << 63);
        std::memcpy(&v, &bits, sizeof v);
    }
    const int biased = static_cast<int>(bits >> 52);
    if (bits == 0) {
        *out++ = '0';
        return out;
    }
    // floor(log10(v)) estimated from the binary exponent (78913 / 2^18 ~ log10 2); the mantissa
    // range corrects it (measured faster than comparing with a table of decades first).
    int e10 = ((biased - 1023) * 78913) >> 18;
    std::uint64_t m = 0;
    for (int attempt = 0;; ++attempt) {
        if (biased == 0 || attempt > 3 || !scaledMantissa(v, e10, m)) {
            // Subnormal, or outside about 1e-13 .. 1e31: rare here, so the library does it.
            return std::to_chars(out, out + kMaxNumberChars, v, std::chars_format::general, 10).ptr;
        }
        if (m < kTenDigitsLow) --e10;
        else if (m >= kTenDigitsHigh) ++e10;  // also 9.9999999996 rounding up to 10.00000000
        else break;
    }

    return writeTenDigits(out, m, e10);
}

char* formatRoundTrip(char* out, double v) {
    if (!std::isfinite(v)) return writeNonFinite(out, v);
    return std::to_chars(out, out + kMaxNumberChars, v).ptr;
}

std::string roundTrip(double v) {
    char buffer[kMaxNumberChars];
    return std::string(buffer, formatRoundTrip(buffer, v));
}

std::string significant(double v, int digits) {
    if (!std::isfinite(v)) {
        char buffer[kMaxNumberChars];
        return std::string(buffer, writeNonFinite(buffer, v));
    }
    char buffer[64];
    const int n = std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    return std::string(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
}

}  // namespace stickslip::cli
