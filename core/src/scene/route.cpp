#include "haulpath/scene/route.h"

#include <cmath>
#include <utility>

#include "haulpath/curves/one_cusp.h"
#include "haulpath/site/body.h"
#include "haulpath/site/clearance.h"
#include "haulpath/approach/reverse_rule.h"
#include "haulpath/approach/turntable_entry.h"

namespace haulpath {
namespace {

std::string join_form(const std::string& a, const std::string& sep, const std::string& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return a + sep + b;
}

Path empty_path(const Pose& at, double r) {
    Path path;
    path.start = at;
    path.turning_radius_m = r;
    return path;
}

// Waypoint legs up to the last waypoint (or an empty path at `from`).
Section legs_through(SectionKind kind, const Pose& from, const std::vector<Pose>& waypoints,
                     double r, WordSet words) {
    Section section{kind, "", empty_path(from, r), Gear::Forward};
    Pose at = from;
    for (const Pose& waypoint : waypoints) {
        const Path leg = dubins_shortest_path(at, waypoint, r, words);
        section.form = join_form(section.form, "+", leg.form());
        section.path.append(leg);
        at = waypoint;
    }
    return section;
}

void add_leg(Section& section, const Path& leg) {
    section.form = join_form(section.form, "+", leg.form());
    section.path.append(leg);
}

std::string display_form(const std::string& form) { return form.empty() ? "-" : form; }

const std::vector<Pose> kNoWaypoints;

struct Limits {
    LinearLimits forward;
    LinearLimits reverse;
};

Limits limits_of(const TruckParams& truck) {
    return {{mps_from_kmh(truck.max_forward_speed_kmh), truck.acceleration_mps2, truck.deceleration_mps2},
            {mps_from_kmh(truck.max_reverse_speed_kmh), truck.acceleration_mps2, truck.deceleration_mps2}};
}

void append_phases(std::vector<Phase>& to, const std::vector<Phase>& from) {
    to.insert(to.end(), from.begin(), from.end());
}

Phase still_phase(PhaseKind kind, double duration_s) {
    Phase phase;
    phase.kind = kind;
    phase.loaded = true;
    phase.duration_s = duration_s;
    return phase;
}

void finish(VariantResult& v, const Section& outbound, const Scene& scene, const Limits& limits) {
    v.phases.push_back(still_phase(PhaseKind::Tip, scene.truck.tipping_duration_s));
    append_phases(v.phases, drive_phases(outbound.path.length_m(), Boundary::Rest, Boundary::FullSpeed,
                                         limits.forward, Gear::Forward, false));
    v.sections.push_back(outbound);
    apply_rates(v.phases, scene.truck);
    const TripCost trip = total(v.phases, scene.costs);
    v.time_s = trip.time_s;
    v.fuel_l = trip.fuel_l;
    v.tyre_mm = trip.tyre_mm;
    v.cost = trip.cost;
    v.length_m = 0.0;
    for (const Section& s : v.sections) v.length_m += s.path.length_m();
}

VariantResult turntable_variant(const Scene& scene, const EntryExitPair& pair, const DumpPoint& dump,
                                const RouteWaypoints& waypoints, const Section& outbound,
                                const Limits& limits) {
    const double r = scene.truck.turning_radius_m;
    const WordSet words = scene.solver.dubins_words;
    VariantResult v;
    Section inbound = legs_through(SectionKind::Inbound, pair.entry, waypoints.inbound_turntable, r, words);
    const TurntableEntryRule rule = scene.solver.turntable_entry;
    const TurntableEntry entry = turntable_entry(inbound.path.end_pose(), dump.pose, r, words, rule);
    add_leg(inbound, entry.path);
    v.rule = (rule == TurntableEntryRule::Paper ? "paper: " : "exact: ") + entry.rule_case;
    v.rotation_rad = entry.rotation_rad;
    v.rotation_s = rotation_time_s(entry.rotation_rad, rad_from_deg(scene.turntable.max_angular_speed_degps),
                                   rad_from_deg(scene.turntable.angular_acceleration_degps2));
    v.form = display_form(inbound.form) + " / " + display_form(outbound.form);
    // Full speed at the entry, stopped on the turntable; it turns, the truck tips.
    v.phases = drive_phases(inbound.path.length_m(), Boundary::FullSpeed, Boundary::Rest, limits.forward,
                            Gear::Forward, true);
    v.sections.push_back(inbound);
    v.phases.push_back(still_phase(PhaseKind::Rotate, v.rotation_s));
    finish(v, outbound, scene, limits);
    return v;
}

// Empty, with `error` set, when no reverse point satisfies the solver's limits.
VariantResult reverse_variant(const Scene& scene, const EntryExitPair& pair, const DumpPoint& dump,
                              const RouteSettings* settings, const Section& outbound, const Limits& limits,
                              std::string& error) {
    const double r = scene.truck.turning_radius_m;
    const WordSet words = scene.solver.dubins_words;
    const std::vector<Pose>& waypoints = settings ? settings->waypoints.inbound_reverse : kNoWaypoints;
    VariantResult v;
    Section inbound = legs_through(SectionKind::Inbound, pair.entry, waypoints, r, words);
    const Pose from = inbound.path.end_pose();
    ReverseApproach approach;
    if (settings && settings->reverse_point) {
        approach = reverse_approach_pinned(from, *settings->reverse_point, dump.pose, r, words);
        v.rule = "pinned";
        v.reverse_point_pinned = true;
    } else {
        ReverseChoice choice = choose_reverse_point(from, dump.pose, scene.truck, scene.costs, scene.solver,
                                                   inbound.path.length_m());
        if (!choice.error.empty()) {
            error = choice.error;
            return {};
        }
        approach = std::move(choice.approach);
        v.rule = choice.rule;
    }
    add_leg(inbound, approach.forward);
    v.reverse_point = approach.reverse_point;
    Section reverse{SectionKind::Reverse, approach.reverse.form(), approach.reverse, Gear::Reverse};
    v.form = display_form(inbound.form) + "|" + display_form(reverse.form) + " / " + display_form(outbound.form);
    // Full speed at the entry, stopped at the reverse point (for the gear change,
    // when the project gives it a time); reverse from rest to rest.
    v.phases = drive_phases(inbound.path.length_m(), Boundary::FullSpeed, Boundary::Rest, limits.forward,
                            Gear::Forward, true);
    if (scene.truck.gear_change_s > 0.0) v.phases.push_back(still_phase(PhaseKind::GearChange, scene.truck.gear_change_s));
    append_phases(v.phases, drive_phases(reverse.path.length_m(), Boundary::Rest, Boundary::Rest,
                                         limits.reverse, Gear::Reverse, true));
    v.sections.push_back(inbound);
    v.sections.push_back(reverse);
    finish(v, outbound, scene, limits);
    return v;
}

// The body's clearance along each section, in order, as the trip drives them.
std::string obstacle_name(const Scene& scene, int obstacle) {
    if (obstacle == kBoundary) return "boundary";
    if (obstacle >= 0 && obstacle < static_cast<int>(scene.barriers.size())) return scene.barriers[obstacle].name;
    return "";
}

void check_clearance(VariantResult& v, const Scene& scene, const Obstacles& obstacles) {
    if (obstacles.empty()) return;
    VariantClearance& c = v.clearance;
    c.checked = true;
    const BodyShape body = body_shape(scene.truck);
    double trip_m = 0.0;
    for (std::size_t s = 0; s < v.sections.size(); ++s) {
        const Path& path = v.sections[s].path;
        const PathClearance section = path_clearance(path, body, obstacles, scene.truck.clearance_m);
        if (section.closest.clearance_m < c.min_m) {
            c.min_m = section.closest.clearance_m;
            c.obstacle = section.closest.obstacle;
            c.obstacle_name = obstacle_name(scene, c.obstacle);
            c.along_m = trip_m + section.closest.along_m;
            c.at = section.closest.obstacle_point;
        }
        for (const Approach& a : section.conflicts) {
            c.conflicts.push_back({static_cast<int>(s), a.obstacle, obstacle_name(scene, a.obstacle), a.clearance_m,
                                   trip_m + a.along_m, a.obstacle_point, a.overlapping});
        }
        trip_m += path.length_m();
    }
}

bool finite_variant(const VariantResult& v) {
    return std::isfinite(v.time_s) && std::isfinite(v.fuel_l) && std::isfinite(v.tyre_mm) &&
           std::isfinite(v.cost) && std::isfinite(v.length_m);
}

}  // namespace

Section waypoint_section(SectionKind kind, const Pose& from, const std::vector<Pose>& waypoints,
                         const Pose& to, double turning_radius_m, WordSet words) {
    Section section = legs_through(kind, from, waypoints, turning_radius_m, words);
    add_leg(section, dubins_shortest_path(section.path.end_pose(), to, turning_radius_m, words));
    return section;
}

RouteResult solve_route(const Scene& scene, const EntryExitPair& pair, const DumpPoint& dump,
                        const RouteSettings* settings) {
    RouteResult result;
    result.pair = pair.name;
    result.dump = dump.name;
    result.trip_share = settings ? settings->trip_share : 1.0;
    const RouteWaypoints no_waypoints;
    const RouteWaypoints& waypoints = settings ? settings->waypoints : no_waypoints;
    const Limits limits = limits_of(scene.truck);
    const Section outbound = waypoint_section(SectionKind::Outbound, dump.pose, waypoints.outbound, pair.exit,
                                              scene.truck.turning_radius_m, scene.solver.dubins_words);
    result.turntable = turntable_variant(scene, pair, dump, waypoints, outbound, limits);
    result.reverse = reverse_variant(scene, pair, dump, settings, outbound, limits, result.error);
    const Obstacles obstacles(scene.barriers, scene.site.boundary ? &*scene.site.boundary : nullptr);
    check_clearance(result.turntable, scene, obstacles);
    check_clearance(result.reverse, scene, obstacles);
    if (!result.error.empty()) {
        result.turntable = {};
        return result;
    }
    if (!finite_variant(result.turntable) || !finite_variant(result.reverse)) {
        result.error = "the geometry of this route has no finite solution";
        result.turntable = {};
        result.reverse = {};
        return result;
    }
    result.saving.time_s = result.reverse.time_s - result.turntable.time_s;
    result.saving.fuel_l = result.reverse.fuel_l - result.turntable.fuel_l;
    result.saving.tyre_mm = result.reverse.tyre_mm - result.turntable.tyre_mm;
    result.saving.cost = result.reverse.cost - result.turntable.cost;
    return result;
}

}  // namespace haulpath
