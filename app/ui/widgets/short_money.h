#pragma once
// Amounts short enough for a narrow panel: "2.50 M", "459.6 k", "820".
#include <string>

namespace haulpath::ui {

std::string shortMoney(double value);

}  // namespace haulpath::ui
