// Errors of the command line and the exit statuses they map to.
#pragma once

#include "usage_error.h"

#include <stdexcept>
#include <string>

namespace stickslip::cli {

enum ExitStatus : int {
    kExitOk = 0,
    kExitFailure = 1,  // the run itself failed (a write error, an unexpected exception)
    kExitUsage = 2,    // bad input: unknown option or command, bad value, unwritable file
};

// Bad input (UsageError, usage_error.h): what() is one line without the "stickslip: " prefix;
// main() prints it and exits 2.

// A failure during the run (exit 1), e.g. the disk filled up while writing.
struct RunError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace stickslip::cli
