#pragma once
// Whether the site's outlines wall two places apart for the body, however it
// turns: a test no path can pass that the planner's search cannot make. The
// body holds a disc about its rear axle as wide as the least of its half
// width, its overhang behind the axle and its reach ahead of it; so on any
// clear path the rear axle stays that far and the margin from every outline,
// and moves without a jump. Two places in separate parts of the ground the
// rear axle may cross are joined by no clear path. The ground is counted on a
// grid, a cell left out only when none of it is such ground, so that "apart"
// is always true; "joined" says only that the test cannot tell them apart.
#include "haulpath/site/body.h"
#include "haulpath/site/clearance.h"

namespace haulpath {

enum class Walled { Joined, Apart, Unknown };

struct WalledApart {
    Walled walled = Walled::Unknown;
    double disc_m = 0.0;  // the width of the disc with the margin each side: no way narrower lets the body through
};

WalledApart walled_apart(const Obstacles& obstacles, const BodyShape& body, double margin_m, Vec2 from, Vec2 to);

}  // namespace haulpath
