// The exact turntable entry against a dense search over the arrival heading:
// every heading in the allowed 180 degrees is tried with the shortest Dubins
// path, and the best samples are refined by golden section (near the edge
// where a word stops existing the length changes like a square root of the
// heading, which a grid alone approaches slowly).
#include <algorithm>
#include <vector>

#include "haulpath/approach/turntable_entry.h"
#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

constexpr double kR = 28.4;

double length_at(const Pose& from, const Pose& dump, double heading_rad, WordSet words) {
    return dubins_shortest_length_m(from, {dump.x_m, dump.y_m, heading_rad}, kR, words);
}

// Shortest length over arrival headings in the allowed range: `samples` + 1
// headings from one edge to the other, then golden section within a sample
// step either side of the best few.
double dense_search_m(const Pose& from, const Pose& dump, WordSet words, int samples) {
    const double lo = dump.heading_rad + kPi - kHalfPi;
    const double step = kPi / samples;
    std::vector<std::pair<double, double>> grid;  // (length, heading)
    for (int k = 0; k <= samples; ++k) {
        const double heading = lo + step * k;
        grid.push_back({length_at(from, dump, heading, words), heading});
    }
    double best = std::min_element(grid.begin(), grid.end())->first;
    std::vector<std::pair<double, double>> sorted = grid;
    std::partial_sort(sorted.begin(), sorted.begin() + 4, sorted.end());
    for (int c = 0; c < 4; ++c) {
        double a = std::max(lo, sorted[c].second - step), b = std::min(lo + kPi, sorted[c].second + step);
        const double g = 0.5 * (std::sqrt(5.0) - 1.0);
        double x1 = b - g * (b - a), x2 = a + g * (b - a);
        double f1 = length_at(from, dump, x1, words), f2 = length_at(from, dump, x2, words);
        while (b - a > 1e-12) {
            if (f1 <= f2) {
                b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = length_at(from, dump, x1, words);
            } else {
                a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = length_at(from, dump, x2, words);
            }
            best = std::min({best, f1, f2});
        }
    }
    return best;
}

// A start anywhere, or (every third case) within two turning radii of the dump.
Pose start_for(Rng& rng, const Pose& dump, int i) {
    if (i % 3 != 0) return rng.pose(150.0);
    const double bearing = rng.uniform(0.0, kTwoPi), distance = rng.uniform(0.0, 2.0 * kR);
    return {dump.x_m + distance * std::cos(bearing), dump.y_m + distance * std::sin(bearing), rng.uniform(0.0, kTwoPi)};
}

}  // namespace

TEST_CASE("exact entry: as short as a dense search over arrival headings, never longer") {
    Rng rng(61);
    int near = 0, shorter_than_paper = 0;
    int cases[3] = {0, 0, 0};
    for (int i = 0; i < 3000; ++i) {
        const Pose dump = rng.pose(150.0);
        const Pose from = start_for(rng, dump, i);
        const WordSet words = i % 2 ? WordSet::All : WordSet::Paper;
        CAPTURE(i);
        const TurntableEntry e = turntable_entry_exact(from, dump, kR, words);
        const double dense_m = dense_search_m(from, dump, words, 360);
        CHECK(e.path.length_m() <= dense_m + 1e-9);
        CHECK(e.path.length_m() >= dense_m - 1e-3);
        CHECK(e.path.length_m() <= turntable_entry_paper(from, dump, kR, words).path.length_m() + 1e-9);
        if (e.path.length_m() < turntable_entry_paper(from, dump, kR, words).path.length_m() - 1e-6) ++shorter_than_paper;
        if (std::hypot(from.x_m - dump.x_m, from.y_m - dump.y_m) < 2.0 * kR) ++near;
        cases[e.rule_case == "direct" ? 0 : e.rule_case == "arc-arc" ? 1 : 2]++;
    }
    CHECK(near >= 1000);
    // Every case of the rule occurs, and it often beats the paper's rule.
    CHECK(cases[0] > 300);
    CHECK(cases[1] > 100);
    CHECK(cases[2] > 300);
    CHECK(shorter_than_paper > 300);
}

TEST_CASE("exact entry: reaches the dump within the allowed range, each case in its own form") {
    Rng rng(62);
    for (int i = 0; i < 4000; ++i) {
        const Pose dump = rng.pose(150.0);
        const Pose from = start_for(rng, dump, i);
        const WordSet words = i % 2 ? WordSet::All : WordSet::Paper;
        CAPTURE(i);
        const TurntableEntry e = turntable_entry_exact(from, dump, kR, words);
        CHECK_POSE_REACHED(e.path.end_pose(), (Pose{dump.x_m, dump.y_m, e.arrival_heading_rad}));
        CHECK(entry_heading_allowed(e.arrival_heading_rad, dump.heading_rad));
        CHECK(e.rotation_rad == doctest::Approx(turntable_rotation_rad(e.arrival_heading_rad, dump.heading_rad)));
        const std::string form = e.path.form();
        if (e.rule_case == "direct") {
            CHECK((form.empty() || form == "L" || form == "R" || form == "S" || form == "LS" || form == "RS"));
        } else if (e.rule_case == "arc-arc") {
            CHECK((form == "LR" || form == "RL"));
        } else {
            REQUIRE(e.rule_case == "boundary");
            // At right angles to the exit direction: an edge of the range.
            CHECK(std::fabs(std::fabs(wrap_pi(e.arrival_heading_rad - dump.heading_rad)) - kHalfPi) < 1e-12);
            if (words == WordSet::Paper) {
                CHECK(form.find("LRL") == std::string::npos);
                CHECK(form.find("RLR") == std::string::npos);
            }
        }
    }
}

TEST_CASE("exact entry: where the paper's direct entry is not the shortest, an edge of the range is") {
    // Crusher to the east of the dump; the truck leaves west, so it may arrive
    // heading anywhere from north through east to south. From the south-west,
    // heading south-east, the paper's rule takes the right turn and straight that
    // arrives within range, round a wide loop (247 m); turning left and arriving
    // heading north, on the edge of the range, takes 127 m.
    const Pose dump{0.0, 0.0, heading_from_bearing_rad(270.0)};
    const Pose from{-40.0, -80.0, heading_from_bearing_rad(135.0)};
    const TurntableEntry paper = turntable_entry_paper(from, dump, kR, WordSet::All);
    const TurntableEntry exact = turntable_entry_exact(from, dump, kR, WordSet::All);
    CHECK(paper.rule_case == "direct");
    CHECK(paper.path.form() == "RS");
    CHECK(exact.rule_case == "boundary");
    CHECK(exact.path.form() == "LSR");
    CHECK(bearing_deg_from_heading(exact.arrival_heading_rad) == doctest::Approx(0.0));
    CHECK(exact.path.length_m() < paper.path.length_m() - 100.0);
    CHECK(exact.path.length_m() == doctest::Approx(dense_search_m(from, dump, WordSet::All, 360)).epsilon(1e-9));
}

TEST_CASE("exact entry: close to the dump an arc-arc path is the shortest, which the paper never tries") {
    // 57 m from the same dump, heading north-west: the dump lies inside the
    // start's right turning circle, and a left then a right turn arrives within
    // range in 95 m, where the paper's left turn and straight takes 224 m.
    const Pose dump{0.0, 0.0, heading_from_bearing_rad(270.0)};
    const Pose from{-40.0, -40.0, heading_from_bearing_rad(315.0)};
    const TurntableEntry exact = turntable_entry_exact(from, dump, kR, WordSet::All);
    const TurntableEntry paper = turntable_entry_paper(from, dump, kR, WordSet::All);
    CHECK(paper.rule_case == "direct");
    CHECK(exact.rule_case == "arc-arc");
    CHECK(exact.path.form() == "LR");
    CHECK(exact.path.length_m() < paper.path.length_m() - 100.0);
    CHECK(exact.path.length_m() == doctest::Approx(dense_search_m(from, dump, WordSet::All, 360)).epsilon(1e-9));
    // The same path under the paper's word set: LR is LSR with no straight.
    CHECK(turntable_entry_exact(from, dump, kR, WordSet::Paper).path.length_m() ==
          doctest::Approx(exact.path.length_m()));
}

TEST_CASE("the entry rule setting picks the rule") {
    Rng rng(63);
    for (int i = 0; i < 200; ++i) {
        const Pose from = rng.pose(150.0), dump = rng.pose(150.0);
        CHECK(turntable_entry(from, dump, kR, WordSet::All, TurntableEntryRule::Paper).path.length_m() ==
              turntable_entry_paper(from, dump, kR, WordSet::All).path.length_m());
        CHECK(turntable_entry(from, dump, kR, WordSet::All, TurntableEntryRule::Exact).path.length_m() ==
              turntable_entry_exact(from, dump, kR, WordSet::All).path.length_m());
    }
}
