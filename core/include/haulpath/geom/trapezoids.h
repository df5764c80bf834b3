#pragma once
// A region given as outlines (even-odd filled: holes are outlines inside
// others) cut into horizontal trapezoids, convex and not overlapping, so that
// a renderer that fills only convex polygons (ImGui's AddConvexPolyFilled)
// can fill it translucently without blending any part twice. Between each two
// successive vertex heights no edge begins or ends, so the edges crossing that
// slab, taken in order across it, bound its pieces pairwise.
#include <array>
#include <vector>

#include "haulpath/geom/polygon.h"

namespace haulpath {

// Horizontal bottom and top edges; either may be a single point (a triangle).
struct Trapezoid {
    double bottom_y_m = 0.0, top_y_m = 0.0;
    double bottom_left_x_m = 0.0, bottom_right_x_m = 0.0;
    double top_left_x_m = 0.0, top_right_x_m = 0.0;

    // Counter-clockwise from the bottom left.
    std::array<Vec2, 4> corners() const {
        return {Vec2{bottom_left_x_m, bottom_y_m}, Vec2{bottom_right_x_m, bottom_y_m}, Vec2{top_right_x_m, top_y_m},
                Vec2{top_left_x_m, top_y_m}};
    }
    double area_m2() const {
        return 0.5 * ((bottom_right_x_m - bottom_left_x_m) + (top_right_x_m - top_left_x_m)) * (top_y_m - bottom_y_m);
    }
};

// The outlines must not cross one another or themselves (touching at a vertex
// is fine), as an envelope's outlines do not.
std::vector<Trapezoid> trapezoids(const std::vector<Polygon>& outlines);

}  // namespace haulpath
