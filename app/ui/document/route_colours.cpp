#include "document/route_colours.h"

namespace haulpath::ui {

int findRoute(const Solution& solution, const RouteKey& key) {
    for (std::size_t i = 0; i < solution.routes.size(); ++i) {
        if (solution.routes[i].pair == key.pair && solution.routes[i].dump == key.dump) return static_cast<int>(i);
    }
    return -1;
}

std::vector<int> routeColourIndices(RouteColours& kept_colours, const Solution& solution) {
    std::vector<int> indices(solution.routes.size(), -1);
    std::vector<bool> taken;
    const auto take = [&](int colour) {
        if (colour >= static_cast<int>(taken.size())) taken.resize(colour + 1, false);
        taken[colour] = true;
    };
    // Routes seen before keep their colour; new ones take the lowest free.
    for (std::size_t r = 0; r < solution.routes.size(); ++r) {
        const auto kept = kept_colours.find({solution.routes[r].pair, solution.routes[r].dump});
        if (kept == kept_colours.end()) continue;
        const bool clash = kept->second < static_cast<int>(taken.size()) && taken[kept->second];
        if (clash) continue;  // two kept routes on one colour (a rename onto another's name)
        indices[r] = kept->second;
        take(kept->second);
    }
    int next = 0;
    for (std::size_t r = 0; r < solution.routes.size(); ++r) {
        if (indices[r] >= 0) continue;
        while (next < static_cast<int>(taken.size()) && taken[next]) ++next;
        indices[r] = next;
        take(next);
        kept_colours[{solution.routes[r].pair, solution.routes[r].dump}] = next;
    }
    // Bounded over a long session: forget the routes that are gone.
    if (kept_colours.size() > kMaxRouteColoursKept) {
        kept_colours.clear();
        for (std::size_t r = 0; r < solution.routes.size(); ++r)
            kept_colours[{solution.routes[r].pair, solution.routes[r].dump}] = indices[r];
    }
    return indices;
}

}  // namespace haulpath::ui
