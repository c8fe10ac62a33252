// A small streaming JSON writer that keeps keys in the order they are written (QJsonObject sorts
// them) and writes numbers with full round-trip precision; non-finite numbers become null.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stickslip::cli {

class JsonWriter {
public:
    // Containers. Inside an object, call key() before each value. A compact container stays on
    // one line (used for the small objects of long arrays).
    JsonWriter& beginObject(bool compact = false);
    JsonWriter& endObject();
    JsonWriter& beginArray();
    JsonWriter& endArray();
    JsonWriter& key(std::string_view name);

    // Values.
    JsonWriter& value(double number);
    JsonWriter& value(int number);
    JsonWriter& value(long number);
    JsonWriter& value(bool flag);
    JsonWriter& value(std::string_view text);
    JsonWriter& value(const char* text) { return value(std::string_view(text)); }
    JsonWriter& value(std::optional<double> number);  // null when empty
    JsonWriter& null();

    // key(name).value(v) in one call.
    template <typename T>
    JsonWriter& field(std::string_view name, const T& v) {
        return key(name).value(v);
    }

    // The text written so far, with a final newline once the outermost container is closed.
    const std::string& text() const { return text_; }

private:
    void beforeValue();
    void newline();
    void writeString(std::string_view s);
    JsonWriter& close(char bracket);

    struct Level {
        bool isObject = false;
        bool empty = true;
        bool compact = false;
    };
    std::string text_;
    std::vector<Level> levels_;
    bool afterKey_ = false;
};

}  // namespace stickslip::cli
