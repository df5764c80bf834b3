#pragma once
// Each route's place in the solution, and the colour it keeps for the session.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "document/selection.h"
#include "haulpath/scene/solution.h"

namespace haulpath::ui {

// The colour each route (pair, dump) was given: see routeColourIndices.
using RouteColours = std::map<std::pair<std::string, std::string>, int>;

// Route colours kept over a session: at most this many routes remembered.
constexpr std::size_t kMaxRouteColoursKept = 100000;

// Colour index of each route of `solution`: a route keeps the colour it first
// had this session while others come and go (a dump deleted repaints no other
// route, nor does its undo); a new route takes the lowest colour free. Colours
// beyond the palette repeat it; the legend names each route.
std::vector<int> routeColourIndices(RouteColours& kept_colours, const Solution& solution);

// Index of `key` in solution.routes, or -1.
int findRoute(const Solution& solution, const RouteKey& key);

}  // namespace haulpath::ui
