// The dispatch of stickslip's command line to its commands (main.cpp prints what it throws).
#include "cli_error.h"
#include "commands.h"
#include "usage.h"

#include <cstdio>
#include <string>
#include <vector>

namespace stickslip::cli {

int runCommandLine(const std::vector<std::string>& args, Stage stage) {
    const bool print = stage == Stage::Run;
    for (const std::string& arg : args) {
        if (arg == "--help" || arg == "-h") {
            if (print) std::fputs(usageText().c_str(), stdout);
            return kExitOk;
        }
    }
    if (args.empty()) throw UsageError("missing command: simulate, map, tables, cycle, sweep or atlas (see stickslip --help)");
    const std::string& command = args.front();
    if (command == "--version") {
        if (args.size() > 1) throw UsageError("--version takes no arguments");
        if (print) std::fputs(versionText().c_str(), stdout);
        return kExitOk;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command == "simulate") return runSimulate(rest, stage);
    if (command == "map") return runMap(rest, stage);
    if (command == "tables") return runTables(rest, stage);
    if (command == "cycle") return runCycle(rest, stage);
    if (command == "sweep") return runSweep(rest, stage);
    if (command == "atlas") return runAtlas(rest, stage);
    if (command.rfind("-", 0) == 0)
        throw UsageError("missing command before '" + command + "': simulate, map, tables, cycle, sweep or atlas (see stickslip --help)");
    throw UsageError("unknown command '" + command + "': expected simulate, map, tables, cycle, sweep or atlas (see stickslip --help)");
}

}  // namespace stickslip::cli
