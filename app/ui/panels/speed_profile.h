#pragma once
// Speed against time for the selected route, both variants, with the phases
// (accelerate, cruise, decelerate, reverse, rotate, tip) marked. Reverse speeds
// are drawn below the axis.
#include "state/app_state.h"

namespace haulpath::ui {

void drawSpeedProfile(AppState& state);

}  // namespace haulpath::ui
