#include "haulpath/report/json_writer.h"

#include <array>
#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

namespace haulpath {

void JsonWriter::before_value() {
    if (after_key_) {
        after_key_ = false;
        return;
    }
    if (levels_.empty()) return;
    Level& level = levels_.back();
    out_ += level.empty ? "\n" : ",\n";
    level.empty = false;
    out_.append(2 * levels_.size(), ' ');
}

void JsonWriter::begin(bool object, char open) {
    before_value();
    out_ += open;
    levels_.push_back(Level{object});
}

void JsonWriter::end(char close) {
    const bool empty = levels_.back().empty;
    levels_.pop_back();
    if (!empty) {
        out_ += '\n';
        out_.append(2 * levels_.size(), ' ');
    }
    out_ += close;
}

void JsonWriter::begin_object() { begin(true, '{'); }
void JsonWriter::end_object() { end('}'); }
void JsonWriter::begin_array() { begin(false, '['); }
void JsonWriter::end_array() { end(']'); }

JsonWriter& JsonWriter::key(const char* name) {
    before_value();
    out_ += '"';
    out_ += name;
    out_ += "\": ";
    after_key_ = true;
    return *this;
}

void JsonWriter::null() {
    before_value();
    out_ += "null";
}

void JsonWriter::value(bool b) {
    before_value();
    out_ += b ? "true" : "false";
}

void JsonWriter::value(double number) {
    before_value();
    if (!std::isfinite(number)) {
        out_ += "null";
        return;
    }
    // nlohmann's own shortest round-trip digits (Grisu2), which its dump
    // writes: the same text for every double, which std::to_chars (Ryu) is
    // not always.
    std::array<char, 64> digits;
    const char* end = nlohmann::detail::to_chars(digits.data(), digits.data() + digits.size(), number);
    out_.append(digits.data(), static_cast<std::size_t>(end - digits.data()));
}

void JsonWriter::integer(std::int64_t number) {
    before_value();
    std::array<char, 24> digits;
    const auto result = std::to_chars(digits.data(), digits.data() + digits.size(), number);
    out_.append(digits.data(), static_cast<std::size_t>(result.ptr - digits.data()));
}

void JsonWriter::unsigned_integer(std::uint64_t number) {
    before_value();
    std::array<char, 24> digits;
    const auto result = std::to_chars(digits.data(), digits.data() + digits.size(), number);
    out_.append(digits.data(), static_cast<std::size_t>(result.ptr - digits.data()));
}

void JsonWriter::value(const std::string& text) {
    before_value();
    bool plain = true;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte >= 0x7f || c == '"' || c == '\\') {
            plain = false;
            break;
        }
    }
    if (plain) {
        out_ += '"';
        out_ += text;
        out_ += '"';
        return;
    }
    // Escapes, UTF-8 passed through, and a stray invalid byte replaced (a
    // report must not fail over a name), all as nlohmann writes them.
    out_ += nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace haulpath
