#include "haulpath/report/results_json.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "report_text.h"

namespace haulpath {
namespace {

using namespace report_text;

// Ordered, so keys come out in the documented reading order.
using Json = nlohmann::ordered_json;

Json pose_json(const Pose& pose) {
    return {{"x_m", pose.x_m}, {"y_m", pose.y_m}, {"bearing_deg", bearing_deg_from_heading(pose.heading_rad)}};
}

// The segments in order, so that any tool can trace the section again from
// its start: L and R arcs of the turning radius, S straights.
Json segments_json(const Path& path) {
    Json list = Json::array();
    for (const Segment& segment : path.segments) {
        list.push_back({{"kind", std::string(1, steer_letter(segment.steer))},
                        {"length_m", segment.length_m},
                        {"gear", gear_name(segment.gear)}});
    }
    return list;
}

Json section_json(const Section& section) {
    return {{"name", section_name(section.kind)},
            {"form", section.form},
            {"length_m", section.path.length_m()},
            {"direction", gear_name(section.gear)},
            {"start", pose_json(section.path.start)},
            {"end", pose_json(section.path.end_pose())},
            {"turning_radius_m", section.path.turning_radius_m},
            {"segments", segments_json(section.path)}};
}

// null when the site has no barriers or boundary to check against.
Json clearance_json(const VariantResult& v) {
    const VariantClearance& c = v.clearance;
    if (!c.checked) return nullptr;
    Json conflicts = Json::array();
    for (const Conflict& conflict : c.conflicts) {
        conflicts.push_back({{"barrier", conflict.obstacle_name},
                             {"section", section_name(v.sections[conflict.section].kind)},
                             {"clearance_m", conflict.clearance_m},
                             {"at_m", conflict.along_m},
                             {"overlapping", conflict.overlapping},
                             {"x_m", conflict.at.x_m},
                             {"y_m", conflict.at.y_m}});
    }
    const bool none = c.min_m == INFINITY;
    return {{"min_m", none ? Json(nullptr) : Json(c.min_m)},
            {"barrier", none ? Json(nullptr) : Json(c.obstacle_name)},
            {"at_m", none ? Json(nullptr) : Json(c.along_m)},
            {"ok", c.ok()},
            {"conflicts", std::move(conflicts)}};
}

// null when the solver did not plan round barriers (none, or avoid_barriers off).
Json planning_json(const VariantPlanning& p) {
    if (!p.active) return nullptr;
    const char* status = p.status == PlanStatus::Direct ? "direct" : p.status == PlanStatus::Planned ? "planned" : "no_path";
    Json via = Json::array();
    for (const PlannedVia& v : p.via) {
        Json point = pose_json(v.pose);
        point["section"] = section_name(v.section);
        via.push_back(std::move(point));
    }
    return {{"status", status}, {"via_points", std::move(via)}, {"clearance_checks", p.checks}};
}

Json phase_json(const Phase& phase) {
    return {{"kind", phase_name(phase.kind)},
            {"gear", gear_name(phase.gear)},
            {"loaded", phase.loaded},
            {"duration_s", phase.duration_s},
            {"distance_m", phase.distance_m},
            {"start_speed_mps", phase.start_speed_mps},
            {"end_speed_mps", phase.end_speed_mps},
            {"fuel_l", phase.fuel_l},
            {"tyre_mm", phase.tyre_mm}};
}

// The fields both variants share; each caller adds its own before the lists.
Json variant_summary_json(const VariantResult& variant) {
    return {{"time_s", variant.time_s},
            {"fuel_l", variant.fuel_l},
            {"tyre_mm", variant.tyre_mm},
            {"cost", variant.cost},
            {"length_m", variant.length_m},
            {"form", variant.form},
            {"rule", variant.rule},
            {"clearance", clearance_json(variant)},
            {"planning", planning_json(variant.planning)}};
}

void add_lists(Json& out, const VariantResult& variant) {
    out["sections"] = Json::array();
    for (const Section& section : variant.sections) out["sections"].push_back(section_json(section));
    out["phases"] = Json::array();
    for (const Phase& phase : variant.phases) out["phases"].push_back(phase_json(phase));
}

Json turntable_json(const VariantResult& variant) {
    Json out = variant_summary_json(variant);
    out["rotation_s"] = variant.rotation_s;
    out["rotation_deg"] = deg_from_rad(variant.rotation_rad);
    add_lists(out, variant);
    return out;
}

Json reverse_json(const VariantResult& variant) {
    Json out = variant_summary_json(variant);
    out["reverse_point"] = pose_json(variant.reverse_point);
    out["reverse_point_pinned"] = variant.reverse_point_pinned;
    add_lists(out, variant);
    return out;
}

Json saving_json(const Saving& saving) {
    return {{"time_s", saving.time_s},
            {"fuel_l", saving.fuel_l},
            {"tyre_mm", saving.tyre_mm},
            {"cost", saving.cost}};
}

// A route with no saving carries its error and no saving; each variant its
// figures, or only its own error when it has none: zeros would read as real
// results.
Json route_json(const RouteResult& route) {
    Json out = {{"pair", route.pair}, {"dump", route.dump}, {"trip_share", route.trip_share}};
    const auto variant = [](const VariantResult& v, Json (*figures)(const VariantResult&)) {
        return v.solved() ? figures(v) : Json{{"error", v.error}};
    };
    if (!route.error.empty()) {
        out["error"] = route.error;
        if (!route.turntable.error.empty() || !route.reverse.error.empty()) {
            out["turntable"] = variant(route.turntable, turntable_json);
            out["reverse"] = variant(route.reverse, reverse_json);
        }
        return out;
    }
    out["turntable"] = turntable_json(route.turntable);
    out["reverse"] = reverse_json(route.reverse);
    out["saving"] = saving_json(route.saving);
    return out;
}

// What a route's variant crosses: counts, for the tables; the crossings
// themselves are listed once, in the solution's "crossings".
Json route_crossings_json(const RouteCrossings& c, std::size_t route) {
    if (route >= c.per_route.size()) return nullptr;
    return {{"crossings", c.per_route[route]},
            {"flagged", c.per_route_flagged[route]},
            {"shared_stretches", c.per_route_shared[route]}};
}

Json route_ref_json(const Solution& solution, CrossingVariant variant, int route, int section) {
    const RouteResult& r = solution.routes[route];
    const VariantResult& v = r.variant(variant);
    const Section& s = v.sections[section];
    return {{"pair", r.pair}, {"dump", r.dump}, {"section", section_name(s.kind)}, {"direction", gear_name(s.gear)}};
}

Json variant_crossings_json(const Solution& solution, CrossingVariant variant) {
    const RouteCrossings& c = solution.crossings(variant);
    Json crossings = Json::array();
    for (const RouteCrossing& x : c.crossings) {
        crossings.push_back({{"a", route_ref_json(solution, variant, x.route_a, x.section_a)},
                             {"b", route_ref_json(solution, variant, x.route_b, x.section_b)},
                             {"x_m", x.at.x_m},
                             {"y_m", x.at.y_m},
                             {"at_a_m", x.along_a_m},
                             {"at_b_m", x.along_b_m},
                             {"angle_deg", x.angle_deg},
                             {"touching", x.touching},
                             {"flagged", x.flagged}});
    }
    Json shared = Json::array();
    for (const SharedStretch& s : c.shared) {
        shared.push_back({{"a", route_ref_json(solution, variant, s.route_a, s.section_a)},
                          {"b", route_ref_json(solution, variant, s.route_b, s.section_b)},
                          {"kind", s.side_by_side ? "side_by_side" : "one_path"},
                          {"length_m", s.length_m()},
                          {"gap_m", s.gap_m},
                          {"same_direction", s.same_direction},
                          {"from_a_m", s.from_a_m},
                          {"to_a_m", s.to_a_m},
                          {"from", {{"x_m", s.from.x_m}, {"y_m", s.from.y_m}}},
                          {"to", {{"x_m", s.to.x_m}, {"y_m", s.to.y_m}}}});
    }
    if (!c.found()) return {{"not_found", c.not_found}};
    return {{"count", c.crossings.size()},
            {"flagged", c.flagged},
            {"shared_stretches", c.shared.size()},
            {"side_by_side", c.side_by_side},
            {"crossings", std::move(crossings)},
            {"shared", std::move(shared)}};
}

Json annual_json(const AnnualSaving& annual) {
    return {{"trips", annual.trips},
            {"trips_counted", annual.trips_counted},
            {"trips_not_counted", annual.trips_not_counted},
            {"time_h", annual.time_h},
            {"fuel_l", annual.fuel_l},
            {"tyre_mm", annual.tyre_mm},
            {"cost", annual.cost},
            {"routes_counted", annual.routes_counted},
            {"routes_total", annual.routes_total},
            {"left_out", annual.left_out}};
}

}  // namespace

std::string report_json(const Solution& solution) {
    Json out = {{"currency", solution.currency}, {"routes", Json::array()}};
    for (std::size_t i = 0; i < solution.routes.size(); ++i) {
        Json route = route_json(solution.routes[i]);
        if (route.contains("turntable") && !route["turntable"].contains("error"))
            route["turntable"]["crossings"] = route_crossings_json(solution.turntable_crossings, i);
        if (route.contains("reverse") && !route["reverse"].contains("error"))
            route["reverse"]["crossings"] = route_crossings_json(solution.reverse_crossings, i);
        out["routes"].push_back(std::move(route));
    }
    out["annual"] = annual_json(solution.annual);
    if (solution.shows_crossings())
        out["crossings"] = {{"min_angle_deg", solution.turntable_crossings.min_angle_deg},
                        {"turntable", variant_crossings_json(solution, CrossingVariant::Turntable)},
                        {"reverse", variant_crossings_json(solution, CrossingVariant::Reverse)}};
    const TurntableFit& fit = solution.turntable_fit;
    out["turntable_fit"] = {{"body_reach_m", fit.body_reach_m}, {"radius_m", fit.radius_m}, {"fits", fit.fits()}};
    // Replace, not throw, on a stray invalid UTF-8 byte: a report must not fail
    // over a name.
    return out.dump(2, ' ', false, Json::error_handler_t::replace) + '\n';
}

}  // namespace haulpath
