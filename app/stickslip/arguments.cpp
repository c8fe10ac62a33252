#include "arguments.h"

#include "cli_error.h"

namespace stickslip::cli {
namespace {

const OptionSpec* findSpec(const std::vector<OptionSpec>& allowed, std::string_view name) {
    for (const OptionSpec& spec : allowed)
        if (spec.name == name) return &spec;
    return nullptr;
}

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

}  // namespace

std::vector<Option> splitOptions(const std::vector<std::string>& args,
                                 const std::vector<OptionSpec>& allowed, std::string_view command) {
    std::vector<Option> options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg.size() >= 2 && arg[0] == '-' && arg.compare(0, 2, "--") != 0) {
            throw UsageError("unknown option '" + arg + "' for '" + std::string(command) +
                             "' (options are written --name; see stickslip --help)");
        }
        if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
            throw UsageError("unexpected argument " + quoted(arg) + " for '" + std::string(command) +
                             "' (options start with --; see stickslip --help)");
        }
        const std::size_t equals = arg.find('=');
        const std::string name = arg.substr(2, equals == std::string::npos ? std::string::npos
                                                                            : equals - 2);
        const OptionSpec* spec = findSpec(allowed, name);
        if (!spec) {
            throw UsageError("unknown option " + quoted("--" + name) + " for '" +
                             std::string(command) + "' (see stickslip --help)");
        }
        // The explorer's parser refuses a repeated option with the same line (one rule for both).
        for (const Option& earlier : options)
            if (earlier.name == name) throw UsageError("--" + name + " given more than once");
        Option option{name, {}};
        if (equals != std::string::npos) {
            if (!spec->takesValue) throw UsageError("option --" + name + " takes no value");
            option.value = arg.substr(equals + 1);
        } else if (spec->takesValue) {
            if (i + 1 >= args.size()) throw UsageError("option --" + name + " needs a value");
            option.value = args[++i];
        }
        options.push_back(std::move(option));
    }
    return options;
}

std::vector<OptionSpec> optionSpecsOf(const std::vector<ModelOptionSpec>& options) {
    std::vector<OptionSpec> specs;
    for (const ModelOptionSpec& o : options) specs.push_back({o.name, true});
    return specs;
}

}  // namespace stickslip::cli
