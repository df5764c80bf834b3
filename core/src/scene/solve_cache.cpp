#include "haulpath/scene/solve_cache.h"

#include "haulpath/scene/route.h"
#include "haulpath/scene/solve.h"

namespace haulpath {

namespace {

bool same_settings(const std::optional<RouteSettings>& cached, const RouteSettings* now) {
    if (!cached || !now) return !cached && !now;
    return *cached == *now;
}

}  // namespace

void SolveCache::clear() {
    shared_.reset();
    entries_.clear();
    solution_ = Solution{};
    last_solved_ = 0;
}

const Solution& SolveCache::solve(const Scene& scene) {
    const bool shared_same = shared_ && shared_->truck == scene.truck && shared_->turntable == scene.turntable &&
                             shared_->costs == scene.costs && shared_->solver == scene.solver &&
                             shared_->barriers == scene.barriers && shared_->boundary == scene.site.boundary;
    if (!shared_same) {
        entries_.clear();
        shared_ = Shared{scene.truck, scene.turntable, scene.costs, scene.solver, scene.barriers, scene.site.boundary};
    }

    std::map<std::pair<std::string, std::string>, Entry> kept;
    solution_.routes.clear();
    solution_.routes.reserve(scene.pairs.size() * scene.dumps.size());
    last_solved_ = 0;
    for (const EntryExitPair& pair : scene.pairs) {
        for (const DumpPoint& dump : scene.dumps) {
            const RouteSettings* settings = scene.route_settings(pair.name, dump.name);
            auto key = std::make_pair(pair.name, dump.name);
            auto found = entries_.find(key);
            // A name that appears twice (a file allows none, an edit in progress
            // may) gives two routes with one key: the second is solved afresh.
            const bool reuse = found != entries_.end() && kept.count(key) == 0 && found->second.pair == pair &&
                               found->second.dump == dump && same_settings(found->second.settings, settings);
            Entry entry;
            if (reuse) {
                entry = std::move(found->second);
            } else {
                entry.pair = pair;
                entry.dump = dump;
                if (settings) entry.settings = *settings;
                entry.result = solve_route(scene, pair, dump, settings);
                ++last_solved_;
            }
            solution_.routes.push_back(entry.result);
            kept.emplace(std::move(key), std::move(entry));
        }
    }
    entries_ = std::move(kept);
    complete_solution(scene, solution_);
    return solution_;
}

}  // namespace haulpath
