#include "haulpath/scene/reduce_crossings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "haulpath/curves/dubins.h"
#include "haulpath/scene/scene_edits.h"
#include "haulpath/scene/solve_cache.h"
#include "haulpath/trip/operations.h"

namespace haulpath {
namespace {

// Bounds on the work: problems looked at per round, rounds, and re-solves in
// all. The demo needs under two hundred re-solves; a site with hundreds of
// flagged crossings stops at the budget and says so.
constexpr std::size_t kProblemsPerRound = 16;
constexpr int kMaxRounds = 64;
constexpr int kMaxTries = 1000;
// Where along a section the user's waypoints are, found to this.
constexpr double kWaypointStepM = 0.25;
// The angle of a square crossing, the most a crossing is raised to.
constexpr double kSquareDeg = 90.0;

std::string label(const RouteResult& r) { return r.pair + " -> " + r.dump; }

std::string number(double v, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

std::string pose_words(const Pose& p) {
    return "(" + number(p.x_m, 1) + ", " + number(p.y_m, 1) + "), bearing " +
           number(bearing_deg_from_heading(p.heading_rad), 1) + " degrees";
}

// A change to one route's settings, as it is written into the project.
struct Edit {
    std::string pair, dump;
    bool pin_reverse = false;  // else: a waypoint added
    WaypointList list = WaypointList::Outbound;
    int position = 0;
    Pose pose;
};

// One or two edits (a crossing squared from both sides) taken together.
struct Choice {
    std::vector<Edit> edits;
    std::string route;  // "West -> Front", or both routes' names
    std::string description;
};

void apply(Scene& scene, const Choice& c) {
    for (const Edit& e : c.edits) {
        if (e.pin_reverse) {
            scene.route_settings_for_edit(e.pair, e.dump).reverse_point = e.pose;
        } else {
            insert_waypoint(scene, e.pair, e.dump, e.list, e.position, e.pose);
        }
    }
}

Choice single(const Edit& e, std::string description) {
    return {{e}, e.pair + " -> " + e.dump, std::move(description)};
}

int conflicts(const Solution& s) {
    int n = 0;
    for (const RouteResult& r : s.routes)
        n += static_cast<int>(r.turntable.clearance.conflicts.size() + r.reverse.clearance.conflicts.size());
    return n;
}

int unsolved(const Solution& s) {
    int n = 0;
    for (const RouteResult& r : s.routes) n += (r.turntable.solved() ? 0 : 1) + (r.reverse.solved() ? 0 : 1);
    return n;
}

// Both variants' cost per trip, weighted by trip share: what a choice adds.
double weighted_cost(const Solution& s) {
    double total = 0.0;
    for (const RouteResult& r : s.routes)
        total += r.trip_share * ((r.turntable.solved() ? r.turntable.cost : 0.0) + (r.reverse.solved() ? r.reverse.cost : 0.0));
    return total;
}

struct Score {
    int problems = 0, conflicts = 0, unsolved = 0;
    double cost = 0.0;
};

Score score_of(const Solution& s) { return {crossing_problems(s), conflicts(s), unsolved(s), weighted_cost(s)}; }

// Where the user's waypoints of a section lie along it, to the step.
double along_section_m(const Path& path, Vec2 at) {
    double best_m = 0.0, best_d = INFINITY;
    const double length_m = path.length_m();
    // At most a few thousand steps, however long the section.
    const int steps = std::max(1, static_cast<int>(std::ceil(length_m / std::max(kWaypointStepM, length_m / 4000.0))));
    for (int k = 0; k <= steps; ++k) {
        const double along_m = length_m * k / steps;
        const double d = norm(path.pose_at(along_m).position() - at);
        if (d < best_d) best_d = d, best_m = along_m;
    }
    return best_m;
}

// The angles a crossing is raised to: just past the rule, half way to
// square, square.
std::vector<double> crossing_angles_deg(const Scene& scene) {
    const double rule_deg = scene.solver.min_crossing_angle_deg;
    return {std::min(kSquareDeg, rule_deg + 2.0), 0.5 * (rule_deg + kSquareDeg), kSquareDeg};
}

// The heading nearest `own_rad` that crosses `other_rad` at `angle_deg`.
double turned_to_cross(double own_rad, double other_rad, double angle_deg) {
    double best = own_rad, best_turn = INFINITY;
    const double off = angle_deg * kPi / 180.0;
    for (const double h : {other_rad + off, other_rad - off, other_rad + kPi + off, other_rad + kPi - off}) {
        const double turn = std::fabs(std::remainder(h - own_rad, kTwoPi));
        if (turn < best_turn) best_turn = turn, best = h;
    }
    return wrap_two_pi(best);
}

// The choices for one route at one place on its trip: another word for the
// piece there, a square crossing (when `square_to` is set: the other route's
// heading there), a sideways step (when `aside_m` is set, away from `away`),
// and a moved reverse point.
void choices_at(const Scene& scene, const Solution& solution, CrossingVariant variant, int route, TripPlace place,
                std::optional<double> square_to_rad, double aside_m, Vec2 away, std::vector<Choice>& out) {
    const RouteResult& r = solution.routes[route];
    const VariantResult& v = r.variant(variant);
    if (place.section < 0 || place.section >= static_cast<int>(v.sections.size())) return;
    const Section& s = v.sections[place.section];
    const double radius_m = s.path.turning_radius_m;
    const std::optional<WaypointList> list = waypoint_list_of_section(s.kind, variant == CrossingVariant::Reverse);
    if (list && s.gear == Gear::Forward) {
        const RouteSettings* settings = scene.route_settings(r.pair, r.dump);
        const std::vector<Pose> empty;
        const std::vector<Pose>& wps = settings ? waypoint_list(settings->waypoints, *list) : empty;
        int j = 0;
        for (const Pose& w : wps)
            if (along_section_m(s.path, w.position()) < place.along_m) ++j;
        const Pose from = j == 0 ? s.path.start : wps[j - 1];
        const Pose to = j == static_cast<int>(wps.size()) ? s.path.end_pose() : wps[j];
        const char* list_name = *list == WaypointList::Outbound        ? "outbound"
                                : *list == WaypointList::InboundTurntable ? "inbound with turntable"
                                                                          : "inbound reversing";
        const std::string where = std::string(list_name) + ": waypoint " + std::to_string(j + 1) + " added at ";
        Edit base;
        base.pair = r.pair;
        base.dump = r.dump;
        base.list = *list;
        base.position = j;
        for (const DubinsWord word : {DubinsWord::LSL, DubinsWord::LSR, DubinsWord::RSL, DubinsWord::RSR,
                                      DubinsWord::LRL, DubinsWord::RLR}) {
            const std::optional<DubinsSolution> d = dubins_word(from, to, radius_m, word);
            if (!d || !(d->length_m() > 0.0)) continue;
            const Path p = dubins_path(from, *d, radius_m);
            Edit e = base;
            e.pose = p.pose_at(0.5 * p.length_m());
            out.push_back(single(e, where + pose_words(e.pose) + ", to take " + word_name(word)));
        }
        const Pose here = s.path.pose_at(place.along_m);
        if (square_to_rad) {
            // Turned from its own heading, the nearer way, to cross the other
            // route's at each of the angles tried.
            for (const double angle_deg : crossing_angles_deg(scene)) {
                Edit e = base;
                e.pose = {here.x_m, here.y_m, turned_to_cross(here.heading_rad, *square_to_rad, angle_deg)};
                out.push_back(single(e, where + pose_words(e.pose) + ", to cross at " + number(angle_deg, 0) + " degrees"));
            }
        }
        if (aside_m > 0.0) {
            Vec2 side = perp(direction(here.heading_rad));
            if (dot(side, away - here.position()) > 0.0) side = -1.0 * side;
            Edit e = base;
            e.pose = {here.x_m + aside_m * side.x_m, here.y_m + aside_m * side.y_m, here.heading_rad};
            out.push_back(single(e, where + pose_words(e.pose) + ", " + number(aside_m, 1) + " m aside"));
        }
        // Where the planner's via-points round the barriers go: each moved
        // a truck's width to either side, held by a waypoint, so that the
        // section may pass the barrier the other way or more squarely.
        for (const PlannedVia& via : v.planning.via) {
            if (via.section != s.kind) continue;
            for (const double side_m : {scene.truck.body_width_m, -scene.truck.body_width_m}) {
                const Vec2 left = perp(direction(via.pose.heading_rad));
                Edit e = base;
                e.position = std::min(via.before_waypoint, static_cast<int>(wps.size()));
                e.pose = {via.pose.x_m + side_m * left.x_m, via.pose.y_m + side_m * left.y_m, via.pose.heading_rad};
                out.push_back(single(e, std::string(list_name) + ": waypoint " + std::to_string(e.position + 1) +
                                            " added at " + pose_words(e.pose) + ", the planner's via-point moved " +
                                            number(std::fabs(side_m), 1) + " m " + (side_m > 0.0 ? "left" : "right")));
            }
        }
    }
    // An automatic reverse point, moved and pinned.
    if (variant == CrossingVariant::Reverse && !v.reverse_point_pinned && s.kind != SectionKind::Outbound) {
        const DumpPoint* dump = nullptr;
        for (const DumpPoint& d : scene.dumps)
            if (d.name == r.dump) dump = &d;
        if (!dump) return;
        const Pose rp = v.reverse_point;
        const Vec2 origin = dump->pose.position(), axis = direction(dump->pose.heading_rad);
        const Vec2 rel = rp.position() - origin;
        const Vec2 mirrored = origin + 2.0 * dot(rel, axis) * axis - rel;
        const double mirrored_heading = wrap_two_pi(2.0 * dump->pose.heading_rad - rp.heading_rad);
        struct Move {
            Pose pose;
            const char* why;
        };
        const Move moves[] = {{{mirrored.x_m, mirrored.y_m, mirrored_heading}, "mirrored about the dump's line"},
                              {{origin.x_m + 0.75 * rel.x_m, origin.y_m + 0.75 * rel.y_m, rp.heading_rad}, "nearer the dump"},
                              {{origin.x_m + 1.5 * rel.x_m, origin.y_m + 1.5 * rel.y_m, rp.heading_rad}, "further out"}};
        for (const Move& m : moves) {
            Edit e;
            e.pair = r.pair;
            e.dump = r.dump;
            e.pin_reverse = true;
            e.pose = m.pose;
            out.push_back(single(e, std::string("reverse point pinned at ") + pose_words(m.pose) + ", " + m.why));
        }
    }
}

// The choices for one problem: at a crossing, for both routes; on a shared
// stretch, at its middle, for both.
std::vector<Choice> choices_for_crossing(const Scene& scene, const Solution& s, CrossingVariant variant,
                                         const RouteCrossing& x) {
    std::vector<Choice> out;
    const VariantResult& va = s.routes[x.route_a].variant(variant);
    const VariantResult& vb = s.routes[x.route_b].variant(variant);
    const TripPlace pa = va.place_at(x.along_a_m), pb = vb.place_at(x.along_b_m);
    const double ha = va.sections[pa.section].path.pose_at(pa.along_m).heading_rad;
    const double hb = vb.sections[pb.section].path.pose_at(pb.along_m).heading_rad;
    choices_at(scene, s, variant, x.route_a, pa, hb, 0.0, {}, out);
    choices_at(scene, s, variant, x.route_b, pb, ha, 0.0, {}, out);
    // Both turned, each by half: a waypoint on each at the crossing.
    std::vector<Choice> a_only, b_only;
    choices_at(scene, s, variant, x.route_a, pa, hb, 0.0, {}, a_only);
    choices_at(scene, s, variant, x.route_b, pb, ha, 0.0, {}, b_only);
    const auto crossing_edit = [](const std::vector<Choice>& from) -> std::optional<Edit> {
        for (const Choice& c : from)
            if (c.description.find(", to cross at ") != std::string::npos) return c.edits.front();
        return std::nullopt;
    };
    std::optional<Edit> ea = crossing_edit(a_only), eb = crossing_edit(b_only);
    if (ea && eb && !(ea->pair == eb->pair && ea->dump == eb->dump)) {
        for (const double angle_deg : crossing_angles_deg(scene)) {
            // Each turns away from the other by half of what the angle lacks.
            const double a_to = turned_to_cross(ha, hb, x.angle_deg + 0.5 * (angle_deg - x.angle_deg));
            Edit a = *ea, b = *eb;
            a.pose = {x.at.x_m, x.at.y_m, a_to};
            b.pose = {x.at.x_m, x.at.y_m, turned_to_cross(hb, a_to, angle_deg)};
            out.push_back({{a, b}, label(s.routes[x.route_a]) + " and " + label(s.routes[x.route_b]),
                           "waypoints added at the crossing, (" + number(x.at.x_m, 1) + ", " + number(x.at.y_m, 1) +
                               "), bearings " + number(bearing_deg_from_heading(a.pose.heading_rad), 1) + " and " +
                               number(bearing_deg_from_heading(b.pose.heading_rad), 1) + " degrees, to cross at " +
                               number(angle_deg, 0) + " degrees"});
        }
    }
    return out;
}

std::vector<Choice> choices_for_stretch(const Scene& scene, const Solution& s, CrossingVariant variant,
                                        const SharedStretch& st) {
    std::vector<Choice> out;
    const VariantResult& va = s.routes[st.route_a].variant(variant);
    const VariantResult& vb = s.routes[st.route_b].variant(variant);
    const double mid_m = 0.5 * (st.from_a_m + st.to_a_m);
    const TripPlace pa = va.place_at(mid_m);
    const Vec2 mid = va.sections[pa.section].path.pose_at(pa.along_m).position();
    // Route b's nearest point to the middle, on its section there.
    TripPlace pb{st.section_b, 0.0};
    if (pb.section >= 0 && pb.section < static_cast<int>(vb.sections.size()))
        pb.along_m = along_section_m(vb.sections[pb.section].path, mid);
    const Vec2 mid_b = pb.section >= 0 && pb.section < static_cast<int>(vb.sections.size())
                           ? vb.sections[pb.section].path.pose_at(pb.along_m).position()
                           : mid;
    const double aside_m = scene.truck.body_width_m - st.gap_m + scene.truck.clearance_m + 1.0;
    choices_at(scene, s, variant, st.route_a, pa, std::nullopt, aside_m, mid_b, out);
    choices_at(scene, s, variant, st.route_b, pb, std::nullopt, aside_m, mid, out);
    return out;
}

// The problems of a solution, flagged crossings then shared stretches, each
// variant in turn, with the choices for each.
struct Problem {
    CrossingVariant variant;
    std::string what;
    std::vector<Choice> choices;
};

std::string crossing_words(const Solution& s, CrossingVariant variant, const RouteCrossing& x) {
    return label(s.routes[x.route_a]) + " x " + label(s.routes[x.route_b]) + " at " + number(x.angle_deg, 1) +
           " degrees, (" + number(x.at.x_m, 1) + ", " + number(x.at.y_m, 1) + "), " + crossing_variant_words(variant);
}

std::string stretch_words(const Solution& s, CrossingVariant variant, const SharedStretch& st) {
    return label(s.routes[st.route_a]) + " and " + label(s.routes[st.route_b]) + ": " +
           (st.side_by_side ? "side by side" : "one path") + " for " + number(st.length_m(), 1) + " m, " +
           crossing_variant_words(variant);
}

std::vector<Problem> problems_of(const Scene& scene, const Solution& s) {
    std::vector<Problem> out;
    for (const CrossingVariant variant : {CrossingVariant::Turntable, CrossingVariant::Reverse}) {
        const RouteCrossings& c = s.crossings(variant);
        for (const RouteCrossing& x : c.crossings)
            if (x.flagged) out.push_back({variant, crossing_words(s, variant, x), choices_for_crossing(scene, s, variant, x)});
        for (const SharedStretch& st : c.shared)
            out.push_back({variant, stretch_words(s, variant, st), choices_for_stretch(scene, s, variant, st)});
    }
    return out;
}

}  // namespace

int crossing_problems(const Solution& solution) {
    int n = 0;
    for (const RouteCrossings* c : {&solution.turntable_crossings, &solution.reverse_crossings})
        n += c->flagged + static_cast<int>(c->shared.size());
    return n;
}

ReductionCost reduction_cost(const Scene& scene, const Solution& before, const Solution& after, CrossingVariant variant) {
    ReductionCost out;
    double share_sum = 0.0, dt = 0.0, dc = 0.0;
    for (std::size_t i = 0; i < before.routes.size() && i < after.routes.size(); ++i) {
        const VariantResult& b = before.routes[i].variant(variant);
        const VariantResult& a = after.routes[i].variant(variant);
        const double share = before.routes[i].trip_share;
        share_sum += share;
        if (!a.solved() || !b.solved()) continue;
        dt += share * (a.time_s - b.time_s);
        dc += share * (a.cost - b.cost);
    }
    if (!(share_sum > 0.0)) return out;
    out.time_s_per_trip = dt / share_sum;
    out.cost_per_trip = dc / share_sum;
    const double trips = trips_per_year(scene.operations);
    out.time_h_per_year = out.time_s_per_trip * trips / 3600.0;
    out.cost_per_year = out.cost_per_trip * trips;
    return out;
}

CrossingReduction reduce_crossings(const Scene& scene) {
    CrossingReduction out;
    out.scene = scene;
    SolveCache cache;
    out.before = cache.solve(scene);
    Solution current = out.before;
    Score now = score_of(current);
    std::vector<Problem> problems = problems_of(out.scene, current);
    bool budget_spent = false;
    for (int round = 0; round < kMaxRounds && now.problems > 0; ++round) {
        std::optional<Choice> best;
        Score best_score;
        Solution best_solution;
        for (std::size_t p = 0; p < problems.size() && p < kProblemsPerRound; ++p) {
            for (const Choice& choice : problems[p].choices) {
                if (out.candidates_tried >= kMaxTries) {
                    budget_spent = true;
                    break;
                }
                ++out.candidates_tried;
                Scene trial = out.scene;
                apply(trial, choice);
                const Solution& solved = cache.solve(trial);
                const Score s = score_of(solved);
                if (s.unsolved > now.unsolved || s.conflicts > now.conflicts || s.problems >= now.problems) continue;
                if (best && (s.problems > best_score.problems ||
                             (s.problems == best_score.problems && s.cost >= best_score.cost)))
                    continue;
                best = choice;
                best_score = s;
                best_solution = solved;
            }
        }
        if (!best) break;
        apply(out.scene, *best);
        out.changes.push_back({best->route, best->description, now.problems, best_score.problems});
        current = std::move(best_solution);
        now = best_score;
        problems = problems_of(out.scene, current);
    }
    out.after = current;
    out.turntable = reduction_cost(scene, out.before, out.after, CrossingVariant::Turntable);
    out.reverse = reduction_cost(scene, out.before, out.after, CrossingVariant::Reverse);
    for (std::size_t p = 0; p < problems.size(); ++p) {
        CrossingLeft left;
        left.variant = problems[p].variant;
        left.what = problems[p].what;
        if (budget_spent || p >= kProblemsPerRound) {
            left.reason = "not tried: the search stopped at its budget (" + std::to_string(kMaxTries) +
                          " re-solves, " + std::to_string(kProblemsPerRound) + " problems a round)";
        } else if (problems[p].choices.empty()) {
            left.reason = "nothing there may move: both routes are fixed at it (a reverse leg, a pinned reverse "
                          "point, or no section that takes waypoints)";
        } else {
            left.reason = "none of the " + std::to_string(problems[p].choices.size()) +
                          " choices for it (other words, a steeper crossing, a step aside, a moved via-point or reverse point) "
                          "leaves fewer flagged crossings and shared stretches without a route losing its path or "
                          "a new conflict with a barrier";
        }
        out.left.push_back(left);
    }
    return out;
}

}  // namespace haulpath
