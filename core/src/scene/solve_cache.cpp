#include "haulpath/scene/solve_cache.h"

#include <set>
#include <vector>

#include "haulpath/scene/parallel_for.h"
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
    order_.clear();
    last_solved_ = 0;
    routes_pending_ = routes_total_ = 0;
    turntable_crossings_.clear();
    reverse_crossings_.clear();
}

const Solution& SolveCache::solve(const Scene& scene, const Deadline* deadline) {
    const bool shared_same = shared_ && shared_->truck == scene.truck && shared_->turntable == scene.turntable &&
                             shared_->costs == scene.costs && shared_->solver == scene.solver &&
                             shared_->barriers == scene.barriers && shared_->boundary == scene.site.boundary;
    if (!shared_same) {
        entries_.clear();
        shared_ = Shared{scene.truck, scene.turntable, scene.costs, scene.solver, scene.barriers, scene.site.boundary};
    }

    // Which routes the cache holds, in the scene's order; the rest are solved
    // together, on every core, and only then kept.
    std::map<std::pair<std::string, std::string>, Entry> kept;
    std::vector<Entry> fresh;
    std::vector<std::pair<std::string, std::string>> order;
    std::set<std::pair<std::string, std::string>> seen;
    std::vector<const EntryExitPair*> fresh_pairs;
    std::vector<const DumpPoint*> fresh_dumps;
    std::vector<int> slot;  // each route's: >= 0 kept, else -1 - its index in `fresh`
    for (const EntryExitPair& pair : scene.pairs) {
        for (const DumpPoint& dump : scene.dumps) {
            const RouteSettings* settings = scene.route_settings(pair.name, dump.name);
            auto key = std::make_pair(pair.name, dump.name);
            auto found = entries_.find(key);
            // A name that appears twice (a file allows none, an edit in progress
            // may) gives two routes with one key: the second is solved afresh.
            const bool taken = !seen.insert(key).second;
            const bool reuse = found != entries_.end() && !taken && found->second.pair == pair &&
                               found->second.dump == dump && same_settings(found->second.settings, settings);
            if (reuse) {
                kept.emplace(key, std::move(found->second));
                slot.push_back(0);
            } else {
                Entry entry;
                entry.pair = pair;
                entry.dump = dump;
                if (settings) entry.settings = *settings;
                slot.push_back(-1 - static_cast<int>(fresh.size()));
                fresh.push_back(std::move(entry));
                fresh_pairs.push_back(&pair);
                fresh_dumps.push_back(&dump);
            }
            order.push_back(std::move(key));
        }
    }
    // Spread over calls, each call still solves a route a thread, so that
    // every call gets on.
    const bool spread = deadline && fresh.size() > kRoutesSolvedWhole;
    const std::size_t at_least = static_cast<std::size_t>(worker_threads());
    std::vector<char> done(fresh.size(), 0);
    ReverseArcMemo reverse_arcs;  // a dragged dump's routes check its reverses once
    parallel_for(fresh.size(), [&](std::size_t i) {
        if (spread && i >= at_least && deadline->passed()) return;
        Entry& entry = fresh[i];
        entry.result = solve_route(scene, *fresh_pairs[i], *fresh_dumps[i], entry.settings ? &*entry.settings : nullptr,
                                   nullptr, &reverse_arcs);
        done[i] = 1;
    });
    last_solved_ = 0;
    for (char d : done) last_solved_ += d ? 1 : 0;
    routes_total_ = order.size();
    routes_pending_ = fresh.size() - last_solved_;
    // The routes kept are where they were when the order is the same: only
    // the fresh ones are written (a drag's, out of a site's thousand).
    const bool in_place = routes_pending_ == 0 && order == order_ && solution_.routes.size() == order.size();
    if (!in_place) {
        solution_.routes.clear();
        solution_.routes.reserve(order.size());
    }
    for (std::size_t r = 0; r < order.size(); ++r) {
        if (slot[r] < 0) {
            const std::size_t f = static_cast<std::size_t>(-1 - slot[r]);
            if (!done[f]) continue;
            Entry& entry = fresh[f];
            if (in_place) solution_.routes[r] = entry.result;
            else if (routes_pending_ == 0) solution_.routes.push_back(entry.result);
            kept.emplace(order[r], std::move(entry));  // the first of a repeated name is kept
        } else if (!in_place && routes_pending_ == 0) {
            solution_.routes.push_back(kept.at(order[r]).result);
        }
    }
    entries_ = std::move(kept);
    if (routes_pending_ > 0) {
        // No route is shown until all are: a part of a site's routes would
        // give a part of its totals.
        solution_ = Solution{};
        order_.clear();
        complete_solution(scene, solution_, false);
        return solution_;
    }
    order_ = std::move(order);
    complete_solution(scene, solution_, true, &turntable_crossings_, &reverse_crossings_, deadline);
    return solution_;
}

}  // namespace haulpath
