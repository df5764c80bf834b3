#pragma once
// Why a leg has no clear path, in the plain words the table, the inspector,
// the CLI and the report show: "no clear path from West entry to Front dump:
// the gap between Stockpile and Berm is 9.1 m, the body needs 9.6 m".
#include <string>

#include "haulpath/scene/scene.h"
#include "haulpath/site/leg_planner.h"

namespace haulpath {

// The name of an obstacle as reports give it: a barrier's name, or "the boundary".
std::string obstacle_words(const Scene& scene, int obstacle);

// `plan` is NoPath, from `from_name` to `to_name`.
std::string no_path_words(const Scene& scene, const Obstacles& obstacles, const LegPlan& plan,
                          const std::string& from_name, const std::string& to_name);

// A leg whose start or goal the user placed where the body is not clear
// (`plan` is NoPath with cause StartNotClear or GoalNotClear): "the body at
// West entry overlaps Crusher", "... is within 1.0 m of South berm".
std::string end_not_clear_words(const Scene& scene, const LegPlan& plan, const std::string& from_name,
                                const std::string& to_name);

// No reverse into the dump keeps clear (`candidates_clear` is 0, and
// `blocked_by` is what the first runs into), or none of those that do is
// reached clear.
std::string no_clear_reverse_words(const Scene& scene, const std::string& from_name, const std::string& dump_name,
                                   int blocked_by, int candidates_clear);
std::string pinned_reverse_blocked_words(const Scene& scene, const std::string& dump_name, int obstacle);

// The narrowest gap between two of the site's outlines that the body with its
// margin on both sides cannot pass, near `path`; found is false when there is none.
struct NarrowGap {
    bool found = false;
    int first = kNoObstacle, second = kNoObstacle;
    double gap_m = 0.0;
    double needed_m = 0.0;
};
NarrowGap narrow_gap_near(const Obstacles& obstacles, const Path& path, double needed_m, double near_m);

}  // namespace haulpath
