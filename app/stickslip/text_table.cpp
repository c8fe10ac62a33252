#include "text_table.h"

#include <algorithm>

namespace stickslip::cli {

std::size_t displayWidth(const std::string& text) {
    return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0) != 0x80;  // not a continuation byte
    }));
}

TextTable::TextTable(std::vector<std::string> headings, std::vector<Align> align)
    : headings_(std::move(headings)), align_(std::move(align)) {
    align_.resize(headings_.size(), Align::Right);
}

void TextTable::addRow(std::vector<std::string> cells) {
    cells.resize(headings_.size());
    if (std::all_of(cells.begin(), cells.end(), [](const std::string& c) { return c.empty(); }))
        cells.front() = " ";  // keep it distinct from a separator
    rows_.push_back(std::move(cells));
}

void TextTable::addSeparator() { rows_.emplace_back(); }

std::string TextTable::render(const std::string& indent) const {
    std::vector<std::size_t> width(headings_.size());
    for (std::size_t c = 0; c < headings_.size(); ++c) {
        width[c] = displayWidth(headings_[c]);
        for (const auto& row : rows_)
            if (!row.empty()) width[c] = std::max(width[c], displayWidth(row[c]));
    }
    std::size_t total = 0;
    for (std::size_t w : width) total += w;
    total += 2 * (width.size() - 1);

    std::string out;
    const auto line = [&](const std::vector<std::string>& cells) {
        std::string text = indent;
        for (std::size_t c = 0; c < cells.size(); ++c) {
            const std::size_t pad = width[c] - displayWidth(cells[c]);
            if (c > 0) text += "  ";
            if (align_[c] == Align::Right) text.append(pad, ' ');
            text += cells[c];
            if (align_[c] == Align::Left && c + 1 < cells.size()) text.append(pad, ' ');
        }
        while (!text.empty() && text.back() == ' ') text.pop_back();
        out += text + '\n';
    };
    line(headings_);
    std::string rule = indent;
    for (std::size_t i = 0; i < total; ++i) rule += "─";
    out += rule + '\n';
    for (const auto& row : rows_) {
        if (row.empty()) out += rule + '\n';
        else line(row);
    }
    return out;
}

}  // namespace stickslip::cli
