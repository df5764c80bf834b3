#include "haulpath/scene/limits.h"

#include <cstdio>

namespace haulpath {

namespace {

std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.15g", value);
    return text;
}

}  // namespace

std::string ValueRange::text() const {
    const std::string unit_text = *unit ? std::string(" ") + unit : std::string();
    if (min_exclusive) return "greater than " + number_text(min) + " and at most " + number_text(max) + unit_text;
    return "from " + number_text(min) + " to " + number_text(max) + unit_text;
}

std::string ValueRange::problem(const std::string& got) const { return "must be " + text() + ", got " + got; }

}  // namespace haulpath
