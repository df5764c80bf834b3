#include "haulpath/site/reverse_arc_memo.h"

#include "haulpath/site/clearance.h"

namespace haulpath {

int ReverseArcMemo::first_conflict(const Path& reverse, const PlanningSite& site, double margin_m) {
    std::vector<double> key{reverse.start.x_m, reverse.start.y_m,     reverse.start.heading_rad,
                            reverse.turning_radius_m, margin_m,        site.body.front_m,
                            site.body.rear_m,   site.body.half_width_m};
    for (const Segment& s : reverse.segments) {
        key.push_back(static_cast<double>(s.steer));
        key.push_back(static_cast<double>(s.gear));
        key.push_back(s.length_m);
    }
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        const auto found = met_.find(key);
        if (found != met_.end()) return found->second;
    }
    // Worked out unlocked: two threads that ask together get the same answer.
    const int met = haulpath::first_conflict(reverse, site.body, *site.obstacles, margin_m);
    const std::lock_guard<std::mutex> lock(mutex_);
    met_.emplace(std::move(key), met);
    return met;
}

}  // namespace haulpath
