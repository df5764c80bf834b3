// The edge where the forward path to the cusp loses its straight, against the
// Dubins solver: on the edge the word whose first arc has the reverse arc's
// hand (L S R reversing left, R S L reversing right) exists with a straight of
// next to nothing, its length is the edge's two-arc length, and no shortest
// path is longer.
#include "haulpath/approach/reverse_search_edge.h"
#include "haulpath/curves/dubins.h"
#include "haulpath/approach/reverse_search.h"
#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {
constexpr double kRadiusM = 28.4;
}

TEST_CASE("on the arc-arc edge the forward path's straight is gone and its length is the two arcs'") {
    Rng rng(91);
    int on_edge = 0;
    for (int i = 0; i < 4000; ++i) {
        const Pose dump = rng.pose(100.0);
        const Pose from{dump.x_m + rng.uniform(-80, 80), dump.y_m + rng.uniform(-80, 80), rng.uniform(0, kTwoPi)};
        const Steer side = i % 2 ? Steer::Left : Steer::Right;
        const int branch = i % 4 < 2 ? 1 : -1;
        const double arc_rad = rng.uniform(0.0, kTwoPi);
        const ArcArcEdge edge(from, dump, kRadiusM, side);
        const SinCos turn = fast_sincos(arc_rad);
        const double straight_m = edge.straight_m(turn.cos, turn.sin, branch);
        CHECK((edge.room_m2(turn.cos) >= 0.0) == !std::isnan(straight_m));
        if (std::isnan(straight_m) || straight_m < 0.0) continue;
        ++on_edge;
        CAPTURE(i);
        const Pose cusp = reverse_shape_cusp(dump, kRadiusM, {side, arc_rad, straight_m});
        const DubinsWord word = side == Steer::Left ? DubinsWord::LSR : DubinsWord::RSL;
        const std::optional<DubinsSolution> two_arcs = dubins_word(from, cusp, kRadiusM, word);
        REQUIRE(two_arcs);
        CHECK(two_arcs->middle_m < 0.01);
        const double forward_m = edge.forward_m(edge.forward(turn.cos, turn.sin, straight_m));
        CHECK(std::abs(two_arcs->length_m() - forward_m) < 1e-6);
        CHECK(dubins_shortest_length_m(from, cusp, kRadiusM, WordSet::All) <= forward_m + 1e-6);
        // The two arcs, driven from the start, end on the cusp.
        CHECK_POSE_REACHED(dubins_path(from, *two_arcs, kRadiusM).end_pose(), cusp);
    }
    CHECK(on_edge > 1000);
}

TEST_CASE("the arc-arc edge's two branches meet where the circles' room runs out") {
    // Reversing left into a dump at the origin whose exit faces east, the truck
    // starting 3 radii north and facing east: its left circle's centre is 4
    // radii north. The last arc's centre lies at (s + 2r sin a, r (1 - 2 cos a)).
    const Pose dump{0.0, 0.0, 0.0};
    const Pose from{0.0, 3.0 * kRadiusM, 0.0};
    const ArcArcEdge edge(from, dump, kRadiusM, Steer::Left);
    // No reverse arc: the last circle sits r to the cusp's right, at (s, -r);
    // the first at (0, 4r); 5r apart across, more than 2r: no room.
    CHECK(edge.room_m2(1.0) < 0.0);
    CHECK(std::isnan(edge.straight_m(1.0, 0.0, 1)));
    // A half turn: the last circle at (s, 3r), r below the first: room for
    // 2r across, so the two branches are s = +-sqrt(3) r.
    CHECK(edge.room_m2(-1.0) == doctest::Approx(3.0 * kRadiusM * kRadiusM).epsilon(1e-6));
    CHECK(edge.straight_m(-1.0, 0.0, 1) == doctest::Approx(std::sqrt(3.0) * kRadiusM).epsilon(1e-6));
    CHECK(edge.straight_m(-1.0, 0.0, -1) == doctest::Approx(-std::sqrt(3.0) * kRadiusM).epsilon(1e-6));
}
