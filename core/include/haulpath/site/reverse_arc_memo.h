#pragma once
// The reverse manoeuvres already checked at a dump. Every route into a dump
// that must find a clear reverse among barriers checks the same hundred or so
// reverse arcs and straights (they depend on the dump and the shape alone, not
// on where the truck comes from), so the routes of one solve check each once.
// It answers for one site: a caller makes one for a solve of a scene.
#include <map>
#include <mutex>
#include <vector>

#include "haulpath/geom/path.h"
#include "haulpath/site/leg_planner.h"

namespace haulpath {

class ReverseArcMemo {
public:
    // first_conflict(reverse, site.body, *site.obstacles, margin_m), worked out
    // once for each path. Safe to call from several threads at once.
    int first_conflict(const Path& reverse, const PlanningSite& site, double margin_m);

private:
    std::mutex mutex_;
    std::map<std::vector<double>, int> met_;
};

}  // namespace haulpath
