// The subcommands. Each takes the arguments after its name, validates all of them before
// writing anything, and returns the exit status; bad input throws UsageError (exit 2).
#pragma once

#include <string>
#include <vector>

namespace stickslip::cli {

int runSimulate(const std::vector<std::string>& args);
int runMap(const std::vector<std::string>& args);
int runTables(const std::vector<std::string>& args);
int runCycle(const std::vector<std::string>& args);
int runSweep(const std::vector<std::string>& args);
int runAtlas(const std::vector<std::string>& args);

}  // namespace stickslip::cli
