#pragma once
// A number as a user types it into a field: "12.5", or "12,5" with a comma
// for the decimal point as much of the world writes it, a sign, an exponent,
// spaces round it. Anything else is refused with what is wrong, never read
// with characters left out ("12,5" is not 125).
#include <string>

namespace haulpath::ui {

struct TypedNumber {
    bool ok = false;
    double value = 0.0;
    std::string problem;  // when not ok: "not a number: ..."
};

TypedNumber parseTypedNumber(const std::string& text);

}  // namespace haulpath::ui
