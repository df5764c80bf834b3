#include "haulpath/curves/one_cusp.h"

#include <optional>

#include "dubins_oracle.h"
#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

constexpr ReverseForm kForms[] = {ReverseForm::LSL_R, ReverseForm::LSR_L, ReverseForm::RSL_R,
                                  ReverseForm::RSR_L, ReverseForm::LR_L,  ReverseForm::RL_R};

double total_m(const ReverseApproach& a) { return a.forward.length_m() + a.reverse.length_m(); }

Steer opposite(Steer s) { return s == Steer::Left ? Steer::Right : Steer::Left; }

// Brute force over the reverse arc's turn phi: drive forward out of the dump on
// the reverse arc's circle to find the cusp, then ask whether the rest of the
// form can reach it from the start. Uses only `advance`.
std::optional<double> brute_form_m(const Pose& from, const Pose& dump, double r, ReverseForm form) {
    const bool csc = form != ReverseForm::LR_L && form != ReverseForm::RL_R;
    const Steer x = (form == ReverseForm::LSL_R || form == ReverseForm::LSR_L || form == ReverseForm::LR_L)
                        ? Steer::Left : Steer::Right;
    const Steer z = csc ? ((form == ReverseForm::LSL_R || form == ReverseForm::RSL_R) ? Steer::Right : Steer::Left)
                        : x;
    const Steer y = opposite(z);
    std::optional<double> best;
    auto keep = [&](const Path& path, double length_m) {
        if (position_error_m(path.end_pose(), dump) > 1e-5 || heading_error_rad(path.end_pose(), dump) > 1e-7) return;
        if (!best || length_m < *best) best = length_m;
    };
    const Vec2 start_centre = from.position() + (side_sign(x) * r) * perp(direction(from.heading_rad));
    auto build = [&](double phi, double& gap, Path* out) {
        phi = std::fmax(phi, 0.0);
        const Pose cusp = drive(dump, z, phi * r, r);
        if (csc) {
            const Pose before_quarter = drive(cusp, y, kHalfPi * r, r, Gear::Reverse);
            const double t = arc_turn(x, from.heading_rad, before_quarter.heading_rad);
            const Pose p1 = drive(from, x, t * r, r);
            const Vec2 dir = direction(before_quarter.heading_rad);
            gap = cross(dir, before_quarter.position() - p1.position());
            if (out) {
                const double s = dot(dir, before_quarter.position() - p1.position());
                if (s < -1e-9) return false;
                out->push(x, Gear::Forward, t * r);
                out->push(Steer::Straight, Gear::Forward, std::fmax(s, 0.0));
                out->push(y, Gear::Forward, kHalfPi * r);
            }
        } else {
            const Vec2 mid_centre = cusp.position() + (side_sign(y) * r) * perp(direction(cusp.heading_rad));
            gap = norm(mid_centre - start_centre) - 2.0 * r;
            if (out) {
                const Vec2 touch = 0.5 * (mid_centre + start_centre);
                const Vec2 radial = touch - start_centre;
                const Vec2 tangent = x == Steer::Left ? perp(radial) : -1.0 * perp(radial);
                const double h = std::atan2(tangent.y_m, tangent.x_m);
                out->push(x, Gear::Forward, arc_turn(x, from.heading_rad, h) * r);
                out->push(y, Gear::Forward, arc_turn(y, h, cusp.heading_rad) * r);
            }
        }
        if (out) out->push(z, Gear::Reverse, phi * r);
        return true;
    };
    auto gap_of = [&](double phi) {
        double gap = 0.0;
        build(phi, gap, nullptr);
        return gap;
    };
    for (double phi : scan_roots(gap_of, -1e-3, kTwoPi + 1e-3, 3600)) {
        Path path;
        path.start = from;
        path.turning_radius_m = r;
        double gap = 0.0;
        if (build(phi, gap, &path)) keep(path, path.length_m());
    }
    return best;
}

Pose mirrored(const Pose& p) { return {-p.x_m, p.y_m, wrap_two_pi(kPi - p.heading_rad)}; }

}  // namespace

TEST_CASE("every one-cusp form reaches the dump, facing the exit, reversing only after the cusp") {
    Rng rng(31);
    const double r = 28.4;
    int checked = 0;
    for (int i = 0; i < 3000; ++i) {
        const Pose a = rng.pose(150.0), d = rng.pose(150.0);
        for (ReverseForm form : kForms) {
            const std::optional<ReverseApproach> s = reverse_form(a, d, r, form);
            if (!s) continue;
            ++checked;
            CHECK_POSE_REACHED(s->forward.end_pose(), s->reverse_point);
            CHECK_POSE_REACHED(s->reverse.start, s->reverse_point);
            CHECK_POSE_REACHED(s->reverse.end_pose(), d);
            for (const Segment& seg : s->forward.segments) CHECK(seg.gear == Gear::Forward);
            REQUIRE(s->reverse.segments.size() <= 1);
            for (const Segment& seg : s->reverse.segments) CHECK(seg.gear == Gear::Reverse);
            if (form != ReverseForm::LR_L && form != ReverseForm::RL_R) {
                // The paper's rule: the arc before the cusp turns exactly 90 degrees.
                REQUIRE(!s->forward.segments.empty());
                CHECK(s->forward.segments.back().length_m == doctest::Approx(kHalfPi * r).epsilon(1e-12));
            }
        }
    }
    CHECK(checked > 12000);
}

TEST_CASE("forms read as the paper writes them, the reverse arc's side relative to the facing direction") {
    Rng rng(36);
    const double r = 20.0;
    int named = 0;
    for (int i = 0; i < 500; ++i) {
        const Pose a = rng.pose(150.0), d = rng.pose(150.0);
        for (ReverseForm form : kForms) {
            const std::optional<ReverseApproach> s = reverse_form(a, d, r, form);
            // Zero-length pieces drop out of a form; compare where there are none.
            if (!s || s->forward.segments.size() + s->reverse.segments.size() < (form == ReverseForm::LR_L || form == ReverseForm::RL_R ? 3u : 4u)) continue;
            ++named;
            CHECK(s->forward.form() + "|" + s->reverse.form() == reverse_form_name(form));
        }
    }
    CHECK(named > 2000);
}

TEST_CASE("each form is the one a brute-force search over the reverse arc's turn finds") {
    Rng rng(32);
    const double r = 28.4;
    int compared = 0;
    for (int i = 0; i < 400; ++i) {
        const Pose a = rng.pose(150.0), d = rng.pose(150.0);
        for (ReverseForm form : kForms) {
            const std::optional<ReverseApproach> s = reverse_form(a, d, r, form);
            const std::optional<double> brute = brute_form_m(a, d, r, form);
            CAPTURE(reverse_form_name(form));
            REQUIRE(s.has_value() == brute.has_value());
            if (!s) continue;
            ++compared;
            CHECK(std::fabs(total_m(*s) - *brute) < 1e-6);
        }
        // The rule takes the shortest form of its set.
        for (WordSet set : {WordSet::Paper, WordSet::All}) {
            const ReverseApproach rule = reverse_approach_paper(a, d, r, set);
            const int n = set == WordSet::All ? 6 : 4;
            std::optional<double> best;
            for (int f = 0; f < n; ++f) {
                const std::optional<double> b = brute_form_m(a, d, r, kForms[f]);
                if (b && (!best || *b < *best)) best = b;
            }
            if (best) CHECK(std::fabs(total_m(rule) - *best) < 1e-6);
        }
    }
    CHECK(compared > 1500);
}

TEST_CASE("an approach always exists, even from on top of the dump facing away") {
    const double r = 28.4;
    Rng rng(33);
    for (int i = 0; i < 2000; ++i) {
        const Pose d = rng.pose(50.0);
        const Pose a = i % 2 ? Pose{d.x_m, d.y_m, wrap_two_pi(d.heading_rad + kPi)}
                             : Pose{d.x_m + rng.uniform(-30, 30), d.y_m + rng.uniform(-30, 30), rng.uniform(0, kTwoPi)};
        for (WordSet set : {WordSet::Paper, WordSet::All}) {
            const ReverseApproach s = reverse_approach_paper(a, d, r, set);
            CHECK_POSE_REACHED(s.reverse.end_pose(), d);
            CHECK(std::isfinite(total_m(s)));
        }
    }
}

TEST_CASE("mirror symmetry: LSL|R mirrors to RSR|L with the same length") {
    Rng rng(34);
    const double r = 15.0;
    const std::pair<ReverseForm, ReverseForm> pairs[] = {{ReverseForm::LSL_R, ReverseForm::RSR_L},
                                                         {ReverseForm::LSR_L, ReverseForm::RSL_R},
                                                         {ReverseForm::LR_L, ReverseForm::RL_R}};
    for (int i = 0; i < 2000; ++i) {
        const Pose a = rng.pose(100.0), d = rng.pose(100.0);
        for (const auto& [f, g] : pairs) {
            const std::optional<ReverseApproach> s = reverse_form(a, d, r, f);
            const std::optional<ReverseApproach> m = reverse_form(mirrored(a), mirrored(d), r, g);
            REQUIRE(s.has_value() == m.has_value());
            if (s) CHECK(total_m(*s) == doctest::Approx(total_m(*m)).epsilon(1e-9));
        }
    }
}

TEST_CASE("a pinned reverse point: shortest forward to it, shortest in reverse from it") {
    Rng rng(35);
    const double r = 28.4;
    for (int i = 0; i < 2000; ++i) {
        const Pose a = rng.pose(150.0), d = rng.pose(150.0), k = rng.pose(150.0);
        const ReverseApproach s = reverse_approach_pinned(a, k, d, r, WordSet::All);
        CHECK_POSE_REACHED(s.forward.end_pose(), k);
        CHECK_POSE_REACHED(s.reverse.start, k);
        CHECK_POSE_REACHED(s.reverse.end_pose(), d);
        for (const Segment& seg : s.reverse.segments) CHECK(seg.gear == Gear::Reverse);
        CHECK(s.forward.length_m() == doctest::Approx(dubins_shortest_length_m(a, k, r, WordSet::All)));
        // Reversing from k to d is as long as driving forward from d to k.
        CHECK(s.reverse.length_m() == doctest::Approx(dubins_shortest_length_m(d, k, r, WordSet::All)));
    }
}
