#include "report_text.h"

#include <array>
#include <charconv>
#include <cmath>

namespace haulpath::report_text {

namespace {

// A solver bug could leave a NaN; std::to_chars may spell it "-nan", one
// spelling reads better.
std::string non_finite_text(double value) {
    if (std::isnan(value)) return "nan";
    return value > 0.0 ? "inf" : "-inf";
}

// Room for any double in fixed notation: up to 309 integer digits for the
// largest, ~330 characters for the smallest subnormal, plus sign and point.
constexpr std::size_t kFixedChars = 400;

}  // namespace

// Fixed-point text with `decimals` digits. std::to_chars ignores the locale, so
// a host program that sets a decimal-comma locale cannot change the report.
// A value that rounds to zero prints unsigned ("0.0", never "-0.0").
std::string fixed(double value, int decimals) {
    if (!std::isfinite(value)) return non_finite_text(value);
    std::array<char, kFixedChars> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                      std::chars_format::fixed, decimals);
    std::string text(buffer.data(), result.ptr);
    if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
    return text;
}

// Shortest fixed-point text that reads back as the same double: CSV feeds
// further calculation, so it keeps every digit that matters and no more, and
// never uses an exponent (0.0001, not 1e-04) so it stays readable in a sheet.
std::string shortest(double value) {
    if (!std::isfinite(value)) return non_finite_text(value);
    if (value == 0.0) value = 0.0;  // drops the sign of -0.0
    std::array<char, kFixedChars> buffer{};
    const auto result =
        std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::fixed);
    return std::string(buffer.data(), result.ptr);
}

const char* gear_name(Gear gear) { return gear == Gear::Forward ? "forward" : "reverse"; }

std::string route_label(const RouteResult& route) { return route.pair + " -> " + route.dump; }

std::string cost_label(const std::string& currency, char separator) {
    return currency.empty() ? "cost" : "cost" + std::string(1, separator) + currency;
}

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + '"';
}

}  // namespace haulpath::report_text
