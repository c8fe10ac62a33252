#include "json_writer.h"

#include "number_format.h"

#include <cmath>
#include <cstdio>

namespace stickslip::cli {

void JsonWriter::newline() {
    text_ += '\n';
    text_.append(2 * levels_.size(), ' ');
}

// Separator and indentation before a value or a key.
void JsonWriter::beforeValue() {
    if (afterKey_) {
        afterKey_ = false;
        return;
    }
    if (levels_.empty()) return;
    Level& level = levels_.back();
    if (level.compact) {
        if (!level.empty) text_ += ", ";
    } else {
        if (!level.empty) text_ += ',';
        newline();
    }
    level.empty = false;
}

JsonWriter& JsonWriter::key(std::string_view name) {
    beforeValue();
    writeString(name);
    text_ += ": ";
    afterKey_ = true;
    return *this;
}

JsonWriter& JsonWriter::beginObject(bool compact) {
    beforeValue();
    text_ += '{';
    levels_.push_back({true, true, compact});
    return *this;
}

JsonWriter& JsonWriter::beginArray() {
    beforeValue();
    text_ += '[';
    levels_.push_back({false, true, false});
    return *this;
}

JsonWriter& JsonWriter::close(char bracket) {
    const Level level = levels_.back();
    levels_.pop_back();
    if (!level.empty && !level.compact) newline();
    text_ += bracket;
    if (levels_.empty()) text_ += '\n';
    return *this;
}

JsonWriter& JsonWriter::endObject() { return close('}'); }
JsonWriter& JsonWriter::endArray() { return close(']'); }

JsonWriter& JsonWriter::value(double number) {
    if (!std::isfinite(number)) return null();
    beforeValue();
    char buffer[kMaxNumberChars];
    text_.append(buffer, formatRoundTrip(buffer, number));
    return *this;
}

JsonWriter& JsonWriter::value(int number) { return value(static_cast<long>(number)); }

JsonWriter& JsonWriter::value(long number) {
    beforeValue();
    text_ += std::to_string(number);
    return *this;
}

JsonWriter& JsonWriter::value(bool flag) {
    beforeValue();
    text_ += flag ? "true" : "false";
    return *this;
}

JsonWriter& JsonWriter::value(std::optional<double> number) {
    return number ? value(*number) : null();
}

JsonWriter& JsonWriter::null() {
    beforeValue();
    text_ += "null";
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view text) {
    beforeValue();
    writeString(text);
    return *this;
}

void JsonWriter::writeString(std::string_view s) {
    text_ += '"';
    for (const char c : s) {
        switch (c) {
        case '"': text_ += "\\\""; break;
        case '\\': text_ += "\\\\"; break;
        case '\n': text_ += "\\n"; break;
        case '\t': text_ += "\\t"; break;
        case '\r': text_ += "\\r"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char escape[8];
                std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(c));
                text_ += escape;
            } else {
                text_ += c;  // UTF-8 passes through
            }
        }
    }
    text_ += '"';
}

}  // namespace stickslip::cli
