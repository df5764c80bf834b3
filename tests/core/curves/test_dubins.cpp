#include "haulpath/curves/dubins.h"

#include "dubins_oracle.h"
#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

constexpr DubinsWord kWords[] = {DubinsWord::LSL, DubinsWord::LSR, DubinsWord::RSL,
                                 DubinsWord::RSR, DubinsWord::LRL, DubinsWord::RLR};

// Mirror in the y axis: left turns become right turns.
Pose mirrored(const Pose& p) { return {-p.x_m, p.y_m, wrap_two_pi(kPi - p.heading_rad)}; }

DubinsWord mirrored(DubinsWord w) {
    switch (w) {
        case DubinsWord::LSL: return DubinsWord::RSR;
        case DubinsWord::RSR: return DubinsWord::LSL;
        case DubinsWord::LSR: return DubinsWord::RSL;
        case DubinsWord::RSL: return DubinsWord::LSR;
        case DubinsWord::LRL: return DubinsWord::RLR;
        case DubinsWord::RLR: return DubinsWord::LRL;
    }
    return w;
}

// Goals that path code often gets wrong.
std::vector<std::pair<Pose, Pose>> trap_cases(Rng& rng, double r) {
    std::vector<std::pair<Pose, Pose>> cases;
    for (int i = 0; i < 50; ++i) {
        const Pose a = rng.pose(200.0);
        // On the start's left or right turning circle.
        for (Steer side : {Steer::Left, Steer::Right}) cases.push_back({a, drive(a, side, rng.uniform(0.0, kTwoPi) * r, r)});
        cases.push_back({a, drive(a, Steer::Straight, rng.uniform(0.0, 300.0), r)});  // straight ahead
        cases.push_back({a, a});                                                         // coincident
        cases.push_back({a, Pose{a.x_m, a.y_m, rng.uniform(0.0, kTwoPi)}});            // turn on the spot
        cases.push_back({a, drive(a, Steer::Straight, 1e-7, r)});                      // near-zero straight
        cases.push_back({a, drive(drive(a, Steer::Left, 1e-7, r), Steer::Straight, 50.0, r)});
        // Close enough for the CCC words to matter.
        cases.push_back({a, Pose{a.x_m + rng.uniform(-2 * r, 2 * r), a.y_m + rng.uniform(-2 * r, 2 * r),
                                 rng.uniform(0.0, kTwoPi)}});
    }
    return cases;
}

}  // namespace

TEST_CASE("every Dubins word that exists reaches its goal pose") {
    Rng rng(11);
    const double r = 28.4;
    int checked = 0;
    std::vector<std::pair<Pose, Pose>> cases = trap_cases(rng, r);
    for (int i = 0; i < 3000; ++i) cases.push_back({rng.pose(150.0), rng.pose(150.0)});
    for (const auto& [a, b] : cases) {
        for (DubinsWord w : kWords) {
            const std::optional<DubinsSolution> s = dubins_word(a, b, r, w);
            if (!s) continue;
            ++checked;
            CHECK(s->first_m >= 0.0);
            CHECK(s->middle_m >= 0.0);
            CHECK(s->last_m >= 0.0);
            CHECK_POSE_REACHED(dubins_path(a, *s, r).end_pose(), b);
        }
        const Path shortest = dubins_shortest_path(a, b, r, WordSet::All);
        CHECK_POSE_REACHED(shortest.end_pose(), b);
        CHECK(shortest.length_m() >= norm(b.position() - a.position()) - 1e-9);
    }
    CHECK(checked > 15000);
}

TEST_CASE("the shortest word is no longer than any word, and the word set is respected") {
    Rng rng(12);
    const double r = 12.0;
    for (int i = 0; i < 3000; ++i) {
        const Pose a = rng.pose(80.0), b = rng.pose(80.0);
        const DubinsSolution all = dubins_shortest(a, b, r, WordSet::All);
        const DubinsSolution paper = dubins_shortest(a, b, r, WordSet::Paper);
        CHECK(paper.word != DubinsWord::LRL);
        CHECK(paper.word != DubinsWord::RLR);
        CHECK(all.length_m() <= paper.length_m() + 1e-9);
        for (DubinsWord w : kWords) {
            const std::optional<DubinsSolution> s = dubins_word(a, b, r, w);
            if (!s) continue;
            CHECK(all.length_m() <= s->length_m() + 1e-9);
            if (w != DubinsWord::LRL && w != DubinsWord::RLR) CHECK(paper.length_m() <= s->length_m() + 1e-9);
        }
    }
}

TEST_CASE("the shortest path matches a brute-force search over the first arc") {
    Rng rng(13);
    const double r = 28.4;
    for (int i = 0; i < 600; ++i) {
        const Pose a = rng.pose(120.0), b = rng.pose(120.0);
        for (WordSet set : {WordSet::All, WordSet::Paper}) {
            const std::optional<double> brute = brute_shortest_m(a, b, r, set);
            REQUIRE(brute.has_value());
            CHECK(std::fabs(dubins_shortest_length_m(a, b, r, set) - *brute) < 1e-6);
        }
    }
    // On the traps the search's scan can step over a double root (a goal on the
    // circle touches zero without crossing it), so it only bounds from above.
    std::vector<std::pair<Pose, Pose>> traps = trap_cases(rng, r);
    for (const auto& [a, b] : traps) {
        const std::optional<double> brute = brute_shortest_m(a, b, r, WordSet::All);
        if (brute) CHECK(dubins_shortest_length_m(a, b, r, WordSet::All) <= *brute + 1e-6);
    }
}

TEST_CASE("traps: a goal on the turning circle is one arc, coincident poses cost nothing") {
    Rng rng(14);
    const double r = 28.4;
    for (int i = 0; i < 500; ++i) {
        const Pose a = rng.pose(300.0);
        const double arc_m = rng.uniform(1e-6, kTwoPi * r - 1e-6);
        const Pose on_left = drive(a, Steer::Left, arc_m, r);
        CHECK(dubins_shortest_length_m(a, on_left, r, WordSet::All) <= arc_m + 1e-6);
        const Pose on_right = drive(a, Steer::Right, arc_m, r);
        CHECK(dubins_shortest_length_m(a, on_right, r, WordSet::Paper) <= arc_m + 1e-6);
        const double ahead_m = rng.uniform(0.0, 500.0);
        const Path straight = dubins_shortest_path(a, drive(a, Steer::Straight, ahead_m, r), r, WordSet::All);
        CHECK(straight.length_m() == doctest::Approx(ahead_m).epsilon(1e-9));
        CHECK(dubins_shortest_length_m(a, a, r, WordSet::All) < 1e-9);
    }
}

TEST_CASE("mirror symmetry: a mirrored query gives the mirrored word and the same length") {
    Rng rng(15);
    for (int i = 0; i < 3000; ++i) {
        const Pose a = rng.pose(100.0), b = rng.pose(100.0);
        const double r = rng.uniform(5.0, 40.0);
        for (DubinsWord w : kWords) {
            const std::optional<DubinsSolution> s = dubins_word(a, b, r, w);
            const std::optional<DubinsSolution> m = dubins_word(mirrored(a), mirrored(b), r, mirrored(w));
            REQUIRE(s.has_value() == m.has_value());
            if (s) CHECK(s->length_m() == doctest::Approx(m->length_m()).epsilon(1e-9));
        }
        CHECK(dubins_shortest_length_m(a, b, r, WordSet::All) ==
              doctest::Approx(dubins_shortest_length_m(mirrored(a), mirrored(b), r, WordSet::All)).epsilon(1e-9));
    }
}
