// What the fuzz targets share: the checks that end the process (so that libFuzzer and the corpus
// replay both see a crash with the input that caused it) and the split of an input into
// command-line arguments.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace stickslip::fuzz {

// Inputs larger than this are skipped: the parsers' interesting states are all reachable with
// short texts, and long ones only slow the search down.
inline constexpr std::size_t kMaxInputBytes = 1 << 16;
inline constexpr std::size_t kMaxArguments = 64;

[[noreturn]] inline void failCheck(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz check failed: %s\n  %s\n", what, detail.c_str());
    std::abort();
}

#define STICKSLIP_FUZZ_EXPECT(condition, detail) \
    do {                                         \
        if (!(condition)) ::stickslip::fuzz::failCheck(#condition, (detail)); \
    } while (0)

// One argument a line ('\n'); a trailing newline does not add an empty argument. A corpus
// file reads like the command line it stands for.
inline std::vector<std::string> splitArguments(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args;
    std::string current;
    for (std::size_t i = 0; i < size && args.size() < kMaxArguments; ++i) {
        const char c = static_cast<char>(data[i]);
        if (c == '\n') {
            args.push_back(current);
            current.clear();
        } else {
            current.push_back(c);
        }
    }
    if (!current.empty() && args.size() < kMaxArguments) args.push_back(current);
    return args;
}

}  // namespace stickslip::fuzz
