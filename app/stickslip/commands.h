// The subcommands. Each takes the arguments after its name, validates all of them before
// writing anything, and returns the exit status; bad input throws UsageError (exit 2).
// Stage::ParseOnly stops after the validation, before any file is opened or anything computed:
// the parsers alone, as tests/fuzz drives them.
#pragma once

#include <string>
#include <vector>

namespace stickslip::cli {

enum class Stage { Run, ParseOnly };

int runSimulate(const std::vector<std::string>& args, Stage stage = Stage::Run);
int runMap(const std::vector<std::string>& args, Stage stage = Stage::Run);
int runTables(const std::vector<std::string>& args, Stage stage = Stage::Run);
int runCycle(const std::vector<std::string>& args, Stage stage = Stage::Run);
int runSweep(const std::vector<std::string>& args, Stage stage = Stage::Run);
int runAtlas(const std::vector<std::string>& args, Stage stage = Stage::Run);

// The whole command line after the program name: --help / -h anywhere, --version, or a command
// and its arguments. With Stage::ParseOnly nothing is printed, opened or computed.
int runCommandLine(const std::vector<std::string>& args, Stage stage = Stage::Run);

}  // namespace stickslip::cli
