#pragma once
// Paths from a directed point to a point whose arrival heading is free:
// an arc then a straight (LS, RS), or, when the point lies inside the turning
// circle on one side, an arc then an arc of the other hand (RL, LR).
#include <optional>

#include "haulpath/path.h"

namespace haulpath {

// Arc on the `side` circle of `from`, then straight to `target`. Empty when the
// target lies strictly inside that circle.
std::optional<Path> arc_line_to_point(const Pose& from, Vec2 target, double turning_radius_m,
                                      Steer side);

// Arc on the `first` circle, then the opposite hand, ending at `target`. Of the
// two such paths the shorter. Empty when no such path exists.
std::optional<Path> arc_arc_to_point(const Pose& from, Vec2 target, double turning_radius_m,
                                     Steer first);

}  // namespace haulpath
