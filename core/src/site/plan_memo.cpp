#include "haulpath/site/plan_memo.h"

#include "haulpath/site/clearance.h"

namespace haulpath {
namespace {

void add_pose(std::vector<double>& key, const Pose& pose) {
    key.push_back(pose.x_m);
    key.push_back(pose.y_m);
    key.push_back(pose.heading_rad);
}

// Everything on the site a plan depends on: the body, the margin, the
// turning radius and every outline, vertex by vertex.
std::vector<double> site_key_of(const PlanningSite& site) {
    std::vector<double> key{site.body.front_m,   site.body.rear_m, site.body.half_width_m,
                            site.margin_m,       site.turning_radius_m,
                            static_cast<double>(site.words)};
    if (!site.obstacles) return key;
    for (const Obstacles::Item& item : site.obstacles->items()) {
        key.push_back(item.barrier);
        key.push_back(item.keep_inside ? 1.0 : 0.0);
        key.push_back(static_cast<double>(item.outline->size()));
        for (const Vec2& v : *item.outline) {
            key.push_back(v.x_m);
            key.push_back(v.y_m);
        }
    }
    return key;
}

}  // namespace

LegPlan PlanMemo::plan(const Pose& from, const LegGoal& goal, const PlanningSite& site, const PlanBudget& budget) {
    std::vector<double> site_key = site_key_of(site);
    // The leg: its start, its budget and its goal, the rule's numbers after
    // the poses (a goal without a rule has none).
    std::vector<double> key;
    key.reserve(3 * goal.poses.size() + goal.special_key.size() + 10);
    add_pose(key, from);
    key.push_back(budget.max_checks);
    key.push_back(budget.max_nodes);
    key.push_back(static_cast<double>(budget.max_steps));
    key.push_back(static_cast<double>(goal.poses.size()));
    for (const Pose& pose : goal.poses) add_pose(key, pose);
    key.push_back(goal.special ? 1.0 : 0.0);
    key.insert(key.end(), goal.special_key.begin(), goal.special_key.end());
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (site_key != site_key_) {
            plans_.clear();
            site_key_ = site_key;
        }
        if (const auto it = plans_.find(key); it != plans_.end()) {
            ++hits_;
            return it->second;
        }
    }
    // Planned outside the lock, so that the other threads' legs go on.
    LegPlan planned = plan_leg(from, goal, site, budget);
    const std::lock_guard<std::mutex> lock(mutex_);
    if (site_key == site_key_ && plans_.size() < kMaxPlans) plans_.emplace(std::move(key), planned);
    return planned;
}

std::size_t PlanMemo::size() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return plans_.size();
}

long long PlanMemo::hits() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return hits_;
}

LegPlan plan_leg_memo(PlanMemo* memo, const Pose& from, const LegGoal& goal, const PlanningSite& site,
                      const PlanBudget& budget) {
    if (!memo) return plan_leg(from, goal, site, budget);
    return memo->plan(from, goal, site, budget);
}

}  // namespace haulpath
