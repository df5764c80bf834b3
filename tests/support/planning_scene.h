#pragma once
// Planning benchmark scenes in the reference's format (tests/data/planning):
// a boundary, barriers (outlines, or circles as regular polygons), a turning
// radius, and queries between poses with the best lengths found so far.
#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haulpath/geom/geometry.h"
#include "haulpath/site/barrier.h"

namespace haulpath::test {

struct PlanningQuery {
    std::string name;
    Pose from, to;
    std::optional<double> best_known_m;  // none: no path exists
    std::optional<double> free_space_m;
};

struct PlanningScene {
    double turning_radius_m = 0.0;
    Polygon boundary;
    std::vector<Barrier> barriers;
    std::vector<PlanningQuery> queries;
};

inline Pose planning_pose(const nlohmann::json& j) {
    return {j.at("x_m").get<double>(), j.at("y_m").get<double>(),
            heading_from_bearing_rad(j.at("bearing_deg").get<double>())};
}

inline Polygon planning_outline(const nlohmann::json& vertices) {
    Polygon outline;
    for (const nlohmann::json& v : vertices) outline.push_back({v.at("x_m").get<double>(), v.at("y_m").get<double>()});
    return outline;
}

inline PlanningScene load_planning_scene(const std::string& path) {
    std::ifstream in(path);
    const nlohmann::json j = nlohmann::json::parse(in);
    PlanningScene scene;
    scene.turning_radius_m = j.at("turning_radius_m").get<double>();
    scene.boundary = planning_outline(j.at("boundary"));
    for (const nlohmann::json& b : j.at("barriers")) {
        Barrier barrier;
        barrier.name = b.at("name").get<std::string>();
        if (b.contains("vertices")) {
            barrier.vertices = planning_outline(b.at("vertices"));
        } else {
            const nlohmann::json& c = b.at("circle_as_polygon");
            const double cx = c.at("centre").at("x_m").get<double>(), cy = c.at("centre").at("y_m").get<double>();
            const double radius_m = c.at("radius_m").get<double>();
            const int n = c.at("vertices").get<int>();
            const double first_rad = rad_from_deg(c.at("first_vertex_angle_deg_ccw_from_east").get<double>());
            for (int i = 0; i < n; ++i) {
                const double a = first_rad + kTwoPi * i / n;
                barrier.vertices.push_back({cx + radius_m * std::cos(a), cy + radius_m * std::sin(a)});
            }
        }
        scene.barriers.push_back(barrier);
    }
    for (const nlohmann::json& q : j.at("queries")) {
        PlanningQuery query;
        query.name = q.at("name").get<std::string>();
        query.from = planning_pose(q.at("from"));
        query.to = planning_pose(q.at("to"));
        if (q.contains("best_known_m") && !q.at("best_known_m").is_null()) query.best_known_m = q.at("best_known_m").get<double>();
        if (q.contains("free_space_m")) query.free_space_m = q.at("free_space_m").get<double>();
        scene.queries.push_back(query);
    }
    return scene;
}

}  // namespace haulpath::test
