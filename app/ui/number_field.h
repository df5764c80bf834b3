#pragma once
// A number typed with its unit, range-checked as typed: an out-of-range value
// is shown with its problem, not applied.
#include "ui_state.h"

namespace haulpath::ui {

enum class Bound { Positive, NonNegative };

struct Field {
    const char* label;
    const char* unit;
    double* value;
    Bound bound;
    const char* format;
};

// True when a valid value was applied this frame. `widget`, when given, names
// the field for recordWidget.
bool numberField(UiState& ui, const Field& field, const char* widget = nullptr);

}  // namespace haulpath::ui
