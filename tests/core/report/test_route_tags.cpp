// Route numbers on a map: where a route's number goes (half way along its
// inbound leg, by hand-worked poses) and when colours repeat.
#include <doctest/doctest.h>

#include <cmath>

#include "haulpath/report/route_palette.h"
#include "haulpath/report/route_tags.h"

using namespace haulpath;

namespace {

Section section(Pose start, std::vector<Segment> segments, SectionKind kind = SectionKind::Inbound) {
    const double radius_m = 10.0;
    Section s;
    s.kind = kind;
    s.path.start = start;
    s.path.turning_radius_m = radius_m;
    s.path.segments = std::move(segments);
    return s;
}

}  // namespace

TEST_CASE("a route's number goes half way along its inbound leg") {
    const double quarter_m = 0.5 * 3.14159265358979323846 * 10.0;
    SUBCASE("one quarter turn to the left: at 45 degrees round it") {
        VariantResult v;
        v.sections.push_back(section({0, 0, 0}, {{Steer::Left, Gear::Forward, quarter_m}}));
        v.sections.push_back(section({10, 10, 0.5 * 3.14159265358979323846}, {{Steer::Straight, Gear::Forward, 500.0}},
                                     SectionKind::Outbound));
        const std::optional<Pose> at = route_tag_pose(v);
        REQUIRE(at);
        // The circle's centre is (0, 10); half the quarter is 45 degrees round.
        CHECK(at->x_m == doctest::Approx(10.0 * std::sqrt(0.5)));
        CHECK(at->y_m == doctest::Approx(10.0 - 10.0 * std::sqrt(0.5)));
        CHECK(at->heading_rad == doctest::Approx(0.25 * 3.14159265358979323846));
    }
    SUBCASE("a straight then an arc, in one inbound section: the middle falls on the straight") {
        VariantResult v;
        v.sections.push_back(
            section({0, 0, 0}, {{Steer::Straight, Gear::Forward, 20.0}, {Steer::Left, Gear::Forward, quarter_m}}));
        const std::optional<Pose> at = route_tag_pose(v);
        REQUIRE(at);
        CHECK(at->x_m == doctest::Approx(0.5 * (20.0 + quarter_m)));
        CHECK(at->y_m == doctest::Approx(0.0));
    }
    SUBCASE("no inbound section: the first one, 30 m north from (10, 0), at (10, 15)") {
        VariantResult v;
        v.sections.push_back(section({10, 0, 0.5 * 3.14159265358979323846}, {{Steer::Straight, Gear::Forward, 30.0}},
                                     SectionKind::Outbound));
        const std::optional<Pose> at = route_tag_pose(v);
        REQUIRE(at);
        CHECK(at->x_m == doctest::Approx(10.0));
        CHECK(at->y_m == doctest::Approx(15.0));
    }
    SUBCASE("a variant with no path has no place for it") {
        CHECK_FALSE(route_tag_pose(VariantResult{}));
        VariantResult v;
        v.sections.push_back(section({0, 0, 0}, {}));
        CHECK_FALSE(route_tag_pose(v));
    }
}

TEST_CASE("colours repeat when two routes share one of the palette's colours") {
    CHECK_FALSE(route_colours_repeat({}));
    CHECK_FALSE(route_colours_repeat({0, 1, 2, 3, 4, 5, 6, 7}));
    CHECK(route_colours_repeat({0, 1, 2, 3, 4, 5, 6, 7, 8}));
    // A kept colour past the palette (a session's ninth route) is the first again.
    CHECK(route_colours_repeat({0, kRoutePaletteSize}));
    CHECK_FALSE(route_colours_repeat({3, kRoutePaletteSize + 1}));
    CHECK(route_colour(kRoutePaletteSize).r == route_colour(0).r);
}
