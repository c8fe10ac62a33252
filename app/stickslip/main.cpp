// stickslip: the command line of stick-slip explorer (simulate, map, tables, cycle, sweep, atlas).
#include "cli_error.h"
#include "commands.h"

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

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        return runCommandLine(args);
    } catch (const UsageError& error) {
        printError(error.what());
        return kExitUsage;
    } catch (const std::exception& error) {
        printError(error.what());
        return kExitFailure;
    }
}
