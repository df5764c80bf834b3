#pragma once
// Whole numbers as the decision's sentences write them, thousands apart:
// "119,355", "-1,234,567" (internal to core).
#include <cmath>
#include <string>

namespace haulpath::decision_text {

inline std::string thousands(double value) {
    const long long whole = std::llround(std::fabs(value));
    const std::string digits = std::to_string(whole);
    std::string grouped;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) grouped += ',';
        grouped += digits[i];
    }
    return (value < 0.0 && whole != 0 ? "-" : "") + grouped;
}

}  // namespace haulpath::decision_text
