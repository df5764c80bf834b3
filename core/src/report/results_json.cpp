#include "haulpath/report/results_json.h"

#include <cmath>
#include <string>

#include "haulpath/report/crossing_text.h"
#include "haulpath/report/decision_report.h"
#include "haulpath/report/json_writer.h"
#include "haulpath/scene/site_grid.h"
#include "report_text.h"

namespace haulpath {
namespace {

using namespace report_text;

// Written in the documented reading order, member by member.

void pose_json(JsonWriter& w, const Pose& pose) {
    w.begin_object();
    w.key("x_m").value(pose.x_m);
    w.key("y_m").value(pose.y_m);
    w.key("bearing_deg").value(bearing_deg_from_heading(pose.heading_rad));
    w.end_object();
}

// The segments in order, so that any tool can trace the section again from
// its start: L and R arcs of the turning radius, S straights.
void segments_json(JsonWriter& w, const Path& path) {
    w.begin_array();
    for (const Segment& segment : path.segments) {
        w.begin_object();
        w.key("kind").value(std::string(1, steer_letter(segment.steer)));
        w.key("length_m").value(segment.length_m);
        w.key("gear").value(gear_name(segment.gear));
        w.end_object();
    }
    w.end_array();
}

void section_json(JsonWriter& w, const Section& section) {
    w.begin_object();
    w.key("name").value(section_name(section.kind));
    w.key("form").value(section.form);
    w.key("length_m").value(section.path.length_m());
    w.key("direction").value(gear_name(section.gear));
    w.key("start");
    pose_json(w, section.path.start);
    w.key("end");
    pose_json(w, section.path.end_pose());
    w.key("turning_radius_m").value(section.path.turning_radius_m);
    w.key("segments");
    segments_json(w, section.path);
    w.end_object();
}

// null when the site has no barriers or boundary to check against.
void clearance_json(JsonWriter& w, const VariantResult& v) {
    const VariantClearance& c = v.clearance;
    if (!c.checked) return w.null();
    const bool none = c.min_m == INFINITY;
    w.begin_object();
    if (none) w.key("min_m").null();
    else w.key("min_m").value(c.min_m);
    if (none) w.key("barrier").null();
    else w.key("barrier").value(c.obstacle_name);
    if (none) w.key("at_m").null();
    else w.key("at_m").value(c.along_m);
    w.key("ok").value(c.ok());
    w.key("conflicts").begin_array();
    for (const Conflict& conflict : c.conflicts) {
        w.begin_object();
        w.key("barrier").value(conflict.obstacle_name);
        w.key("section").value(section_name(v.sections[conflict.section].kind));
        w.key("clearance_m").value(conflict.clearance_m);
        w.key("at_m").value(conflict.along_m);
        w.key("overlapping").value(conflict.overlapping);
        w.key("x_m").value(conflict.at.x_m);
        w.key("y_m").value(conflict.at.y_m);
        w.end_object();
    }
    w.end_array();
    w.end_object();
}

// null when the solver did not plan round barriers (none, or avoid_barriers off).
void planning_json(JsonWriter& w, const VariantPlanning& p) {
    if (!p.active) return w.null();
    const char* status = p.status == PlanStatus::Direct ? "direct" : p.status == PlanStatus::Planned ? "planned" : "no_path";
    w.begin_object();
    w.key("status").value(status);
    w.key("via_points").begin_array();
    for (const PlannedVia& v : p.via) {
        w.begin_object();
        w.key("x_m").value(v.pose.x_m);
        w.key("y_m").value(v.pose.y_m);
        w.key("bearing_deg").value(bearing_deg_from_heading(v.pose.heading_rad));
        w.key("section").value(section_name(v.section));
        w.end_object();
    }
    w.end_array();
    if (!p.placed_not_clear.empty()) {
        w.key("placed_not_clear").begin_array();
        for (const std::string& words : p.placed_not_clear) w.value(words);
        w.end_array();
    }
    w.key("clearance_checks").value(p.checks);
    w.end_object();
}

void phase_json(JsonWriter& w, const Phase& phase) {
    w.begin_object();
    w.key("kind").value(phase_name(phase.kind));
    w.key("gear").value(gear_name(phase.gear));
    w.key("loaded").value(phase.loaded);
    w.key("duration_s").value(phase.duration_s);
    w.key("distance_m").value(phase.distance_m);
    w.key("start_speed_mps").value(phase.start_speed_mps);
    w.key("end_speed_mps").value(phase.end_speed_mps);
    w.key("fuel_l").value(phase.fuel_l);
    w.key("tyre_mm").value(phase.tyre_mm);
    w.end_object();
}

// The members both variants share; each caller adds its own before the lists.
void variant_summary_json(JsonWriter& w, const VariantResult& variant) {
    w.key("time_s").value(variant.time_s);
    w.key("fuel_l").value(variant.fuel_l);
    w.key("tyre_mm").value(variant.tyre_mm);
    w.key("cost").value(variant.cost);
    w.key("length_m").value(variant.length_m);
    w.key("form").value(variant.form);
    w.key("rule").value(variant.rule);
    w.key("clearance");
    clearance_json(w, variant);
    w.key("planning");
    planning_json(w, variant.planning);
}

void lists_json(JsonWriter& w, const VariantResult& variant) {
    w.key("sections").begin_array();
    for (const Section& section : variant.sections) section_json(w, section);
    w.end_array();
    w.key("phases").begin_array();
    for (const Phase& phase : variant.phases) phase_json(w, phase);
    w.end_array();
}

// What a route's variant crosses: counts, for the tables; the crossings
// themselves are listed once, in the solution's "crossings".
void route_crossings_json(JsonWriter& w, const RouteCrossings& c, std::size_t route) {
    if (route >= c.per_route.size()) return w.null();
    w.begin_object();
    w.key("crossings").value(c.per_route[route]);
    w.key("flagged").value(c.per_route_flagged[route]);
    w.key("shared_stretches").value(c.per_route_shared[route]);
    w.end_object();
}

void turntable_json(JsonWriter& w, const VariantResult& variant) {
    variant_summary_json(w, variant);
    w.key("rotation_s").value(variant.rotation_s);
    w.key("rotation_deg").value(deg_from_rad(variant.rotation_rad));
    lists_json(w, variant);
}

void reverse_json(JsonWriter& w, const VariantResult& variant) {
    variant_summary_json(w, variant);
    w.key("reverse_point");
    pose_json(w, variant.reverse_point);
    w.key("reverse_point_pinned").value(variant.reverse_point_pinned);
    lists_json(w, variant);
}

// A variant's figures and what it crosses, or (`figures_shown` false) only
// its own error: zeros would read as real results.
void variant_json(JsonWriter& w, const VariantResult& v, bool figures_shown,
                  void (*figures)(JsonWriter&, const VariantResult&), const RouteCrossings& crossings,
                  std::size_t route) {
    w.begin_object();
    if (figures_shown) {
        figures(w, v);
        w.key("crossings");
        route_crossings_json(w, crossings, route);
    } else {
        w.key("error").value(v.error);
    }
    w.end_object();
}

// A route with no saving carries its error and no saving.
void route_json(JsonWriter& w, const Solution& solution, std::size_t i) {
    const RouteResult& route = solution.routes[i];
    w.begin_object();
    w.key("pair").value(route.pair);
    w.key("dump").value(route.dump);
    w.key("trip_share").value(route.trip_share);
    const bool failed = !route.error.empty();
    if (failed) w.key("error").value(route.error);
    if (!failed || !route.turntable.error.empty() || !route.reverse.error.empty()) {
        // A solved route shows both variants' figures; a failed one, those of
        // each variant that was solved.
        w.key("turntable");
        variant_json(w, route.turntable, !failed || route.turntable.solved(), turntable_json,
                     solution.turntable_crossings, i);
        w.key("reverse");
        variant_json(w, route.reverse, !failed || route.reverse.solved(), reverse_json, solution.reverse_crossings, i);
    }
    if (!failed) {
        w.key("saving").begin_object();
        w.key("time_s").value(route.saving.time_s);
        w.key("fuel_l").value(route.saving.fuel_l);
        w.key("tyre_mm").value(route.saving.tyre_mm);
        w.key("cost").value(route.saving.cost);
        w.end_object();
    }
    w.end_object();
}

void route_ref_json(JsonWriter& w, const Solution& solution, CrossingVariant variant, int route, int section) {
    const RouteResult& r = solution.routes[route];
    const Section& s = r.variant(variant).sections[section];
    w.begin_object();
    w.key("pair").value(r.pair);
    w.key("dump").value(r.dump);
    w.key("section").value(section_name(s.kind));
    w.key("direction").value(gear_name(s.gear));
    w.end_object();
}

void point_json(JsonWriter& w, Vec2 p) {
    w.begin_object();
    w.key("x_m").value(p.x_m);
    w.key("y_m").value(p.y_m);
    w.end_object();
}

void variant_crossings_json(JsonWriter& w, const Solution& solution, CrossingVariant variant) {
    const RouteCrossings& c = solution.crossings(variant);
    w.begin_object();
    if (!c.found()) {
        w.key("not_found").value(c.not_found);
        return w.end_object();
    }
    w.key("count").value(c.crossings.size());
    w.key("flagged").value(c.flagged);
    w.key("shared_stretches").value(c.shared.size());
    w.key("side_by_side").value(c.side_by_side);
    const std::size_t crossings_listed = listed_of(c.crossings.size(), kCrossingsListedInJson);
    const std::size_t shared_listed = listed_of(c.shared.size(), kCrossingsListedInJson);
    w.key("crossings_listed").value(crossings_listed);
    w.key("shared_listed").value(shared_listed);
    w.key("crossings").begin_array();
    for (std::size_t k = 0; k < crossings_listed; ++k) {
        const RouteCrossing& x = c.crossings[k];
        w.begin_object();
        w.key("a");
        route_ref_json(w, solution, variant, x.route_a, x.section_a);
        w.key("b");
        route_ref_json(w, solution, variant, x.route_b, x.section_b);
        w.key("x_m").value(x.at.x_m);
        w.key("y_m").value(x.at.y_m);
        w.key("at_a_m").value(x.along_a_m);
        w.key("at_b_m").value(x.along_b_m);
        w.key("angle_deg").value(x.angle_deg);
        w.key("touching").value(x.touching);
        w.key("flagged").value(x.flagged);
        w.end_object();
    }
    w.end_array();
    w.key("shared").begin_array();
    for (std::size_t k = 0; k < shared_listed; ++k) {
        const SharedStretch& s = c.shared[k];
        w.begin_object();
        w.key("a");
        route_ref_json(w, solution, variant, s.route_a, s.section_a);
        w.key("b");
        route_ref_json(w, solution, variant, s.route_b, s.section_b);
        w.key("kind").value(s.side_by_side ? "side_by_side" : "one_path");
        w.key("length_m").value(s.length_m());
        w.key("gap_m").value(s.gap_m);
        w.key("same_direction").value(s.same_direction);
        w.key("from_a_m").value(s.from_a_m);
        w.key("to_a_m").value(s.to_a_m);
        w.key("from");
        point_json(w, s.from);
        w.key("to");
        point_json(w, s.to);
        w.end_object();
    }
    w.end_array();
    w.end_object();
}

void annual_json(JsonWriter& w, const AnnualSaving& annual) {
    w.begin_object();
    w.key("trips").value(annual.trips);
    w.key("trips_counted").value(annual.trips_counted);
    w.key("trips_not_counted").value(annual.trips_not_counted);
    w.key("time_h").value(annual.time_h);
    w.key("fuel_l").value(annual.fuel_l);
    w.key("tyre_mm").value(annual.tyre_mm);
    w.key("cost").value(annual.cost);
    w.key("routes_counted").value(annual.routes_counted);
    w.key("routes_total").value(annual.routes_total);
    w.key("left_out").begin_array();
    for (const std::string& route : annual.left_out) w.value(route);
    w.end_array();
    w.end_object();
}

}  // namespace

std::string report_json(const Solution& solution, const Decision* decision) {
    // Positions as the site's grid has them.
    if (solution.origin != Vec2{}) return report_json(solution_in_grid(solution), decision);
    JsonWriter w;
    w.begin_object();
    w.key("currency").value(solution.currency);
    w.key("routes").begin_array();
    for (std::size_t i = 0; i < solution.routes.size(); ++i) route_json(w, solution, i);
    w.end_array();
    w.key("annual");
    annual_json(w, solution.annual);
    if (solution.shows_crossings()) {
        w.key("crossings").begin_object();
        w.key("min_angle_deg").value(solution.turntable_crossings.min_angle_deg);
        w.key("turntable");
        variant_crossings_json(w, solution, CrossingVariant::Turntable);
        w.key("reverse");
        variant_crossings_json(w, solution, CrossingVariant::Reverse);
        w.end_object();
    }
    const TurntableFit& fit = solution.turntable_fit;
    w.key("turntable_fit").begin_object();
    w.key("body_reach_m").value(fit.body_reach_m);
    w.key("radius_m").value(fit.radius_m);
    w.key("fits").value(fit.fits());
    w.end_object();
    if (decision) {
        w.key("decision");
        decision_json(w, *decision);
    }
    w.end_object();
    return w.text() + '\n';
}

}  // namespace haulpath
