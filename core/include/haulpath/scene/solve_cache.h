#pragma once
// solve(scene) for an editor: keeps each route's result with the inputs it was
// solved from, and re-solves only the routes whose inputs changed, so a drag
// re-solves one pair's or one dump's routes, not the whole site.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "haulpath/scene/crossings.h"
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

class SolveCache {
public:
    // The same solution as solve(scene), re-solving only what changed since the
    // last call.
    const Solution& solve(const Scene& scene);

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
    std::size_t last_solved_ = 0;
    CrossingMemo turntable_crossings_, reverse_crossings_;
};

}  // namespace haulpath
