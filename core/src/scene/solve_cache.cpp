#include "haulpath/scene/solve_cache.h"

#include <algorithm>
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
    calls_ = generation_ = 0;
    last_solved_ = 0;
    routes_pending_ = routes_behind_ = routes_total_ = 0;
    crossings_behind_.clear();
    behind_.clear();
    turntable_crossings_.clear();
    reverse_crossings_.clear();
}

const Solution& SolveCache::solve(const Scene& scene, const Deadline* deadline) {
    ++calls_;
    const bool shared_same = shared_ && shared_->truck == scene.truck && shared_->turntable == scene.turntable &&
                             shared_->costs == scene.costs && shared_->solver == scene.solver &&
                             shared_->barriers == scene.barriers && shared_->boundary == scene.site.boundary;
    if (!shared_same) {
        shared_ = Shared{scene.truck, scene.turntable, scene.costs, scene.solver, scene.barriers, scene.site.boundary};
        ++generation_;
    }

    // Which routes the cache holds as they are now, which it holds from
    // inputs since changed (behind), and which it has nothing of (fresh), in
    // the scene's order. The fresh and behind are solved together, on every
    // core, and only then kept.
    struct ToSolve {
        const EntryExitPair* pair;
        const DumpPoint* dump;
        std::uint64_t behind_since;
        Entry entry;
    };
    std::map<std::pair<std::string, std::string>, Entry> kept;
    std::vector<ToSolve> fresh, behind;
    std::vector<std::pair<std::string, std::string>> order;
    std::set<std::pair<std::string, std::string>> seen;
    enum class Kind : char { Current, Behind, Fresh };
    std::vector<std::pair<Kind, std::size_t>> slot;  // each route's, with its index in `fresh` or `behind`
    for (const EntryExitPair& pair : scene.pairs) {
        for (const DumpPoint& dump : scene.dumps) {
            const RouteSettings* settings = scene.route_settings(pair.name, dump.name);
            auto key = std::make_pair(pair.name, dump.name);
            auto found = entries_.find(key);
            // A name that appears twice (a file allows none, an edit in progress
            // may) gives two routes with one key: the second is solved afresh.
            const bool taken = !seen.insert(key).second;
            Entry entry;
            entry.pair = pair;
            entry.dump = dump;
            if (settings) entry.settings = *settings;
            entry.generation = generation_;
            if (found != entries_.end() && !taken) {
                Entry& had = found->second;
                const bool current = had.generation == generation_ && had.pair == pair && had.dump == dump &&
                                     same_settings(had.settings, settings);
                if (current) {
                    slot.emplace_back(Kind::Current, 0);
                } else {
                    if (had.behind_since == 0) had.behind_since = calls_;
                    slot.emplace_back(Kind::Behind, behind.size());
                    behind.push_back({&pair, &dump, had.behind_since, std::move(entry)});
                }
                kept.emplace(key, std::move(had));
            } else {
                slot.emplace_back(Kind::Fresh, fresh.size());
                fresh.push_back({&pair, &dump, 0, std::move(entry)});
            }
            order.push_back(std::move(key));
        }
    }
    // Longest behind first, so that a drag that goes on brings every route
    // up to date in turn; then in the scene's order.
    std::vector<std::size_t> behind_order(behind.size());
    for (std::size_t b = 0; b < behind.size(); ++b) behind_order[b] = b;
    std::stable_sort(behind_order.begin(), behind_order.end(), [&](std::size_t a, std::size_t b) {
        return behind[a].behind_since < behind[b].behind_since;
    });
    // Spread over calls, each call still solves a route a thread, so that
    // every call gets on.
    const bool spread = deadline && fresh.size() > kRoutesSolvedWhole;
    const std::size_t at_least = static_cast<std::size_t>(worker_threads());
    std::vector<char> fresh_done(fresh.size(), 0), behind_done(behind.size(), 0);
    ReverseArcMemo reverse_arcs;  // a dragged dump's routes check its reverses once
    const auto solve_one = [&](ToSolve& to) {
        to.entry.result = solve_route(scene, *to.pair, *to.dump, to.entry.settings ? &*to.entry.settings : nullptr,
                                      nullptr, &reverse_arcs);
    };
    parallel_for(fresh.size() + behind.size(), [&](std::size_t i) {
        if (i < fresh.size()) {
            if (spread && i >= at_least && deadline->passed()) return;
            solve_one(fresh[i]);
            fresh_done[i] = 1;
            return;
        }
        if (deadline && i >= at_least && deadline->passed()) return;
        const std::size_t b = behind_order[i - fresh.size()];
        solve_one(behind[b]);
        behind_done[b] = 1;
    });
    last_solved_ = 0;
    routes_pending_ = routes_behind_ = 0;
    for (char d : fresh_done) d ? ++last_solved_ : ++routes_pending_;
    for (char d : behind_done) d ? ++last_solved_ : ++routes_behind_;
    routes_total_ = order.size();
    // The routes kept are where they were when the order is the same: only
    // those solved now are written (a drag's, out of a site's thousand).
    const bool in_place = routes_pending_ == 0 && order == order_ && solution_.routes.size() == order.size();
    if (!in_place) {
        solution_.routes.clear();
        solution_.routes.reserve(order.size());
        crossings_behind_.assign(order.size(), 1);
    }
    behind_.assign(routes_pending_ == 0 ? order.size() : 0, 0);
    for (std::size_t r = 0; r < order.size(); ++r) {
        const auto [kind, index] = slot[r];
        const bool solved = (kind == Kind::Fresh && fresh_done[index]) || (kind == Kind::Behind && behind_done[index]);
        if (kind == Kind::Behind && !solved && routes_pending_ == 0) behind_[r] = 1;
        if (solved) {
            Entry& entry = kind == Kind::Fresh ? fresh[index].entry : behind[index].entry;
            if (in_place) {
                solution_.routes[r] = entry.result;
                crossings_behind_[r] = 1;
            } else if (routes_pending_ == 0) {
                solution_.routes.push_back(entry.result);
            }
            // The first of a repeated name is kept.
            if (kind == Kind::Behind) kept[order[r]] = std::move(entry);
            else kept.emplace(order[r], std::move(entry));
        } else if (kind != Kind::Fresh && !in_place && routes_pending_ == 0) {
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
    if (routes_behind_ > 0) {
        // The crossings of routes still catching up would be looked for again
        // on the next call: the lists stand, with what they hold of the routes
        // changed since marked, until every route is up to date.
        complete_figures(scene, solution_);
        std::size_t changed = 0;
        for (char c : crossings_behind_) changed += c ? 1 : 0;
        const std::size_t n = solution_.routes.size();
        const std::size_t changed_pairs = changed * (n - 1) - changed * (changed - 1) / 2;
        for (RouteCrossings* c : {&solution_.turntable_crossings, &solution_.reverse_crossings}) {
            if (!c->found()) continue;
            c->routes_moved = crossings_behind_;
            c->pairs_pending = std::max<std::size_t>(1, changed_pairs);
        }
        return solution_;
    }
    complete_solution(scene, solution_, true, &turntable_crossings_, &reverse_crossings_, deadline);
    crossings_behind_.assign(solution_.routes.size(), 0);
    return solution_;
}

}  // namespace haulpath
