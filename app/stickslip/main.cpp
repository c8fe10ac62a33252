// stickslip: the command line of stick-slip explorer (simulate, map, tables, cycle, sweep, atlas).
#include "atomic_file.h"
#include "cli_error.h"
#include "commands.h"

#include <cerrno>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

using namespace stickslip::cli;

// Error messages are exactly one line.
void printError(const std::string& message) {
    std::string line = message;
    for (char& c : line)
        if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "stickslip: %s\n", line.c_str());
}

// What went to standard output must have arrived (--help into a full disk is a failure too).
int flushStandardOutput(int status) {
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        printError("cannot write to standard output: " + stickslip::files::reasonText(errno ? errno : EIO));
        return status == kExitOk ? kExitFailure : status;
    }
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    // SIGINT, SIGTERM, SIGHUP: the temporary files of unfinished outputs are removed, and the
    // exit status is 128 + the signal (app/common/atomic_file.h).
    stickslip::files::installInterruptCleanup();
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        return flushStandardOutput(runCommandLine(args));
    } catch (const UsageError& error) {
        printError(error.what());
        return kExitUsage;
    } catch (const std::exception& error) {
        printError(error.what());
        return kExitFailure;
    }
}
