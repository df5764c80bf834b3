#include "dxf_groups.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "haulpath/io/dxf_outlines.h"

namespace haulpath::dxf {

std::string_view trimmed(std::string_view text) {
    const std::size_t begin = text.find_first_not_of(" \t\r\n");
    if (begin == std::string_view::npos) return {};
    const std::size_t end = text.find_last_not_of(" \t\r\n");
    return text.substr(begin, end - begin + 1);
}

std::optional<double> parse_number(std::string_view text) {
    text = trimmed(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::optional<long> parse_whole(std::string_view text) {
    text = trimmed(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    long value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

std::string number_text(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string quoted(std::string_view text) {
    const std::size_t most = 40;
    std::string shown(text.substr(0, most));
    for (char& c : shown)
        if (c < ' ' || c > '~') c = '?';
    return "\"" + shown + (text.size() > most ? "...\"" : "\"");
}

std::string metres(double value_m) {
    char text[48];
    std::snprintf(text, sizeof text, "%.3f m", value_m);
    return text;
}

bool GroupReader::next(Group& group) {
    std::string_view code_line;
    if (!line(code_line)) return false;
    group.line = line_number_;
    const std::optional<long> code = parse_whole(code_line);
    if (!code || *code < -5 || *code > 1071) {
        if (line_number_ == 1) throw DxfError(label_ + ": not a DXF drawing: it does not begin with a group code");
        throw DxfError(label_ + ": line " + std::to_string(line_number_) + ": expected a group code, got " +
                       quoted(trimmed(code_line)));
    }
    group.code = static_cast<int>(*code);
    if (!line(group.value))
        throw DxfError(label_ + ": line " + std::to_string(line_number_) + ": group code " + std::to_string(*code) +
                       " has no value: the file is cut short");
    return true;
}

bool GroupReader::line(std::string_view& out) {
    if (at_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', at_);
    const std::size_t stop = end == std::string::npos ? text_.size() : end;
    out = std::string_view(text_).substr(at_, stop - at_);
    if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
    at_ = end == std::string::npos ? text_.size() : end + 1;
    ++line_number_;
    return true;
}

}  // namespace haulpath::dxf
