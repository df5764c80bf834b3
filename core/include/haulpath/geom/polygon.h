#pragma once
// Simple polygons in the plane, as lists of vertices (either winding): what
// makes one well formed, where a point lies, whether two overlap, their
// bounding boxes.
#include <optional>
#include <string>
#include <vector>

#include "haulpath/geom/geometry.h"

namespace haulpath {

using Polygon = std::vector<Vec2>;

// Why `vertices` is not a simple polygon, naming vertices from 0: fewer than
// three, two the same, an edge of no length, or two edges that cross or touch
// (other than neighbours at their shared vertex). Empty when it is one.
std::optional<std::string> polygon_problem(const Polygon& vertices);

// Twice the signed area: positive counter-clockwise.
double twice_signed_area(const Polygon& polygon);

// Inside, or on the boundary.
bool point_in_polygon(Vec2 point, const Polygon& polygon);

// Whether two polygons share any point: edges that meet, or one inside the other.
bool polygons_overlap(const Polygon& a, const Polygon& b);

struct Box {
    Vec2 min{INFINITY, INFINITY};
    Vec2 max{-INFINITY, -INFINITY};

    void add(Vec2 p);
    void add(const Box& other);
    bool empty() const { return min.x_m > max.x_m; }
    Box grown(double by_m) const;
};

Box bounding_box(const Polygon& polygon);
// The distance between two boxes (0 when they overlap).
double box_distance(const Box& a, const Box& b);

}  // namespace haulpath
