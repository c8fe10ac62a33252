// Plain-text tables with aligned columns for the terminal (UTF-8 aware widths).
#pragma once

#include <string>
#include <vector>

namespace stickslip::cli {

class TextTable {
public:
    enum class Align { Left, Right };

    // One heading per column; headings carry the units, e.g. "a0 (m)".
    explicit TextTable(std::vector<std::string> headings, std::vector<Align> align = {});
    void addRow(std::vector<std::string> cells);  // missing cells are empty
    void addSeparator();                           // a rule across all columns

    // Every line starts with `indent`; columns are separated by two spaces.
    std::string render(const std::string& indent = "  ") const;

private:
    std::vector<std::string> headings_;
    std::vector<Align> align_;
    std::vector<std::vector<std::string>> rows_;  // an empty row is a separator
};

// Width on a terminal: UTF-8 code points (the tables use no double-width characters).
std::size_t displayWidth(const std::string& text);

}  // namespace stickslip::cli
