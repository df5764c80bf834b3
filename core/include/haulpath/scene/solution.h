#pragma once
// What solving a scene returns: for every pair x dump, the path with a turntable
// and the path reversing in, timed and costed, and the savings.
#include <cstddef>
#include <string>
#include <vector>

#include "haulpath/geom/path.h"
#include "haulpath/site/clearance.h"
#include "haulpath/site/leg_planner.h"
#include "haulpath/trip/cost_model.h"
#include "haulpath/trip/speed_profile.h"
#include "haulpath/trip/truck.h"
#include "haulpath/trip/turntable.h"

namespace haulpath {

// A route's sections: to the dump (or to the reverse point), the reverse into
// the dump, and from the dump to the exit.
enum class SectionKind { Inbound, Reverse, Outbound };

// "inbound", "reverse" or "outbound", as reports and files name them.
const char* section_name(SectionKind kind);

struct Section {
    SectionKind kind = SectionKind::Inbound;
    // Forms of the pieces between waypoints joined by '+', e.g. "LSL+LS".
    std::string form;
    Path path;
    Gear gear = Gear::Forward;
};

// A place where the body comes nearer a barrier than the margin, or overlaps
// it, or leaves the boundary: one per segment and obstacle, at the nearest.
struct Conflict {
    int section = 0;             // index into VariantResult::sections
    int obstacle = kNoObstacle;  // a barrier's index, or kBoundary
    std::string obstacle_name;   // the barrier's name, or "boundary"
    double clearance_m = 0.0;    // 0 when touching or overlapping
    double along_m = 0.0;        // from the start of the trip
    Vec2 at;                     // the obstacle's nearest point
    bool overlapping = false;
};

// How the variant's body keeps clear of the site's barriers and boundary.
struct VariantClearance {
    bool checked = false;        // the site has barriers or a boundary to check against
    double min_m = INFINITY;     // the least clearance over the whole trip
    int obstacle = kNoObstacle;  // what it is to
    std::string obstacle_name;
    double along_m = 0.0;        // where, from the start of the trip
    Vec2 at;
    std::vector<Conflict> conflicts;

    bool ok() const { return conflicts.empty(); }
};

// A via-point the planner chose: where the path passes, on which section, and
// before which of that section's user waypoints (their count when after all):
// where a user waypoint made from it goes in the list.
struct PlannedVia {
    Pose pose;
    SectionKind section = SectionKind::Inbound;
    int before_waypoint = 0;
};

// How the variant's path was found round the barriers (solver.avoid_barriers).
struct VariantPlanning {
    bool active = false;  // the solver planned round barriers for this variant
    // Direct: the plain shortest path was already clear; Planned: found by the
    // search; NoPath: no clear path was found, `no_path` says why, and the
    // variant has no figures.
    PlanStatus status = PlanStatus::Direct;
    std::vector<PlannedVia> via;  // the planner's own via poses, in trip order
    std::vector<Path> plain;   // the unplanned sections, for comparison
    std::string no_path;       // plain words, e.g. "no clear path from West entry to Front dump: ..."
    // With no clear path: where the plain path's body comes nearer a barrier
    // than the margin, overlaps one or leaves the boundary (each conflict's
    // section indexes `plain`, its along_m is along the plain trip), so that
    // what stopped the route can be marked where it would run.
    std::vector<Conflict> plain_conflicts;
    bool reverse_point_moved = false;  // the rule's reverse point was not clear; a clear one was chosen
    // Ends the user placed where the body is not clear, e.g. "the body at
    // West entry overlaps Crusher": a finding (the variant keeps its figures,
    // and its conflicts say where), each such leg left as its plain path.
    std::vector<std::string> placed_not_clear;
    int checks = 0;            // clearance checks the planner spent

    int via_count() const { return static_cast<int>(via.size()); }
};

// "direct", "planned, 3 via-points", "planned, reverse point moved", "no clear path".
std::string planning_text(const VariantPlanning& planning);

// Where on a trip a distance along it falls: the section and how far into it.
struct TripPlace {
    int section = -1;  // -1 on a trip of no sections
    double along_m = 0.0;
};

struct VariantResult {
    std::vector<Section> sections;
    std::vector<Phase> phases;
    std::string form;  // section forms joined by " / ", e.g. "LS / LSR"
    std::string rule;  // which rule produced the approach, e.g. "paper: direct"
    double length_m = 0.0;
    double time_s = 0.0;
    double fuel_l = 0.0;
    double tyre_mm = 0.0;
    double cost = 0.0;
    // Turntable variant: rotation time and angle. Reverse variant: the cusp.
    double rotation_s = 0.0;
    double rotation_rad = 0.0;
    Pose reverse_point;
    bool reverse_point_pinned = false;
    VariantClearance clearance;
    VariantPlanning planning;
    // Why this variant has no figures (no clear path, no reverse point within
    // the solver's limits, no finite geometry); empty when it has them.
    std::string error;

    bool solved() const { return error.empty(); }

    // The first section reaching `along_m` from the trip's start, and how far
    // into it; past the trip's end, the end of the last section.
    TripPlace place_at(double along_m) const;
    // The rear axle's pose `along_m` from the trip's start; past its end, the
    // last section's end pose (a trip of no sections: the origin).
    Pose pose_at(double along_m) const;
    // Where section `section` starts, from the trip's start.
    double section_start_m(int section) const;
};

struct Saving {
    double time_s = 0.0;
    double fuel_l = 0.0;
    double tyre_mm = 0.0;
    double cost = 0.0;
};

// A route's two variants: with a turntable, and reversing in.
enum class CrossingVariant { Turntable, Reverse };

struct RouteResult {
    std::string pair;
    std::string dump;
    double trip_share = 1.0;
    VariantResult turntable;
    VariantResult reverse;
    Saving saving;  // reverse minus turntable, per trip
    // Non-empty when the route has no saving: a variant could not be solved
    // (it says why in its own `error`; the other keeps its figures), or the
    // route's geometry has none.
    std::string error;

    const VariantResult& variant(CrossingVariant v) const { return v == CrossingVariant::Turntable ? turntable : reverse; }
    VariantResult& variant(CrossingVariant v) { return v == CrossingVariant::Turntable ? turntable : reverse; }
};

struct AnnualSaving {
    double trips = 0.0;  // the site's trips a year, over every route
    // Of them, those of the routes with a saving, and those of the routes left
    // out, whose saving is not known and is not counted (trip shares as given).
    double trips_counted = 0.0;
    double trips_not_counted = 0.0;
    double time_h = 0.0;
    double fuel_l = 0.0;
    double tyre_mm = 0.0;
    double cost = 0.0;
    // The routes the figures cover, of how many, and those left out (with no
    // saving to count), each as "West -> Front: reversing, no clear path ...".
    int routes_counted = 0;
    int routes_total = 0;
    std::vector<std::string> left_out;
};

// "over all 4 routes", "over 3 of 4 routes (1 left out: its 29839 trips a
// year are not counted)", or "over no route: none has a saving".
std::string annual_coverage(const AnnualSaving& annual);

// The truck stopped centred on a turntable: its corners reach body_reach_m
// from the centre, and it fits when that is within the disc's radius. Paths
// still end at the disc's centre, as the paper's do; a truck that does not fit
// is a finding to flag, not a reason to stop.
struct TurntableFit {
    double body_reach_m = 0.0;
    double radius_m = 0.0;
    bool fits() const { return body_reach_m <= radius_m; }
};

TurntableFit turntable_fit(const TruckParams& truck, const TurntableParams& turntable);

struct RouteCrossing {
    int route_a = 0, route_b = 0;      // indices into Solution::routes, a < b
    int section_a = 0, section_b = 0;  // into each variant's sections
    Vec2 at;
    double along_a_m = 0.0, along_b_m = 0.0;  // from the start of each route's trip
    double angle_deg = 0.0;                   // between the tangents' lines, 0 to 90
    bool touching = false;                    // the paths touch without crossing
    bool reversing_a = false, reversing_b = false;
    bool flagged = false;  // below solver.min_crossing_angle_deg
};

// A stretch where two routes' trucks would meet: on the same line or circle,
// or side by side, their centrelines nearer than the truck's width so that
// their bodies overlap (scene/crossings.h).
struct SharedStretch {
    int route_a = 0, route_b = 0;
    int section_a = 0, section_b = 0;     // where the stretch starts
    double from_a_m = 0.0, to_a_m = 0.0;  // along route a's trip
    Vec2 from, to;
    bool same_direction = false;  // both trucks drive it the same way
    bool side_by_side = false;    // alongside, not on one trace
    double gap_m = 0.0;           // the least distance between the centrelines
    double length_m() const { return to_a_m - from_a_m; }
};

// Where one variant's routes cross and share stretches (scene/crossings.h).
struct RouteCrossings {
    std::vector<RouteCrossing> crossings;  // by route pair, then along route a
    std::vector<SharedStretch> shared;
    std::vector<int> per_route;            // crossings each route takes part in
    std::vector<int> per_route_flagged;    // of them, below the rule
    std::vector<int> per_route_shared;     // shared stretches each route takes part in
    int flagged = 0;
    int side_by_side = 0;        // of the shared stretches
    double min_angle_deg = 0.0;  // the rule they were flagged by
    // Why the crossings were not looked for (too many routes); empty when
    // they were.
    std::string not_found;
    // Pairs of routes whose findings an editor's solve has not yet listed (it
    // spreads a large site's over frames: scene/deadline.h), found or still
    // to find; the lists hold every other pair's. Always 0 from solve().
    std::size_t pairs_pending = 0;
    // By route: those whose findings in the lists are of the paths they had
    // before an edit (an editor's solve brings a drag's routes up to date
    // before it looks again for their crossings). Empty when none is, as
    // always from solve().
    std::vector<char> routes_moved;
    bool found() const { return not_found.empty(); }
    // Whether the lists' findings of `route` are of its paths as they are.
    bool route_current(int route) const {
        return routes_moved.empty() || route < 0 || static_cast<std::size_t>(route) >= routes_moved.size() ||
               !routes_moved[static_cast<std::size_t>(route)];
    }
    // Looked for, and every pair's found: the lists are the whole answer.
    bool complete() const { return found() && pairs_pending == 0; }
};

struct Solution {
    std::vector<RouteResult> routes;  // pairs in order, dumps in order within each
    // The site's origin in its grid (Site::origin): the solution's positions
    // are less it, and what it writes out adds it back (site_grid.h).
    Vec2 origin;
    AnnualSaving annual;
    std::string currency;
    TurntableFit turntable_fit;
    RouteCrossings turntable_crossings, reverse_crossings;

    const RouteCrossings& crossings(CrossingVariant variant) const {
        return variant == CrossingVariant::Turntable ? turntable_crossings : reverse_crossings;
    }
    // Whether the reports show crossings: there are two routes or more, and
    // their crossings were looked for (solve does; a solution made by hand
    // may not), or it was said why not.
    bool shows_crossings() const {
        return routes.size() >= 2 && (turntable_crossings.per_route.size() == routes.size() || !turntable_crossings.found());
    }
    // Whether the bodies' clearance was checked: the site has barriers or a
    // boundary to check against (the same for every route and variant).
    bool clearance_checked() const {
        for (const RouteResult& route : routes)
            if (route.turntable.clearance.checked) return true;
        return false;
    }
};

// "with a turntable" or "reversing".
const char* crossing_variant_words(CrossingVariant variant);

}  // namespace haulpath
