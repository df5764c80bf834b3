#include "outline_checks.h"

#include "dxf_groups.h"
#include "haulpath/scene/limits.h"

namespace haulpath {

std::optional<std::string> cad_vertex_problem(const std::vector<Vec2>& points) {
    for (Vec2 p : points) {
        if (!limits::kGridCoordinateM.contains(p.x_m) || !limits::kGridCoordinateM.contains(p.y_m))
            return "a vertex at (" + dxf::number_text(p.x_m) + ", " + dxf::number_text(p.y_m) +
                   ") is outside the grid a project allows, each coordinate " + limits::kGridCoordinateM.text();
    }
    return std::nullopt;
}

std::optional<std::string> cad_outline_problem(const Polygon& polygon) {
    if (std::optional<std::string> outside = cad_vertex_problem(polygon)) return outside;
    const std::optional<std::string> problem = polygon_problem(polygon);
    if (!problem) return std::nullopt;
    if (problem->rfind("fewer than", 0) == 0) return *problem;
    return "crosses itself: " + *problem;
}

}  // namespace haulpath
