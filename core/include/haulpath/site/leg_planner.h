#pragma once
// Paths that plan themselves round the site's barriers (the paper's planned
// enhancement: paths "that lie within the region outside the barriers"): from
// a pose to a goal, the shortest clear path the search finds among Dubins
// paths joined at via poses just outside the obstacles' corners. A lazy
// shortest-path search over those poses checks only the edges its best path
// so far uses; coordinate descent then moves and turns the via poses that path
// kept. The general shortest bounded-curvature path among polygons is NP-hard:
// this is the best found among the paths considered, and every path returned
// has passed the exact clearance check (first_conflict). Budgets are counted
// in clearance checks and search steps, never in time, so the same input
// gives the same answer on any machine.
#include <functional>
#include <vector>

#include "haulpath/curves/dubins.h"
#include "haulpath/site/body.h"
#include "haulpath/site/clearance.h"

namespace haulpath {

class GapPassMemo;     // site/gap_passes.h
class ReverseArcMemo;  // site/reverse_arc_memo.h

// The least clearance a planned path keeps, even with a margin of 0: a path
// that touches a barrier is never clear.
constexpr double kMinPlannedClearanceM = 1e-3;

struct PlanningSite {
    const Obstacles* obstacles = nullptr;
    BodyShape body;
    double margin_m = 0.0;
    double turning_radius_m = 0.0;
    WordSet words = WordSet::All;
    // Where kept, the gaps between `obstacles` the planner passes through,
    // shared by the legs planned round them.
    GapPassMemo* gap_memo = nullptr;
    // Where kept, the reverse manoeuvres checked at the dumps, shared by the
    // routes of a solve.
    ReverseArcMemo* reverse_arcs = nullptr;

    double effective_margin_m() const { return margin_m > kMinPlannedClearanceM ? margin_m : kMinPlannedClearanceM; }
};

// The work a leg may spend: far beyond what a leg that has a clear path
// needs, so that a search stops short of trying every path it can build only
// on a site its graph cannot hold (the message then says so, with the count).
struct PlanBudget {
    int max_checks = 15000;  // exact clearance checks, search and refinement together
    int max_nodes = 800;     // via poses in the search's graph
    // Steps of the shortest-path searches over the graph (a node scanned for
    // the least, or an edge relaxed), over every search of the leg: a search
    // that keeps finding blocked paths costs the graph's square each time.
    long long max_steps = 20'000'000;
};

// How a leg may end: at any of `poses` by a Dubins path, or along `special`
// (the turntable's entry rule) when given. The plain path is `special`'s when
// there is one, else the shortest Dubins path to the first pose.
struct LegGoal {
    std::vector<Pose> poses;
    std::function<Path(const Pose& from)> special;
    // Every number `special` depends on besides the poses and the site: what
    // a memo of plans (plan_memo.h) tells two rules apart by.
    std::vector<double> special_key;
};

enum class PlanStatus { Direct, Planned, NoPath };

// Why a leg has no clear path.
enum class NoPathCause {
    None,
    StartNotClear,    // the body where the leg starts is already too near `obstacle`
    GoalNotClear,     // and where it ends, at every allowed heading
    StartCornered,    // every way out of the start runs within the margin of `obstacle` (cornered.h)
    GoalCornered,     // every way into the goal does
    WalledApart,      // the outlines wall the start and the goal apart (walled_apart.h)
    SearchExhausted,  // every path the search can build was tried
    BudgetSpent,      // the search's budget ran out first
};

struct LegPlan {
    PlanStatus status = PlanStatus::NoPath;
    Path path;              // clear; when NoPath, empty at the start pose
    Path plain;             // the path with no barriers, for comparison
    std::vector<Pose> via;  // the planner's via poses along `path`, in order
    int checks = 0;         // clearance checks spent
    int searches = 0;       // shortest-path searches over the graph
    long long steps = 0;    // their steps
    int nodes = 0;          // via poses the graph grew to
    NoPathCause cause = NoPathCause::None;
    int obstacle = kNoObstacle;  // NoPath: what blocks (for the search's causes, what the plain path runs into)
    double within_m = 0.0;       // the cornered causes: how far from the pose
};

Path plain_leg_path(const Pose& from, const LegGoal& goal, const PlanningSite& site);

LegPlan plan_leg(const Pose& from, const LegGoal& goal, const PlanningSite& site, const PlanBudget& budget = {});

}  // namespace haulpath
