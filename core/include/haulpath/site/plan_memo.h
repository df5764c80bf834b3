#pragma once
// Legs already planned on one site, so that solving the same site again with
// other costs, speeds or rules (the client report's sensitivity cases) plans
// no leg twice. A leg's plan depends only on its start, its goal, the site
// and its budget, and a memo answers only for the site it was filled on. A
// plan it hands back reports the work it cost when it was made, so a caller
// that rations work over several plans spends alike with or without it: the
// results never depend on whether a memo was used.
#include <cstddef>
#include <map>
#include <mutex>
#include <vector>

#include "haulpath/site/leg_planner.h"

namespace haulpath {

class PlanMemo {
public:
    // Plans kept at most; past that, legs are planned as if there were no memo.
    static constexpr std::size_t kMaxPlans = 20000;

    // The plan of the leg from `from` to `goal` on `site` within `budget`.
    // Safe to call from several threads at once (parallel_for's routes): a
    // leg two threads plan together is planned twice, to the same plan.
    LegPlan plan(const Pose& from, const LegGoal& goal, const PlanningSite& site, const PlanBudget& budget);

    std::size_t size() const;
    long long hits() const;

private:
    std::vector<double> site_key_;
    std::map<std::vector<double>, LegPlan> plans_;
    long long hits_ = 0;
    mutable std::mutex mutex_;
};

// A leg's plan: through `memo` when there is one.
LegPlan plan_leg_memo(PlanMemo* memo, const Pose& from, const LegGoal& goal, const PlanningSite& site,
                      const PlanBudget& budget = {});

}  // namespace haulpath
