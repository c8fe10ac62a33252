// How large the randomized and sweeping tests are. STICKSLIP_TEST_SCALE, a number in (0, 1]
// (default 1), scales their case counts; the sanitizer run (scripts/test-sanitizers.sh) sets 0.2.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace testscale {

inline double factor() {
    static const double f = [] {
        const char* text = std::getenv("STICKSLIP_TEST_SCALE");
        if (!text) return 1.0;
        char* end = nullptr;
        const double value = std::strtod(text, &end);
        return end != text && value > 0 && value <= 1 ? value : 1.0;
    }();
    return f;
}

// n cases scaled by factor(), at least `minimum`.
inline int count(int n, int minimum = 1) {
    return std::max(minimum, static_cast<int>(std::lround(n * factor())));
}

}  // namespace testscale
