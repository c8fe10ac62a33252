// The --help text and the version line.
#pragma once

#include <string>

namespace stickslip::cli {

std::string usageText();    // the whole --help page, presets listed from the core
std::string versionText();  // "stickslip 1.2.3"

}  // namespace stickslip::cli
