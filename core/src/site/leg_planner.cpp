#include "haulpath/site/leg_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "haulpath/site/cornered.h"
#include "haulpath/site/gap_passes.h"
#include "haulpath/site/via_corners.h"
#include "haulpath/site/walled_apart.h"

namespace haulpath {
namespace {

constexpr DubinsWord kAllWords[] = {DubinsWord::LSL, DubinsWord::LSR, DubinsWord::RSL,
                                    DubinsWord::RSR, DubinsWord::LRL, DubinsWord::RLR};

int word_count(WordSet words) { return words == WordSet::All ? 6 : 4; }

// Via poses stand off a corner by the body's half width and the margin (the
// inner side of the body at its rear axle is the part nearest a corner the
// path turns round), plus a little, and further out by what the body's front
// swings wide on an arc, for corners the path passes on the outside of a turn.
constexpr double kStandOffSlackM = 0.1;
constexpr double kMinStandOffStepM = 1.0;
// A body whose front swings out less than this beyond its half width needs
// no second stand-off.
constexpr double kMinSwingM = 0.5;
// Directions off a corner: one per this much of its turn.
constexpr double kCornerDirectionStepRad = 30.0 * kPi / 180.0;

// Refinement: steps of a via pose's position and heading, coarse to fine,
// each level repeated while it improves, at most this often.
constexpr double kMoveStepsM[] = {4.0, 2.0, 1.0, 0.5, 0.25, 0.1, 0.05};
constexpr double kTurnStepsDeg[] = {8.0, 4.0, 2.0, 1.0, 0.5, 0.25, 0.1};
constexpr int kPassesPerLevel = 4;
constexpr double kDropToleranceM = 1e-6;
// Checks a search spends before it asks whether the start and the goal are
// walled apart.
constexpr int kChecksBeforeWalledTest = 500;
// Manoeuvring room at the ends: traces this many turning radii long.
constexpr double kManoeuvreLengthsM[] = {0.5, 1.0, 1.5};

// One way along an edge: a Dubins word to one of the edge's target poses, or
// the goal's special path (target -1).
struct Candidate {
    double length_m = INFINITY;
    int target = 0;
    DubinsWord word = DubinsWord::LSL;
};

bool before(const Candidate& a, const Candidate& b) {
    if (a.length_m != b.length_m) return a.length_m < b.length_m;
    if (a.target != b.target) return a.target < b.target;
    return static_cast<int>(a.word) < static_cast<int>(b.word);
}

// An edge of the search's graph: which of its candidates (in order of
// length) is the first not yet found blocked, and whether it has been checked
// clear. Its weight, that candidate's length, is kept apart (the searches
// read nothing else). Its candidates are listed (in `candidates`, or in the
// planner's table for edges between via poses) once the shortest is blocked.
struct Edge {
    int next = 0;
    bool verified = false;
};

constexpr double kNotWorked = std::numeric_limits<double>::quiet_NaN();
// The weight table's first size, in nodes: a leg round a few barriers.
constexpr std::size_t kFirstStride = 64;

struct GoalEdge : Edge {
    double weight_m = kNotWorked;
    std::vector<Candidate> candidates;
};

class Planner {
public:
    Planner(const Pose& from, const LegGoal& goal, const PlanningSite& site, const PlanBudget& budget)
        : goal_(goal), site_(site), budget_(budget), r_(site.turning_radius_m), margin_m_(site.effective_margin_m()) {
        poses_.push_back(from);
        states_.push_back(kClear);
        weights_.assign(1, kNotWorked);
        stride_ = 1;
        included_.assign(site.obstacles->items().size(), false);
        standoffs_m_ = standoffs();
    }

    LegPlan run();

private:
    // The graph: node 0 is the start; the goal is reached by goal edges.
    std::vector<Pose> poses_;
    std::vector<double> weights_;  // u to v at u * stride_ + v
    std::map<std::pair<int, int>, Edge> edges_;  // the edges a search's path has used
    std::size_t stride_ = 0;
    std::map<std::pair<int, int>, std::vector<Candidate>> refuted_;
    std::vector<GoalEdge> goal_edges_;
    std::vector<bool> included_;
    std::vector<double> standoffs_m_;
    const LegGoal& goal_;
    const PlanningSite& site_;
    const PlanBudget& budget_;
    double r_;
    double margin_m_;
    int checks_ = 0;
    int searches_ = 0;
    long long steps_ = 0;

    std::vector<double> standoffs() const;
    bool out_of_checks() const { return checks_ >= budget_.max_checks || steps_ >= budget_.max_steps; }
    // Paths the search builds start where the body is already known clear (the
    // start, once checked, and every pose in the graph), so their first placing
    // is not tested again; `start_clear` false for the poses themselves.
    int conflict(const Path& path, bool start_clear = true) {
        ++checks_;
        return first_conflict(path, site_.body, *site_.obstacles, margin_m_, start_clear);
    }
    bool include(int obstacle);
    void add_manoeuvre_nodes();
    Path still_path(const Pose& pose) const {
        Path path;
        path.start = pose;
        path.turning_radius_m = r_;
        return path;
    }
    // Whether the body at a pose keeps clear: known for the start and for the
    // ends of traces checked clear; else checked the first time an edge into
    // the pose is (most poses of the graph are never reached).
    enum NodeState : signed char { kBlocked = -1, kUnknown = 0, kClear = 1 };
    std::vector<NodeState> states_;
    void add_node(const Pose& pose, NodeState state);
    void fit_weights();
    std::vector<double> h_m_;
    // The bounds the last searches taught (adaptive A*, Koenig and Likhachev
    // 2005): a node a search settled at g from the start is at least the
    // goal's distance less g from the goal, while weights only grow. New
    // nodes may make a way shorter, so they set the bounds back.
    std::vector<double> learned_m_;
    const std::vector<double>& heuristic();
    bool node_clear(int v) {
        NodeState& state = states_[static_cast<std::size_t>(v)];
        if (state == kUnknown) state = conflict(still_path(poses_[static_cast<std::size_t>(v)]), false) == kNoObstacle ? kClear : kBlocked;
        return state == kClear;
    }

    std::vector<Candidate> dubins_candidates(const Pose& from, const Pose& to, int target) const;
    std::vector<Candidate> goal_candidates(const Pose& from) const;
    Path candidate_path(const Pose& from, const Pose& to, const Candidate& c) const;
    Path goal_path(const Pose& from, const Candidate& c) const;

    // The edge from u to v, or to the goal when v is -1, and the path of its
    // current candidate.
    Edge& edge(int u, int v) {
        if (v < 0) return goal_edges_[static_cast<std::size_t>(u)];
        return edges_[{u, v}];
    }
    double& weight_of(int u, int v) {
        if (v < 0) return goal_edges_[static_cast<std::size_t>(u)].weight_m;
        return weights_[static_cast<std::size_t>(u) * stride_ + static_cast<std::size_t>(v)];
    }
    const Candidate& current(int u, int v, const Edge& e) const {
        if (v < 0) return goal_edges_[static_cast<std::size_t>(u)].candidates[static_cast<std::size_t>(e.next)];
        return refuted_.at({u, v})[static_cast<std::size_t>(e.next)];
    }
    Path edge_path(int u, int v, const Edge& e) const;
    double goal_weight(int u);
    void refute(Edge& edge, int u, int v);
    bool search(std::vector<int>& nodes);

    // The shortest clear path between two poses (or to the goal when `to` is
    // null), trying candidates in order while shorter than `below_m`.
    bool clear_leg(const Pose& from, const Pose* to, double below_m, Path& out);
    double free_length_m(const Pose& from, const Pose* to) const;
    void refine(std::vector<Pose>& via, std::vector<Path>& legs);
};

std::vector<double> Planner::standoffs() const {
    const BodyShape& b = site_.body;
    const double near_m = b.half_width_m + margin_m_ + kStandOffSlackM;
    const double swing_m = std::hypot(r_ + b.half_width_m, b.front_m) - r_;
    if (swing_m < b.half_width_m + kMinSwingM) return {near_m};
    return {near_m, std::max(near_m + kMinStandOffStepM, swing_m + margin_m_ + kStandOffSlackM)};
}

void Planner::add_node(const Pose& pose, NodeState state) {
    poses_.push_back(pose);
    states_.push_back(state);
}

// The weights laid out again when the nodes added since the last search
// (poses come in batches, an obstacle's corners at a time) outgrow the
// table, which then doubles: a table laid out anew for every batch is fresh
// memory to fault in, batch after batch.
void Planner::fit_weights() {
    const std::size_t n = poses_.size();
    if (n <= stride_) return;
    std::size_t stride = std::max<std::size_t>(stride_, kFirstStride);
    while (stride < n) stride *= 2;
    std::vector<double> weights(stride * stride, kNotWorked);
    for (std::size_t u = 0; u < stride_; ++u)
        std::copy_n(weights_.begin() + static_cast<std::ptrdiff_t>(u * stride_), stride_,
                    weights.begin() + static_cast<std::ptrdiff_t>(u * stride));
    weights_ = std::move(weights);
    stride_ = stride;
}

bool Planner::include(int obstacle) {
    const std::vector<Obstacles::Item>& items = site_.obstacles->items();
    bool added = false;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (included_[i] || items[i].barrier != obstacle) continue;
        included_[i] = true;
        for (const ViaCorner& corner : via_corners(items[i])) {
            const int directions = std::max(1, static_cast<int>(std::ceil(std::fabs(corner.turn_rad) / kCornerDirectionStepRad)));
            const double from_rad = std::atan2(corner.normal_before.y_m, corner.normal_before.x_m);
            for (int d = 0; d < directions; ++d) {
                const double angle_rad = from_rad + corner.turn_rad * (d + 0.5) / directions;
                const Vec2 away = direction(angle_rad);
                for (double standoff_m : standoffs_m_) {
                    if (static_cast<int>(poses_.size()) > budget_.max_nodes) return added;
                    const Vec2 at = corner.vertex + standoff_m * away;
                    for (double side : {1.0, -1.0}) {
                        const Pose pose{at.x_m, at.y_m, wrap_two_pi(angle_rad + side * kHalfPi)};
                        add_node(pose, kUnknown);
                        added = true;
                    }
                }
            }
        }
        // Through each narrow gap to an item already in (or not yet): a pose
        // at its middle and one a body's length before and after it, each
        // way, so that an edge between them is the straight through.
        const double needed_m = 2.0 * (site_.body.half_width_m + margin_m_);
        const double lead_m = site_.body.front_m + site_.body.rear_m + margin_m_;
        const std::vector<GapPass> own =
            site_.gap_memo ? std::vector<GapPass>{} : gap_passes(*site_.obstacles, i, needed_m, needed_m + r_);
        const std::vector<GapPass>& passes =
            site_.gap_memo ? site_.gap_memo->passes(*site_.obstacles, i, needed_m, needed_m + r_) : own;
        for (const GapPass& pass : passes) {
            if (included_[pass.other]) continue;
            for (double way : {1.0, -1.0}) {
                const Vec2 through = way * pass.through;
                const double heading_rad = std::atan2(through.y_m, through.x_m);
                for (double at_m : {-lead_m, 0.0, lead_m}) {
                    if (static_cast<int>(poses_.size()) > budget_.max_nodes) return added;
                    const Vec2 at = pass.middle + at_m * through;
                    add_node({at.x_m, at.y_m, wrap_two_pi(heading_rad)}, kUnknown);
                    added = true;
                }
            }
        }
    }
    return added;
}

// Room to manoeuvre where the leg starts and ends: the poses a truck reaches
// driving on from the start, and those it comes from into each goal pose,
// straight or on a full turn either way. A start or goal hemmed in by
// barriers is often left only along them.
void Planner::add_manoeuvre_nodes() {
    const auto add_traces = [&](const Pose from, Gear gear) {
        for (double length_m : kManoeuvreLengthsM)
            for (Steer steer : {Steer::Left, Steer::Straight, Steer::Right}) {
                if (out_of_checks() || static_cast<int>(poses_.size()) > budget_.max_nodes) return;
                Path trace = still_path(from);
                trace.push(steer, gear, length_m * r_);
                // Only poses reached clear: the trace itself is a way there.
                if (conflict(trace) != kNoObstacle) continue;
                add_node(trace.end_pose(), kClear);
            }
    };
    add_traces(poses_[0], Gear::Forward);
    if (goal_.poses.size() == 1) add_traces(goal_.poses.front(), Gear::Reverse);
}

std::vector<Candidate> Planner::dubins_candidates(const Pose& from, const Pose& to, int target) const {
    std::vector<Candidate> out;
    for (int w = 0; w < word_count(site_.words); ++w) {
        const std::optional<DubinsSolution> s = dubins_word(from, to, r_, kAllWords[w]);
        if (s && std::isfinite(s->length_m())) out.push_back({s->length_m(), target, kAllWords[w]});
    }
    return out;
}

std::vector<Candidate> Planner::goal_candidates(const Pose& from) const {
    std::vector<Candidate> out;
    if (goal_.special) {
        const double length_m = goal_.special(from).length_m();
        if (std::isfinite(length_m)) out.push_back({length_m, -1, DubinsWord::LSL});
    }
    for (std::size_t i = 0; i < goal_.poses.size(); ++i) {
        const std::vector<Candidate> to_pose = dubins_candidates(from, goal_.poses[i], static_cast<int>(i));
        out.insert(out.end(), to_pose.begin(), to_pose.end());
    }
    std::sort(out.begin(), out.end(), before);
    return out;
}

Path Planner::candidate_path(const Pose& from, const Pose& to, const Candidate& c) const {
    const std::optional<DubinsSolution> s = dubins_word(from, to, r_, c.word);
    return dubins_path(from, *s, r_);
}

Path Planner::goal_path(const Pose& from, const Candidate& c) const {
    if (c.target < 0) return goal_.special(from);
    return candidate_path(from, goal_.poses[static_cast<std::size_t>(c.target)], c);
}

Path Planner::edge_path(int u, int v, const Edge& e) const {
    const Pose& from = poses_[static_cast<std::size_t>(u)];
    if (v < 0) return goal_path(from, current(u, v, e));
    const Pose& to = poses_[static_cast<std::size_t>(v)];
    if (e.next == 0) return dubins_shortest_path(from, to, r_, site_.words);
    return candidate_path(from, to, current(u, v, e));
}

double Planner::goal_weight(int u) {
    GoalEdge& e = goal_edges_[static_cast<std::size_t>(u)];
    if (std::isnan(e.weight_m)) {
        e.candidates = goal_candidates(poses_[static_cast<std::size_t>(u)]);
        e.weight_m = e.candidates.empty() ? INFINITY : e.candidates.front().length_m;
    }
    return e.weight_m;
}

// The edge's current candidate is blocked: the next one in order of length.
void Planner::refute(Edge& edge, int u, int v) {
    const std::vector<Candidate>* candidates = nullptr;
    if (v < 0) {
        candidates = &goal_edges_[static_cast<std::size_t>(u)].candidates;
    } else {
        auto [it, added] = refuted_.try_emplace({u, v});
        if (added) {
            it->second = dubins_candidates(poses_[static_cast<std::size_t>(u)], poses_[static_cast<std::size_t>(v)], 0);
            std::sort(it->second.begin(), it->second.end(), before);
        }
        candidates = &it->second;
    }
    ++edge.next;
    edge.verified = false;
    weight_of(u, v) = edge.next < static_cast<int>(candidates->size())
                          ? (*candidates)[static_cast<std::size_t>(edge.next)].length_m
                          : INFINITY;
}

// A lower bound on the length from each node to the goal, for the search.
// With every Dubins word, the shortest Dubins path to a goal pose is the
// shortest of all bounded-curvature paths there (Dubins 1957), so it bounds
// any path the search can build, round barriers or not, and obeys the
// triangle inequality the search needs. Else, and for a goal with its own
// rule, the straight line.
const std::vector<double>& Planner::heuristic() {
    const bool dubins = site_.words == WordSet::All && !goal_.special && !goal_.poses.empty();
    const Vec2 goal_at = goal_.poses.empty() ? poses_[0].position() : goal_.poses.front().position();
    for (std::size_t v = h_m_.size(); v < poses_.size(); ++v) {
        double bound_m = norm(goal_at - poses_[v].position());
        if (dubins) {
            double shortest_m = INFINITY;
            for (const Pose& pose : goal_.poses)
                shortest_m = std::min(shortest_m, dubins_shortest_length_m(poses_[v], pose, r_, site_.words));
            bound_m = std::max(bound_m, shortest_m);
        }
        h_m_.push_back(bound_m);
    }
    if (learned_m_.size() != h_m_.size()) learned_m_ = h_m_;
    return learned_m_;
}

// A* over the graph with the current weights, from node 0 to the goal
// (-1 in `nodes`). The graph is complete, so the open set is a plain array
// scanned for its least entry (ties to the lower node): N^2 steps with no
// heap. False when the goal is cut off.
bool Planner::search(std::vector<int>& nodes) {
    fit_weights();
    const std::size_t n = poses_.size();
    goal_edges_.resize(n);
    heuristic();
    const std::vector<double>& h = learned_m_;
    std::vector<double> g(n, INFINITY);
    std::vector<int> parent(n, -1);
    std::vector<char> settled(n, 0);
    double best_goal_m = INFINITY;
    int goal_parent = -1;
    g[0] = 0.0;
    for (;;) {
        int u = -1;
        double f_u = INFINITY;
        for (std::size_t v = 0; v < n; ++v)
            if (!settled[v] && g[v] + h[v] < f_u) {
                f_u = g[v] + h[v];
                u = static_cast<int>(v);
            }
        steps_ += static_cast<long long>(n);
        if (u < 0 || f_u >= best_goal_m || steps_ >= budget_.max_steps) break;
        settled[static_cast<std::size_t>(u)] = 1;
        const double gu = g[static_cast<std::size_t>(u)];
        const double to_goal_m = gu + goal_weight(u);
        if (to_goal_m < best_goal_m) {
            best_goal_m = to_goal_m;
            goal_parent = u;
        }
        steps_ += static_cast<long long>(n);
        double* row = &weights_[static_cast<std::size_t>(u) * stride_];
        const Pose& from = poses_[static_cast<std::size_t>(u)];
        for (std::size_t v = 1; v < n; ++v) {
            if (settled[v] || states_[v] == kBlocked) continue;
            if (std::isnan(row[v])) {
                // No path is shorter than the straight line: an edge that
                // could not improve v, or reach the goal sooner, is not
                // worked out.
                const double bound_m = gu + norm(poses_[v].position() - from.position());
                if (bound_m >= g[v] || bound_m + h[v] >= best_goal_m) continue;
                row[v] = dubins_shortest_length_m(from, poses_[v], r_, site_.words);
            }
            const double gv = gu + row[v];
            if (gv < g[v]) {
                g[v] = gv;
                parent[v] = u;
            }
        }
    }
    if (goal_parent < 0 || !std::isfinite(best_goal_m)) return false;
    // Only a search that ran to its end knows every settled node's distance.
    if (steps_ < budget_.max_steps)
        for (std::size_t v = 0; v < n; ++v)
            if (settled[v]) learned_m_[v] = std::max(learned_m_[v], best_goal_m - g[v]);
    nodes.clear();
    nodes.push_back(-1);
    for (int u = goal_parent; u >= 0; u = parent[static_cast<std::size_t>(u)]) nodes.push_back(u);
    std::reverse(nodes.begin(), nodes.end());
    return true;
}

bool Planner::clear_leg(const Pose& from, const Pose* to, double below_m, Path& out) {
    std::vector<Candidate> candidates = to ? dubins_candidates(from, *to, 0) : goal_candidates(from);
    std::sort(candidates.begin(), candidates.end(), before);
    for (const Candidate& c : candidates) {
        if (c.length_m >= below_m || out_of_checks()) return false;
        Path path = to ? candidate_path(from, *to, c) : goal_path(from, c);
        if (conflict(path) == kNoObstacle) {
            out = std::move(path);
            return true;
        }
    }
    return false;
}

double Planner::free_length_m(const Pose& from, const Pose* to) const {
    if (to) return dubins_shortest_length_m(from, *to, r_, site_.words);
    const std::vector<Candidate> candidates = goal_candidates(from);
    return candidates.empty() ? INFINITY : candidates.front().length_m;
}

// Coordinate descent on the via poses: drop a via pose when its neighbours
// join clear without it, else move it across and along its heading and turn
// it, keeping a change only when the two legs it joins stay clear and get
// shorter.
void Planner::refine(std::vector<Pose>& via, std::vector<Path>& legs) {
    const auto leg_to = [&](std::size_t i) -> const Pose* { return i < via.size() ? &via[i] : nullptr; };
    const auto leg_from = [&](std::size_t i) -> const Pose& { return i == 0 ? poses_[0] : via[i - 1]; };
    for (std::size_t i = 0; i < via.size();) {
        Path joined;
        // As short is enough: a via pose on the way adds nothing.
        const double now_m = legs[i].length_m() + legs[i + 1].length_m() + kDropToleranceM;
        if (clear_leg(leg_from(i), leg_to(i + 1), now_m, joined)) {
            via.erase(via.begin() + static_cast<std::ptrdiff_t>(i));
            legs.erase(legs.begin() + static_cast<std::ptrdiff_t>(i));
            legs[i] = std::move(joined);
            i = i > 0 ? i - 1 : 0;
            continue;
        }
        ++i;
    }
    constexpr std::size_t levels = sizeof(kMoveStepsM) / sizeof(kMoveStepsM[0]);
    for (std::size_t level = 0; level < levels; ++level) {
        for (int pass = 0; pass < kPassesPerLevel; ++pass) {
            bool improved = false;
            for (std::size_t i = 0; i < via.size(); ++i) {
                const double step_m = kMoveStepsM[level], turn_rad = rad_from_deg(kTurnStepsDeg[level]);
                const Vec2 ahead = direction(via[i].heading_rad), across = perp(ahead);
                const Pose moves[] = {
                    {via[i].x_m + step_m * across.x_m, via[i].y_m + step_m * across.y_m, via[i].heading_rad},
                    {via[i].x_m - step_m * across.x_m, via[i].y_m - step_m * across.y_m, via[i].heading_rad},
                    {via[i].x_m + step_m * ahead.x_m, via[i].y_m + step_m * ahead.y_m, via[i].heading_rad},
                    {via[i].x_m - step_m * ahead.x_m, via[i].y_m - step_m * ahead.y_m, via[i].heading_rad},
                    {via[i].x_m, via[i].y_m, wrap_two_pi(via[i].heading_rad + turn_rad)},
                    {via[i].x_m, via[i].y_m, wrap_two_pi(via[i].heading_rad - turn_rad)},
                };
                for (const Pose& moved : moves) {
                    if (out_of_checks()) return;
                    const double now_m = legs[i].length_m() + legs[i + 1].length_m();
                    const double free_in_m = free_length_m(leg_from(i), &moved);
                    const double free_out_m = free_length_m(moved, leg_to(i + 1));
                    if (!(free_in_m + free_out_m < now_m)) continue;
                    Path in, out;
                    if (!clear_leg(leg_from(i), &moved, now_m - free_out_m, in)) continue;
                    if (!clear_leg(moved, leg_to(i + 1), now_m - in.length_m(), out)) continue;
                    via[i] = moved;
                    legs[i] = std::move(in);
                    legs[i + 1] = std::move(out);
                    improved = true;
                }
            }
            if (!improved) break;
        }
    }
}

LegPlan Planner::run() {
    LegPlan plan;
    plan.plain = plain_leg_path(poses_[0], goal_, site_);
    plan.path.start = poses_[0];
    plan.path.turning_radius_m = r_;
    const int plain_conflict = conflict(plan.plain, false);
    if (plain_conflict == kNoObstacle) {
        plan.status = PlanStatus::Direct;
        plan.path = plan.plain;
        plan.checks = checks_;
        return plan;
    }
    plan.obstacle = plain_conflict;
    const auto no_path = [&](NoPathCause cause, int obstacle, double within_m) {
        plan.cause = cause;
        plan.obstacle = obstacle;
        plan.within_m = within_m;
        plan.checks = checks_;
        return plan;
    };
    // Nowhere to go from a start whose body is already not clear, nor to a
    // goal whose body is not clear at any allowed heading.
    const int start_conflict = conflict(still_path(poses_[0]), false);
    if (start_conflict != kNoObstacle) return no_path(NoPathCause::StartNotClear, start_conflict, 0.0);
    int goal_conflict = kNoObstacle;
    for (const Pose& pose : goal_.poses) {
        goal_conflict = conflict(still_path(pose), false);
        if (goal_conflict == kNoObstacle) break;
    }
    if (goal_conflict != kNoObstacle) return no_path(NoPathCause::GoalNotClear, goal_conflict, 0.0);
    // The test follows the rear axle: the body holds a disc about it as wide
    // as the least of its half width, overhang and reach ahead, so where the
    // axle comes within that and the margin of an obstacle, the body comes
    // within the margin.
    const BodyShape& b = site_.body;
    const double axle_margin_m = margin_m_ + std::max(0.0, std::min({b.half_width_m, b.rear_m, b.front_m}));
    const Cornered out = cornered_at(poses_[0], false, *site_.obstacles, r_, axle_margin_m);
    if (out.cornered) return no_path(NoPathCause::StartCornered, out.obstacle, out.within_m);
    if (goal_.poses.size() == 1 && !goal_.special) {
        const Cornered in = cornered_at(goal_.poses.front(), true, *site_.obstacles, r_, axle_margin_m);
        if (in.cornered) return no_path(NoPathCause::GoalCornered, in.obstacle, in.within_m);
    }
    include(plain_conflict);
    bool manoeuvring = false;
    std::vector<int> nodes;
    bool found = false;
    // A search that has not found a path after this many checks asks
    // whether one can exist at all: the test is a few milliseconds, and a
    // start walled in would otherwise cost the whole budget.
    bool asked_walled = false;
    while (!out_of_checks()) {
        if (!asked_walled && checks_ >= kChecksBeforeWalledTest) {
            asked_walled = true;
            // Apart only from every place the leg may end (a turntable's
            // arrivals share one).
            std::vector<Vec2> ends{plan.plain.end_pose().position()};
            for (const Pose& pose : goal_.poses)
                if (std::none_of(ends.begin(), ends.end(), [&](Vec2 e) { return e == pose.position(); }))
                    ends.push_back(pose.position());
            const bool apart = std::all_of(ends.begin(), ends.end(), [&](Vec2 e) {
                return walled_apart(*site_.obstacles, site_.body, margin_m_, poses_[0].position(), e).walled ==
                       Walled::Apart;
            });
            if (apart) {
                plan.searches = searches_;
                plan.steps = steps_;
                plan.nodes = static_cast<int>(poses_.size()) - 1;
                return no_path(NoPathCause::WalledApart, plain_conflict, 0.0);
            }
        }
        ++searches_;
        if (!search(nodes)) {
            // Cut off among the corners alone: try again with room to
            // manoeuvre at the ends.
            if (manoeuvring) break;
            manoeuvring = true;
            add_manoeuvre_nodes();
            continue;
        }
        // Check every unverified edge of the best path so far. A blocked one
        // falls back to its next candidate at once, until one is clear or
        // none is left, and brings the corners of what blocked it in.
        bool all_clear = true;
        for (std::size_t k = 0; k + 1 < nodes.size() && !out_of_checks(); ++k) {
            const int u = nodes[k], v = nodes[k + 1];
            // Edges start where the body is known clear: from a pose not yet
            // reached clear, the rest wait for the next search.
            if (states_[static_cast<std::size_t>(u)] != kClear) break;
            if (v >= 0 && !node_clear(v)) {
                all_clear = false;
                break;
            }
            while (!out_of_checks()) {
                Edge& e = edge(u, v);
                if (e.verified || !std::isfinite(weight_of(u, v))) break;
                const int blocked = conflict(edge_path(u, v, e));
                if (blocked == kNoObstacle) {
                    e.verified = true;
                    break;
                }
                all_clear = false;
                refute(e, u, v);
                include(blocked);
            }
        }
        if (all_clear && !out_of_checks()) {
            found = true;
            break;
        }
    }
    if (!found) {
        plan.cause = out_of_checks() ? NoPathCause::BudgetSpent : NoPathCause::SearchExhausted;
        plan.checks = checks_;
        plan.searches = searches_;
        plan.steps = steps_;
        plan.nodes = static_cast<int>(poses_.size()) - 1;
        return plan;
    }
    // The search's path, as via poses and the clear legs between them.
    std::vector<Pose> via;
    std::vector<Path> legs;
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
        const int u = nodes[k], v = nodes[k + 1];
        legs.push_back(edge_path(u, v, edge(u, v)));
        if (v >= 0) via.push_back(poses_[static_cast<std::size_t>(v)]);
    }
    refine(via, legs);
    plan.status = PlanStatus::Planned;
    // Legs meet with the same pose, so two arcs of one hand in a row lie on
    // one circle and two straights on one line: each pair is one segment.
    for (const Path& leg : legs)
        for (const Segment& seg : leg.segments) {
            if (seg.length_m <= kLengthEpsM) continue;
            std::vector<Segment>& segments = plan.path.segments;
            if (!segments.empty() && segments.back().steer == seg.steer && segments.back().gear == seg.gear)
                segments.back().length_m += seg.length_m;
            else
                segments.push_back(seg);
        }
    plan.via = via;
    plan.checks = checks_;
    plan.searches = searches_;
    plan.steps = steps_;
    plan.nodes = static_cast<int>(poses_.size()) - 1;
    return plan;
}

}  // namespace

Path plain_leg_path(const Pose& from, const LegGoal& goal, const PlanningSite& site) {
    if (goal.special) return goal.special(from);
    return dubins_shortest_path(from, goal.poses.front(), site.turning_radius_m, site.words);
}

LegPlan plan_leg(const Pose& from, const LegGoal& goal, const PlanningSite& site, const PlanBudget& budget) {
    if (!site.obstacles || site.obstacles->empty()) {
        LegPlan plan;
        plan.status = PlanStatus::Direct;
        plan.plain = plain_leg_path(from, goal, site);
        plan.path = plan.plain;
        return plan;
    }
    return Planner(from, goal, site, budget).run();
}

}  // namespace haulpath
