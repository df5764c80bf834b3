#pragma once
// Where routes cross (the paper's second planned enhancement: crossings make
// trucks give way, so they should be few, and square). For one variant of the
// solution (with a turntable, or reversing), every place where the paths of
// two different routes cross, with the angle between their tangents, which
// sections, and whether either truck is reversing there; and every stretch
// their paths share: on one line or circle, or side by side, nearer than the
// truck's width (truck.body_width_m) so that the bodies would overlap. A
// side-by-side run that holds a crossing is that crossing.
//
// Near a point two routes both pass (the entry and the exit of one pair, or
// one dump) their trucks are in one queue for that point, not crossing: a
// meeting within one truck length of it (truck.body_length_m) is left out,
// as is a stretch both drive the same way from or to such a point (one lane),
// and a meeting where two paths join or leave a stretch they share.
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

// The work grows with the square of the routes, and it is done on every
// solve (every frame of a drag): a site with more routes than this gets no
// crossings, and says why. A hundred routes is more than any one crusher or
// dump's approaches; a site-wide network is planned in parts.
constexpr std::size_t kCrossingsMaxRoutes = 100;

RouteCrossings route_crossings(const Scene& scene, const Solution& solution, CrossingVariant variant);

}  // namespace haulpath
