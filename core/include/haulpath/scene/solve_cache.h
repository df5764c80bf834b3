#pragma once
// solve(scene) for an editor: keeps each route's result with the inputs it was
// solved from, and re-solves only the routes whose inputs changed, so a drag
// re-solves one pair's or one dump's routes, not the whole site.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "haulpath/scene/crossings.h"
#include "haulpath/scene/deadline.h"
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

// Up to this many routes with nothing to show yet, a call with a deadline
// solves them all: a new pair's or dump's routes are solved on the frame
// that made them, so the canvas never shows a route missing.
constexpr std::size_t kRoutesSolvedWhole = 200;

class SolveCache {
public:
    // The same solution as solve(scene), re-solving only what changed since the
    // last call.
    //
    // With a deadline (scene/deadline.h), the work is spread over calls:
    // - A route whose inputs changed (a dragged dump's, or every route after a
    //   change they all depend on) keeps its last result in the solution
    //   until it is solved again: each call solves such routes, longest
    //   behind first, until the deadline (at least a route a thread), and
    //   routes_behind() says how many are left. Until none is, the crossings
    //   are not looked for again: the lists stand as they were, with the
    //   routes solved since marked (RouteCrossings::routes_moved) and pairs
    //   pending, so that a drag on a large site costs a frame only the
    //   routes it has time for.
    // - A route with no result yet is solved whatever the deadline, up to
    //   kRoutesSolvedWhole of them; beyond, those not started by the
    //   deadline are left for the next call, and until every route is
    //   solved the solution has none (routes_pending() says how many are
    //   left).
    // - Then the crossings not found by the deadline are left pending
    //   (RouteCrossings::pairs_pending).
    // Call again, with the same scene or an edited one, to go on; a call with
    // no deadline finishes.
    const Solution& solve(const Scene& scene, const Deadline* deadline = nullptr);

    // Routes the last call left unsolved, of how many the scene has.
    std::size_t routes_pending() const { return routes_pending_; }
    std::size_t routes_total() const { return routes_total_; }
    // Routes the solution shows with the result of inputs they no longer have.
    std::size_t routes_behind() const { return routes_behind_; }
    // Whether the solution's route `route` is one of them.
    bool behind(std::size_t route) const { return route < behind_.size() && behind_[route]; }
    // Pairs of routes whose crossings the last call left to find, in each
    // variant together.
    std::size_t crossing_pairs_pending() const {
        return turntable_crossings_.pairs_pending() + reverse_crossings_.pairs_pending();
    }
    // Whether the last solution is not yet the whole answer.
    bool pending() const { return routes_pending_ > 0 || routes_behind_ > 0 || crossing_pairs_pending() > 0; }

    // How many routes the last call solved afresh (the rest came from the cache).
    std::size_t last_solved_count() const { return last_solved_; }
    // How many pairs of routes the last call looked at for crossings afresh,
    // in each variant together.
    std::size_t last_crossing_pairs_count() const {
        return turntable_crossings_.last_pairs_looked_at() + reverse_crossings_.last_pairs_looked_at();
    }
    void clear();

private:
    // Everything a route's result depends on besides the scene-wide parameters.
    struct Entry {
        EntryExitPair pair;
        DumpPoint dump;
        std::optional<RouteSettings> settings;
        RouteResult result;
        std::uint64_t generation = 0;    // of the scene-wide inputs it was solved with
        std::uint64_t behind_since = 0;  // the call that first found its inputs changed; 0: current
    };
    // The scene-wide inputs of every route.
    struct Shared {
        TruckParams truck;
        TurntableParams turntable;
        CostRates costs;
        SolverSettings solver;
        std::vector<Barrier> barriers;
        std::optional<Polygon> boundary;
    };

    std::optional<Shared> shared_;
    std::map<std::pair<std::string, std::string>, Entry> entries_;  // by pair and dump name
    Solution solution_;
    std::vector<std::pair<std::string, std::string>> order_;  // solution_'s routes, by pair and dump name
    std::uint64_t calls_ = 0;
    std::uint64_t generation_ = 0;  // counts changes of the scene-wide inputs
    std::size_t last_solved_ = 0;
    std::size_t routes_pending_ = 0;
    std::size_t routes_behind_ = 0;
    std::size_t routes_total_ = 0;
    // By route in solution_'s order: changed since the crossings were last
    // looked for.
    std::vector<char> crossings_behind_;
    std::vector<char> behind_;  // by route in solution_'s order
    CrossingMemo turntable_crossings_, reverse_crossings_;
};

}  // namespace haulpath
