// Fuzz target: stickslip's command line, parsed as main() parses it (runCommandLine with
// Stage::ParseOnly: every option and value checked, nothing opened, printed or computed).
// Any input either parses or is refused with a UsageError of one non-empty line; any other
// exception (an unchecked std::stoi, an out_of_range) is a crash.
#include "fuzz_check.h"

#include "cli_error.h"
#include "commands.h"

#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace stickslip;
    if (size > fuzz::kMaxInputBytes) return 0;
    const std::vector<std::string> args = fuzz::splitArguments(data, size);
    try {
        const int status = cli::runCommandLine(args, cli::Stage::ParseOnly);
        STICKSLIP_FUZZ_EXPECT(status == cli::kExitOk, "a parse that succeeds returns status 0");
    } catch (const cli::UsageError& error) {
        const std::string message = error.what();
        STICKSLIP_FUZZ_EXPECT(!message.empty(), "a refused command line says why");
    } catch (const std::exception& error) {
        fuzz::failCheck("only UsageError leaves the parsers", error.what());
    }
    return 0;
}
