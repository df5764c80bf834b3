#pragma once
// What the turntable's saving hangs on: the scene solved again with one
// assumption changed at a time (the rule set, the minimum reverse straight, a
// stop to change gear, the reverse speed, the turntable's speed), each case
// summarised per trip and per year.
#include <atomic>
#include <string>
#include <vector>

#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"
#include "haulpath/site/plan_memo.h"

namespace haulpath {

struct SensitivityCase {
    std::string label;    // "30 m", "paper rules", ...
    bool project = false; // this case is the project as it stands
    Saving per_trip;      // the mean saving per trip, weighted by trip share
    double min_time_s = 0.0;  // the range of the time saved over the routes
    double max_time_s = 0.0;
    AnnualSaving annual;
    int routes = 0;       // routes solved
    int failed = 0;       // routes with no solution in this case
};

struct SensitivityGroup {
    std::string assumption;  // "Minimum reverse straight"
    std::string note;        // how its cases differ from the project
    std::vector<SensitivityCase> cases;
};

// Watched from another thread while sensitivity() works: how many of its
// kSensitivityCases cases are done, and a request to stop, after which it
// works out no more and gives no groups.
struct SensitivityWatch {
    std::atomic<int> cases_done{0};
    std::atomic<bool> stop{false};
};

// The cases sensitivity() works out: four rule sets, four straights, three
// stops, four reverse and three turntable speeds.
constexpr int kSensitivityCases = 18;

std::vector<SensitivityGroup> sensitivity(const Scene& scene, SensitivityWatch* watch = nullptr);

// One case: the scene as given, summarised as above. `memo`: as solve's.
SensitivityCase sensitivity_case(const Scene& scene, const std::string& label, PlanMemo* memo = nullptr);

}  // namespace haulpath
