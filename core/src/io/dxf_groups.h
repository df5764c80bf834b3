#pragma once
// The framing of an ASCII DXF file: a group code line (a whole number) and a
// value line, read here before anything trusts the file, and the small
// readings of a value every part of the DXF reader shares.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace haulpath::dxf {

std::string_view trimmed(std::string_view text);

// A finite number, or none.
std::optional<double> parse_number(std::string_view text);
std::optional<long> parse_whole(std::string_view text);

// A number as it reads back exactly, whatever the locale.
std::string number_text(double value);

// A value shown in a message: cut short, and any byte that is not printable
// ASCII (a binary file's) shown as '?'.
std::string quoted(std::string_view text);

// "0.030 m".
std::string metres(double value_m);

struct Group {
    int code = 0;
    std::string_view value;
    std::size_t line = 0;  // of the code, from 1
};

// The file as its groups; throws DxfError ("FILE: line N: ...") where the
// framing breaks.
class GroupReader {
public:
    GroupReader(const std::string& text, const std::string& label) : text_(text), label_(label) {}

    bool next(Group& group);

private:
    bool line(std::string_view& out);

    const std::string& text_;
    const std::string& label_;
    std::size_t at_ = 0;
    std::size_t line_number_ = 0;
};

}  // namespace haulpath::dxf
