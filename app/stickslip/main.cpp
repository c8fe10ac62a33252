// stickslip: the command line of stick-slip explorer (simulate, map, tables, cycle, sweep, atlas).
#include "cli_error.h"
#include "commands.h"
#include "usage.h"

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

int run(const std::vector<std::string>& args) {
    for (const std::string& arg : args) {
        if (arg == "--help" || arg == "-h") {
            std::fputs(usageText().c_str(), stdout);
            return kExitOk;
        }
    }
    if (args.empty()) throw UsageError("missing command: simulate, map, tables, cycle, sweep or atlas (see stickslip --help)");
    const std::string& command = args.front();
    if (command == "--version") {
        if (args.size() > 1) throw UsageError("--version takes no arguments");
        std::fputs(versionText().c_str(), stdout);
        return kExitOk;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command == "simulate") return runSimulate(rest);
    if (command == "map") return runMap(rest);
    if (command == "tables") return runTables(rest);
    if (command == "cycle") return runCycle(rest);
    if (command == "sweep") return runSweep(rest);
    if (command == "atlas") return runAtlas(rest);
    if (command.rfind("-", 0) == 0)
        throw UsageError("missing command before '" + command + "': simulate, map, tables, cycle, sweep or atlas (see stickslip --help)");
    throw UsageError("unknown command '" + command + "': expected simulate, map, tables, cycle, sweep or atlas (see stickslip --help)");
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        return run(args);
    } catch (const UsageError& error) {
        printError(error.what());
        return kExitUsage;
    } catch (const std::exception& error) {
        printError(error.what());
        return kExitFailure;
    }
}
