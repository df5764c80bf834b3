#pragma once
// JSON written as it is produced, in exactly the layout of nlohmann::json's
// dump(2) (two-space indent, `"key": value`, empty containers as {} and []),
// so that a report as large as a site's is not first built as a tree of
// values: that tree costs an allocation or more for every figure, and its
// insertion-ordered objects copy their members each time they grow.
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace haulpath {

class JsonWriter {
public:
    void begin_object();
    void end_object();
    void begin_array();
    void end_array();
    // A member's name; the value, object or array written next is its value.
    // Names are the report's own, plain ASCII needing no escape.
    JsonWriter& key(const char* name);

    void null();
    void value(bool b);
    void value(double number);  // null when not finite, as nlohmann writes it
    void value(const std::string& text);
    void value(const char* text) { value(std::string(text)); }
    template <typename Int, typename = std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool>>>
    void value(Int number) {
        if constexpr (std::is_signed_v<Int>) integer(static_cast<std::int64_t>(number));
        else unsigned_integer(static_cast<std::uint64_t>(number));
    }

    // The text so far (every container closed by then).
    const std::string& text() const { return out_; }

private:
    struct Level {
        bool object;
        bool empty = true;
    };

    void begin(bool object, char open);
    void end(char close);
    // The comma, line break and indent before a member or element; nothing
    // after a member's name.
    void before_value();
    void integer(std::int64_t number);
    void unsigned_integer(std::uint64_t number);

    std::string out_;
    std::vector<Level> levels_;
    bool after_key_ = false;
};

}  // namespace haulpath
