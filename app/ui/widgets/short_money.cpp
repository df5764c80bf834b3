#include "widgets/short_money.h"

#include <cmath>
#include <cstdio>

namespace haulpath::ui {

std::string shortMoney(double value) {
    char text[48];
    const double size = std::fabs(value);
    if (size >= 1e9) {
        std::snprintf(text, sizeof text, "%.2f G", value / 1e9);
    } else if (size >= 1e6) {
        std::snprintf(text, sizeof text, "%.2f M", value / 1e6);
    } else if (size >= 1e4) {
        std::snprintf(text, sizeof text, "%.1f k", value / 1e3);
    } else {
        std::snprintf(text, sizeof text, "%.0f", value);
    }
    return text;
}

}  // namespace haulpath::ui
