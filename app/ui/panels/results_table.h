#pragma once
// The results: per route, time, fuel and tyre wear with and without a
// turntable and the saving; sortable; the selected route highlighted; the
// annual totals underneath.
#include "state/app_state.h"

namespace haulpath::ui {

void drawResultsTable(AppState& state);

}  // namespace haulpath::ui
