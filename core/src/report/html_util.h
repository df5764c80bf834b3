#pragma once
// Text helpers shared by the pieces of the HTML report (internal to core).
#include <cmath>
#include <cstdio>
#include <string>

#include "haulpath/report/route_palette.h"

namespace haulpath::html {

inline std::string fmt(const char* format, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, std::fabs(value) < 5e-10 ? 0.0 : value);
    return buf;
}

// Thousands separated, for headline figures.
inline std::string grouped(double value) {
    const long long whole = std::llround(value);
    std::string digits = std::to_string(whole < 0 ? -whole : whole);
    for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3) digits.insert(static_cast<size_t>(i), ",");
    return (whole < 0 ? "-" : "") + digits;
}

inline std::string escape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

inline std::string css_colour(Rgb8 c) {
    return "rgb(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + ")";
}

}  // namespace haulpath::html
