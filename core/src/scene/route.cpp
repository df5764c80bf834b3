#include "haulpath/scene/route.h"

#include <cmath>
#include <functional>
#include <memory>
#include <utility>

#include "haulpath/curves/one_cusp.h"
#include "haulpath/site/body.h"
#include "haulpath/site/clearance.h"
#include "haulpath/approach/reverse_rule.h"
#include "haulpath/approach/reverse_objective.h"
#include "haulpath/approach/turntable_entry.h"
#include "haulpath/scene/no_path_words.h"
#include "haulpath/site/clear_reverse.h"
#include "haulpath/site/gap_passes.h"
#include "haulpath/site/leg_planner.h"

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

// What the solver plans round: the site's outlines and the body; `active`
// when solver.avoid_barriers is on (by default, whenever there are any).
struct Planning {
    Obstacles obstacles;
    // The gaps between them the legs pass through, worked out once.
    std::shared_ptr<GapPassMemo> gaps = std::make_shared<GapPassMemo>();
    ReverseArcMemo* reverse_arcs = nullptr;  // the solve's, shared by its routes
    PlanningSite site;
    bool active = false;
    PlanMemo* memo = nullptr;  // the caller's plans of earlier solves, when it keeps them
};

Planning planning_of(const Scene& scene, PlanMemo* memo) {
    Planning p;
    p.memo = memo;
    p.obstacles = Obstacles(scene.barriers, scene.site.boundary ? &*scene.site.boundary : nullptr);
    p.active = scene.solver.avoid_barriers.value_or(true) && !p.obstacles.empty();
    p.site = {nullptr, body_shape(scene.truck), scene.truck.clearance_m, scene.truck.turning_radius_m,
              scene.solver.dubins_words};
    return p;
}

// The names legs' ends go by in messages.
std::string waypoint_name(std::size_t index) { return "waypoint " + std::to_string(index + 1); }

// One leg: the shortest Dubins path, or, planning, the best clear path found.
// False (with the reason in `record`) when planning finds none.
bool plan_into(Section& section, const Pose& from, const LegGoal& goal, const std::string& from_name,
               const std::string& to_name, const Scene& scene, const Planning* planning, VariantPlanning& record,
               int before_waypoint, PlanStatus* leg_status = nullptr) {
    if (leg_status) *leg_status = PlanStatus::Direct;
    if (!planning) {
        const Path leg = goal.special ? goal.special(from)
                                      : dubins_shortest_path(from, goal.poses.front(), scene.truck.turning_radius_m,
                                                             scene.solver.dubins_words);
        section.form = join_form(section.form, "+", leg.form());
        section.path.append(leg);
        return true;
    }
    PlanningSite site = planning->site;
    site.obstacles = &planning->obstacles;
    site.gap_memo = planning->gaps.get();
    site.reverse_arcs = planning->reverse_arcs;
    const LegPlan plan = plan_leg_memo(planning->memo, from, goal, site);
    record.checks += plan.checks;
    if (plan.status == PlanStatus::NoPath &&
        (plan.cause == NoPathCause::StartNotClear || plan.cause == NoPathCause::GoalNotClear)) {
        // The user put this end where the body is not clear: what they placed
        // stands, the leg is its plain path, and the clearance check reports
        // the conflict (docs/model.md).
        record.placed_not_clear.push_back(end_not_clear_words(scene, plan, from_name, to_name));
        section.form = join_form(section.form, "+", plan.plain.form());
        section.path.append(plan.plain);
        return true;
    }
    if (plan.status == PlanStatus::NoPath) {
        record.status = PlanStatus::NoPath;
        record.no_path = no_path_words(scene, planning->obstacles, plan, from_name, to_name);
        return false;
    }
    if (leg_status) *leg_status = plan.status;
    if (plan.status == PlanStatus::Planned) record.status = PlanStatus::Planned;
    for (const Pose& via : plan.via) record.via.push_back({via, section.kind, before_waypoint});
    section.form = join_form(section.form, "+", plan.path.form());
    section.path.append(plan.path);
    return true;
}

LegGoal pose_goal(const Pose& to) { return LegGoal{{to}, nullptr, {}}; }

// Waypoint legs up to the last waypoint (or an empty path at `from`); the
// name of where they end goes to `at_name`.
bool legs_through(Section& section, const Pose& from, const std::string& from_name,
                  const std::vector<Pose>& waypoints, const Scene& scene, const Planning* planning,
                  VariantPlanning& record, std::string& at_name) {
    section.path = empty_path(from, scene.truck.turning_radius_m);
    at_name = from_name;
    Pose at = from;
    for (std::size_t i = 0; i < waypoints.size(); ++i) {
        if (!plan_into(section, at, pose_goal(waypoints[i]), at_name, waypoint_name(i), scene, planning, record,
                       static_cast<int>(i)))
            return false;
        at = waypoints[i];
        at_name = waypoint_name(i);
    }
    return true;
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

// The arrival headings a turntable accepts, both edges included: the goal
// poses a planned entry may end on besides the rule's own path.
constexpr int kTurntableArrivalSteps = 18;

LegGoal turntable_goal(const Scene& scene, const DumpPoint& dump) {
    const double r = scene.truck.turning_radius_m;
    const WordSet words = scene.solver.dubins_words;
    const TurntableEntryRule rule = scene.solver.turntable_entry;
    LegGoal goal;
    for (int i = 0; i <= kTurntableArrivalSteps; ++i) {
        const double heading_rad = dump.pose.heading_rad + kHalfPi + kPi * i / kTurntableArrivalSteps;
        goal.poses.push_back({dump.pose.x_m, dump.pose.y_m, wrap_two_pi(heading_rad)});
    }
    const Pose at = dump.pose;
    goal.special = [at, r, words, rule](const Pose& from) { return turntable_entry(from, at, r, words, rule).path; };
    goal.special_key = {static_cast<double>(rule)};
    return goal;
}

// Empty, with the reason in `v.planning`, when planning finds no clear path.
VariantResult turntable_variant(const Scene& scene, const EntryExitPair& pair, const DumpPoint& dump,
                                const RouteWaypoints& waypoints, const Section& outbound, const Limits& limits,
                                const Planning* planning) {
    const double r = scene.truck.turning_radius_m;
    const WordSet words = scene.solver.dubins_words;
    VariantResult v;
    v.planning.active = planning != nullptr;
    Section inbound{SectionKind::Inbound, "", {}, Gear::Forward};
    std::string at_name;
    if (!legs_through(inbound, pair.entry, pair.name + " entry", waypoints.inbound_turntable, scene, planning,
                      v.planning, at_name))
        return v;
    const Pose from = inbound.path.end_pose();
    const TurntableEntryRule rule = scene.solver.turntable_entry;
    const std::string rule_name = rule == TurntableEntryRule::Paper ? "paper: " : "exact: ";
    PlanStatus entry_status = PlanStatus::Direct;
    if (!plan_into(inbound, from, turntable_goal(scene, dump), at_name, dump.name, scene, planning, v.planning,
                   static_cast<int>(waypoints.inbound_turntable.size()), &entry_status))
        return v;
    if (entry_status == PlanStatus::Direct) {
        const TurntableEntry entry = turntable_entry(from, dump.pose, r, words, rule);
        v.rule = rule_name + entry.rule_case;
        v.rotation_rad = entry.rotation_rad;
    } else {
        v.rule = rule_name + "planned";
        v.rotation_rad = turntable_rotation_rad(inbound.path.end_pose().heading_rad, dump.pose.heading_rad);
    }
    v.rotation_s = rotation_time_s(v.rotation_rad, rad_from_deg(scene.turntable.max_angular_speed_degps),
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

// The reverse shape a free-space approach takes: its reverse arc, then its straight.
ReverseShape shape_of(const Path& reverse, double r) {
    ReverseShape shape;
    for (const Segment& seg : reverse.segments) {
        if (seg.steer == Steer::Straight) {
            shape.straight_m += seg.length_m;
        } else {
            shape.side = seg.steer;
            shape.arc_rad += seg.length_m / r;
        }
    }
    return shape;
}

// The rule's reverse approach round the barriers: its free-space choice when
// that is clear, else the best clear one (clear_reverse.h). False, with the
// reason in `record`, when none is.
bool clear_reverse_choice(const Scene& scene, const Pose& from, const std::string& from_name, const DumpPoint& dump,
                          double fixed_inbound_m, int waypoint_count, const Planning& planning, ReverseChoice& choice,
                          VariantPlanning& record) {
    PlanningSite site = planning.site;
    site.obstacles = &planning.obstacles;
    site.gap_memo = planning.gaps.get();
    site.reverse_arcs = planning.reverse_arcs;
    const double r = scene.truck.turning_radius_m;
    const double margin_m = site.effective_margin_m();
    // The rule's own choice, when its plain path and its reverse keep clear.
    const Path plain = plain_leg_path(from, pose_goal(choice.approach.reverse_point), site);
    record.checks += 2;
    if (first_conflict(plain, site.body, planning.obstacles, margin_m) == kNoObstacle &&
        first_conflict(choice.approach.reverse, site.body, planning.obstacles, margin_m) == kNoObstacle)
        return true;
    const ApproachRules& rules = scene.solver;
    ReverseLimits limits;
    limits.min_straight_m = rules.effective_min_reverse_straight_m();
    if (rules.max_reverse_length_m) limits.max_length_m = *rules.max_reverse_length_m;
    std::function<double(double, double)> objective = [](double forward_m, double reverse_m) { return forward_m + reverse_m; };
    if (rules.reverse_point != ReversePointRule::Paper) {
        const ReverseObjective cost(scene.truck, scene.costs,
                                    rules.reverse_point == ReversePointRule::Fastest ? ReverseMeasure::Time
                                                                                     : ReverseMeasure::Money,
                                    fixed_inbound_m);
        objective = [cost](double forward_m, double reverse_m) { return cost(forward_m, reverse_m); };
    }
    const ReverseShape free_shape = shape_of(choice.approach.reverse, r);
    const ClearReverse clear = choose_clear_reverse(from, dump.pose, site, objective, limits, free_shape, {},
                                                   planning.memo);
    record.checks += clear.checks;
    if (!clear.shape) {
        record.status = PlanStatus::NoPath;
        record.no_path = clear.candidates_clear > 0 && clear.first_failure.cause != NoPathCause::None
                             ? no_path_words(scene, planning.obstacles, clear.first_failure, from_name,
                                             "a reverse point for " + dump.name)
                             : no_clear_reverse_words(scene, from_name, dump.name, clear.reverse_blocked_by,
                                                      clear.candidates_clear);
        return false;
    }
    // Another reverse point than the rule's own, or a planned way to it.
    record.status = PlanStatus::Planned;
    record.reverse_point_moved = clear.shape->arc_rad != free_shape.arc_rad ||
                                 clear.shape->straight_m != free_shape.straight_m ||
                                 (free_shape.arc_rad > 0.0 && clear.shape->side != free_shape.side);
    for (const Pose& via : clear.forward.via) record.via.push_back({via, SectionKind::Inbound, waypoint_count});
    choice.approach = clear.approach;
    const std::string rule = rules.reverse_point == ReversePointRule::Paper      ? "paper"
                             : rules.reverse_point == ReversePointRule::Fastest ? "fastest"
                                                                                : "cheapest";
    choice.rule = rule + " (clear): " + reverse_shape_text(*clear.shape);
    return true;
}

// Empty, with `error` set, when no reverse point satisfies the solver's
// limits, or with the reason in `v.planning` when no clear path is found.
VariantResult reverse_variant(const Scene& scene, const EntryExitPair& pair, const DumpPoint& dump,
                              const RouteSettings* settings, const Section& outbound, const Limits& limits,
                              const Planning* planning, std::string& error) {
    const double r = scene.truck.turning_radius_m;
    const WordSet words = scene.solver.dubins_words;
    const std::vector<Pose>& waypoints = settings ? settings->waypoints.inbound_reverse : kNoWaypoints;
    VariantResult v;
    v.planning.active = planning != nullptr;
    Section inbound{SectionKind::Inbound, "", {}, Gear::Forward};
    std::string at_name;
    if (!legs_through(inbound, pair.entry, pair.name + " entry", waypoints, scene, planning, v.planning, at_name))
        return v;
    const Pose from = inbound.path.end_pose();
    ReverseApproach approach;
    if (settings && settings->reverse_point) {
        approach = reverse_approach_pinned(from, *settings->reverse_point, dump.pose, r, words);
        v.rule = "pinned";
        v.reverse_point_pinned = true;
        if (planning) {
            Section forward{SectionKind::Inbound, "", empty_path(from, r), Gear::Forward};
            if (!plan_into(forward, from, pose_goal(*settings->reverse_point), at_name, "the pinned reverse point", scene,
                           planning, v.planning, static_cast<int>(waypoints.size())))
                return v;
            approach.forward = forward.path;
            const int blocked = first_conflict(approach.reverse, planning->site.body, planning->obstacles,
                                               planning->site.effective_margin_m());
            if (blocked != kNoObstacle) {
                v.planning.status = PlanStatus::NoPath;
                v.planning.no_path = pinned_reverse_blocked_words(scene, dump.name, blocked);
                return v;
            }
        }
    } else {
        ReverseChoice choice = choose_reverse_point(from, dump.pose, scene.truck, scene.costs, scene.solver,
                                                   inbound.path.length_m());
        if (!choice.error.empty()) {
            error = choice.error;
            return {};
        }
        if (planning && !clear_reverse_choice(scene, from, at_name, dump, inbound.path.length_m(),
                                              static_cast<int>(waypoints.size()), *planning, choice, v.planning))
            return v;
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

RouteResult solve_route(const Scene& scene, const EntryExitPair& pair, const DumpPoint& dump,
                        const RouteSettings* settings, PlanMemo* memo, ReverseArcMemo* reverse_arcs) {
    RouteResult result;
    result.pair = pair.name;
    result.dump = dump.name;
    result.trip_share = settings ? settings->trip_share : 1.0;
    const RouteWaypoints no_waypoints;
    const RouteWaypoints& waypoints = settings ? settings->waypoints : no_waypoints;
    const Limits limits = limits_of(scene.truck);
    Planning planning = planning_of(scene, memo);
    planning.reverse_arcs = reverse_arcs;
    const Planning* planner = planning.active ? &planning : nullptr;
    // The outbound section both variants share.
    VariantPlanning outbound_planning;
    outbound_planning.active = planning.active;
    Section outbound{SectionKind::Outbound, "", {}, Gear::Forward};
    std::string at_name;
    const bool outbound_ok = legs_through(outbound, dump.pose, dump.name, waypoints.outbound, scene, planner,
                                          outbound_planning, at_name) &&
                             plan_into(outbound, outbound.path.end_pose(), pose_goal(pair.exit), at_name,
                                       pair.name + " exit", scene, planner, outbound_planning,
                                       static_cast<int>(waypoints.outbound.size()));
    result.turntable = turntable_variant(scene, pair, dump, waypoints, outbound, limits, planner);
    result.reverse = reverse_variant(scene, pair, dump, settings, outbound, limits, planner, result.error);
    if (planner) {
        // Beside each planned variant, the path it would take with no barriers.
        std::string ignored;
        const Section plain_out = [&] {
            Section s{SectionKind::Outbound, "", {}, Gear::Forward};
            VariantPlanning none;
            std::string name;
            legs_through(s, dump.pose, dump.name, waypoints.outbound, scene, nullptr, none, name);
            plan_into(s, s.path.end_pose(), pose_goal(pair.exit), name, "", scene, nullptr, none, 0);
            return s;
        }();
        const VariantResult plain_turntable = turntable_variant(scene, pair, dump, waypoints, plain_out, limits, nullptr);
        const VariantResult plain_reverse = reverse_variant(scene, pair, dump, settings, plain_out, limits, nullptr, ignored);
        for (const Section& s : plain_turntable.sections) result.turntable.planning.plain.push_back(s.path);
        for (const Section& s : plain_reverse.sections) result.reverse.planning.plain.push_back(s.path);
        // The shared outbound's planning counts in both variants.
        for (VariantResult* v : {&result.turntable, &result.reverse}) {
            VariantPlanning& p = v->planning;
            p.checks += outbound_planning.checks;
            p.via.insert(p.via.end(), outbound_planning.via.begin(), outbound_planning.via.end());
            p.placed_not_clear.insert(p.placed_not_clear.end(), outbound_planning.placed_not_clear.begin(),
                                      outbound_planning.placed_not_clear.end());
            if (p.status != PlanStatus::NoPath && outbound_planning.status != PlanStatus::Direct) {
                p.status = outbound_planning.status;
                if (!outbound_ok) p.no_path = outbound_planning.no_path;
            }
        }
    }
    check_clearance(result.turntable, scene, planning.obstacles);
    check_clearance(result.reverse, scene, planning.obstacles);
    // A variant with no clear path keeps how it was planned (and the plain
    // paths) and says why, not figures; the other variant keeps its own.
    for (VariantResult* v : {&result.turntable, &result.reverse}) {
        if (v->planning.status != PlanStatus::NoPath) continue;
        VariantPlanning kept = std::move(v->planning);
        *v = {};
        v->planning = std::move(kept);
        v->error = v->planning.no_path;
        VariantResult plain;
        for (const Path& path : v->planning.plain) plain.sections.push_back({SectionKind::Inbound, "", path, Gear::Forward});
        check_clearance(plain, scene, planning.obstacles);
        v->planning.plain_conflicts = std::move(plain.clearance.conflicts);
    }
    // No reverse point within the solver's limits: the reverse variant is empty.
    if (!result.error.empty() && result.reverse.error.empty()) result.reverse.error = result.error;
    for (const VariantResult* v : {&result.turntable, &result.reverse}) {
        if (!result.error.empty() || v->error.empty()) continue;
        result.error = (v == &result.turntable ? "with a turntable, " : "reversing, ") + v->error;
    }
    if (!result.error.empty()) return result;
    if (!finite_variant(result.turntable) || !finite_variant(result.reverse)) {
        result.error = "the geometry of this route has no finite solution";
        result.turntable = {};
        result.reverse = {};
        result.turntable.error = result.reverse.error = result.error;
        return result;
    }
    result.saving.time_s = result.reverse.time_s - result.turntable.time_s;
    result.saving.fuel_l = result.reverse.fuel_l - result.turntable.fuel_l;
    result.saving.tyre_mm = result.reverse.tyre_mm - result.turntable.tyre_mm;
    result.saving.cost = result.reverse.cost - result.turntable.cost;
    return result;
}

}  // namespace haulpath
