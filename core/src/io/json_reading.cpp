#include "json_reading.h"

#include <algorithm>
#include <cstdint>
#include <optional>

namespace haulpath::json_reading {

using namespace project_format;

// ---------------------------------------------------------------------------
// Message parts

// JSON pointer tokens escape "~" and "/" (RFC 6901).
std::string pointer_token(const std::string& key) {
    std::string token;
    for (char c : key) {
        if (c == '~') {
            token += "~0";
        } else if (c == '/') {
            token += "~1";
        } else {
            token += c;
        }
    }
    return token;
}

std::string child_pointer(const std::string& parent, const std::string& key) {
    return parent + "/" + pointer_token(key);
}

std::string child_pointer(const std::string& parent, std::size_t index) {
    return parent + "/" + std::to_string(index);
}

// The root's pointer is "", which would vanish from a message.
std::string shown_pointer(const std::string& pointer) { return pointer.empty() ? "/" : pointer; }

namespace {
bool is_utf8_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }
}  // namespace

// A value as JSON text, cut short so a wrong 5000-element array cannot flood
// the message.
std::string shown_value(const Json& value) {
    constexpr std::size_t kMaxChars = 60;
    const std::string text = value.dump();
    if (text.size() <= kMaxChars) return text;
    std::size_t cut = kMaxChars - 3;
    while (cut > 0 && is_utf8_continuation(text[cut])) --cut;  // keep the message valid UTF-8
    return text.substr(0, cut) + "...";
}

std::string json_quoted(const std::string& text) { return Json(text).dump(); }

namespace {

// ---------------------------------------------------------------------------
// JSON syntax errors

// "line L, column C" of the byte at `offset`, both 1-based; columns count UTF-8
// characters, as editors do.
std::string describe_position(const std::string& text, std::size_t offset) {
    offset = std::min(offset, text.size());
    std::size_t line = 1;
    std::size_t column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else if (!is_utf8_continuation(text[i])) {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// nlohmann's message, e.g. "[json.exception.parse_error.101] parse error at line
// 1, column 9: syntax error while parsing object key - unexpected '}'; expected
// string literal", shortened to "unexpected '}'; expected string literal": we
// report the position ourselves, and its echo of the last token read can be long
// and span lines.
std::string short_parse_reason(const std::string& what) {
    std::string reason = without_exception_id(what);
    const auto erase_through = [&reason](const std::string& marker) {
        const std::size_t at = reason.find(marker);
        if (at != std::string::npos) reason.erase(0, at + marker.size());
    };
    erase_through(": ");
    if (reason.rfind("syntax error while parsing ", 0) == 0) erase_through(" - ");

    const std::size_t last_read = reason.find("; last read: '");
    if (last_read != std::string::npos) {
        const std::size_t expected = reason.rfind("'; expected ");
        const std::string tail =
            expected != std::string::npos && expected > last_read ? reason.substr(expected + 1) : "";
        reason = reason.substr(0, last_read) + tail;
    }
    return reason.empty() ? "not valid JSON" : reason;
}

// nlohmann rejects a number beyond the range of a double (1e400) while parsing,
// without saying where it was. This walks the text again, tracking the JSON
// pointer of the value being read, and is left there when the parser stops.
class NumberOverflowLocator : public nlohmann::json_sax<Json> {
public:
    std::string pointer() const {
        std::string pointer;
        for (const Frame& frame : frames_) {
            pointer =
                frame.in_array ? child_pointer(pointer, frame.index) : child_pointer(pointer, frame.key);
        }
        return pointer;
    }

    bool null() override { return value_done(); }
    bool boolean(bool) override { return value_done(); }
    bool number_integer(number_integer_t) override { return value_done(); }
    bool number_unsigned(number_unsigned_t) override { return value_done(); }
    bool number_float(number_float_t, const string_t&) override { return value_done(); }
    bool string(string_t&) override { return value_done(); }
    bool binary(binary_t&) override { return value_done(); }
    bool start_object(std::size_t) override {
        frames_.push_back({false, 0, {}});
        return true;
    }
    bool key(string_t& key) override {
        frames_.back().key = key;
        return true;
    }
    bool end_object() override {
        frames_.pop_back();
        return value_done();
    }
    bool start_array(std::size_t) override {
        frames_.push_back({true, 0, {}});
        return true;
    }
    bool end_array() override {
        frames_.pop_back();
        return value_done();
    }
    bool parse_error(std::size_t, const std::string&, const Json::exception&) override { return false; }

private:
    struct Frame {
        bool in_array;
        std::size_t index;  // of the next element, in an array
        std::string key;    // of the current member, in an object
    };

    bool value_done() {
        if (!frames_.empty() && frames_.back().in_array) ++frames_.back().index;
        return true;
    }

    std::vector<Frame> frames_;
};

// Refuses text nested deeper than kMaxJsonDepth before the parser sees it: a
// deep value would otherwise cost a stack frame a level wherever it is
// printed. Counts brackets outside strings.
void check_depth(const std::string& text, const std::string& file_label) {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') {
                ++i;
            } else if (c == '"') {
                in_string = false;
            }
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth) {
                throw ProjectError(file_label + ": " + describe_position(text, i) + ": nested more than " +
                                   std::to_string(kMaxJsonDepth) + " levels deep");
            }
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

}  // namespace

Json parse_json(const std::string& text, const std::string& file_label) {
    check_depth(text, file_label);
    try {
        return Json::parse(text);
    } catch (const Json::parse_error& error) {
        // `byte` counts the characters read, so the offending one is just before.
        const std::size_t offset = error.byte == 0 ? 0 : error.byte - 1;
        throw ProjectError(file_label + ": " + describe_position(text, offset) + ": " +
                           short_parse_reason(error.what()));
    } catch (const Json::out_of_range&) {
        // The parser's only out_of_range error: a number too large for a double.
        NumberOverflowLocator locator;
        Json::sax_parse(text, &locator);
        throw ProjectError(file_label + ": " + shown_pointer(locator.pointer()) +
                           ": expected a finite number");
    }
}

double read_number(const LoadContext& context, const Json& value, const std::string& pointer, const ValueRange& range) {
    if (!value.is_number()) context.fail(pointer, "expected a number, got " + shown_value(value));
    const double number = value.get<double>();
    if (!range.contains(number)) context.fail(pointer, range.problem(shown_value(value)));
    return number;
}

// Names and other text: at most `max_bytes` of UTF-8.
std::string read_string(const LoadContext& context, const Json& value, const std::string& pointer,
                        std::size_t max_bytes) {
    if (!value.is_string()) context.fail(pointer, "expected a string, got " + shown_value(value));
    const std::string& text = value.get_ref<const std::string&>();
    if (text.size() > max_bytes) {
        context.fail(pointer, "must be at most " + std::to_string(max_bytes) + " bytes long, got " +
                                  std::to_string(text.size()));
    }
    return text;
}

}  // namespace haulpath::json_reading
