#include "widgets/typed_number.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace haulpath::ui {

namespace {

TypedNumber refused(const std::string& why) { return {false, 0.0, why}; }

}  // namespace

TypedNumber parseTypedNumber(const std::string& text) {
    const std::size_t first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return refused("nothing typed");
    const std::size_t last = text.find_last_not_of(" \t");
    std::string number = text.substr(first, last - first + 1);
    const auto commas = std::count(number.begin(), number.end(), ',');
    const auto points = std::count(number.begin(), number.end(), '.');
    // "1,234.5" and "1.234,5" read differently by different readers: refused
    // rather than guessed.
    if (commas > 1 || (commas == 1 && points > 0))
        return refused("not a number: \"" + number + "\" (the decimals after one point or one comma, no thousands separators)");
    std::replace(number.begin(), number.end(), ',', '.');
    // from_chars reads no leading '+', and the C locale's point whatever the
    // desktop's locale says.
    const char* begin = number.c_str();
    const char* end = begin + number.size();
    if (begin != end && *begin == '+' && end - begin > 1 && begin[1] != '-') ++begin;
    double value = 0.0;
    const auto [stop, error] = std::from_chars(begin, end, value, std::chars_format::general);
    if (error == std::errc::result_out_of_range) return refused("\"" + number + "\" is beyond the range of numbers");
    if (error != std::errc() || stop != end || !std::isfinite(value))
        return refused("not a number: \"" + text.substr(first, last - first + 1) + "\"");
    return {true, value, ""};
}

}  // namespace haulpath::ui
