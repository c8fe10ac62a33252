// Bad input on a command line: both executables report it as one line and exit 2.
#pragma once

#include <stdexcept>

namespace stickslip::cli {

// what() is one line without the program's name; main() prints "<program>: <what>", exits 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace stickslip::cli
