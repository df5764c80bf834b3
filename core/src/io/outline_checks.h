#pragma once
// What keeps a drawing's outline from being a barrier, whatever the format
// it came in (DXF, GeoJSON): a point outside the grid a project allows (or
// not a number at all), too few vertices, edges that cross.
#include <optional>
#include <string>
#include <vector>

#include "haulpath/geom/polygon.h"

namespace haulpath {

std::optional<std::string> cad_vertex_problem(const std::vector<Vec2>& points);
std::optional<std::string> cad_outline_problem(const Polygon& polygon);

}  // namespace haulpath
