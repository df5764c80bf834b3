#include "haulpath/approach/reverse_search_edge_walk.h"

#include <algorithm>
#include <array>

#include "haulpath/approach/reverse_search_edge.h"
#include "haulpath/geom/golden_section.h"

namespace haulpath {
namespace {

// Each edge is sampled every 2 degrees of the reverse arc; bisection and
// golden-section steps close in to this turn.
constexpr int kSteps = 180;
constexpr double kStepRad = kTwoPi / kSteps;
constexpr double kTolRad = 1e-8;
// Bisections halve an arc of at most a turn: 30 steps reach kTolRad; the cap
// only guards against a comparison that never settles.
constexpr int kMaxArcBisectionSteps = 100;
// How far above the two-arc path's value the true one may come (rounding).
constexpr double kMatchTol = 1e-9;

// A point of an edge at reverse turn `arc_rad`: the margins of what makes it
// usable (each at least zero where it is), the forward path's two arcs, and
// the objective, INFINITY where the point is unusable or over the budget.
struct Sample {
    double arc_rad = 0.0;
    double straight_m = NAN;
    bool usable = false;
    // The circles' room to touch, the straight's two limits, the reverse's.
    std::array<double, 4> margins{};
    ArcArcEdge::TwoArcs arcs;
    double value = INFINITY;
};

// Whether an arc of the forward path passed a full turn between two samples.
bool wrapped(double a_rad, double b_rad) { return std::abs(a_rad - b_rad) > kPi; }

class EdgeWalk {
public:
    EdgeWalk(const ArcArcEdge& edge, Steer side, int branch, double r, const ReverseObjective& objective,
             const EdgeWalkBounds& bounds, const std::function<double(const ReverseShape&)>& try_shape)
        : edge_(edge), side_(side), branch_(branch), r_(r), objective_(objective), bounds_(bounds),
          try_shape_(try_shape) {}

    void run() {
        // Beyond the budget (or the maximum length) at the shortest straight,
        // nothing can be usable and better: the samples stop there.
        const double arc_hi = std::fmin(
            kTwoPi, (std::fmin(bounds_.budget_m, bounds_.max_length_m) - bounds_.min_straight_m) / r_);
        if (!(arc_hi >= 0.0)) return;
        const int steps = std::min(kSteps, static_cast<int>(arc_hi / kStepRad));
        std::array<Sample, kSteps + 2> samples;
        int count = 0;
        for (int i = 0; i <= steps; ++i) samples[idx(count++)] = sample(i * kStepRad, turns()[idx(i)]);
        if (arc_hi > samples[idx(count - 1)].arc_rad) samples[idx(count++)] = sample(arc_hi);

        for (int i = 0; i + 1 < count; ++i) between(samples[idx(i)], samples[idx(i + 1)]);
        for (int i = 0; i < count; ++i) {
            const Sample& here = samples[idx(i)];
            if (!std::isfinite(here.value)) continue;
            const Sample& before = i > 0 ? samples[idx(i - 1)] : here;
            const Sample& after = i + 1 < count ? samples[idx(i + 1)] : here;
            if (before.value < here.value || (&after != &here && after.value <= here.value)) continue;
            follow(here, before, after);
        }
    }

private:
    static std::size_t idx(int i) { return static_cast<std::size_t>(i); }

    static const std::array<SinCos, kSteps + 1>& turns() {
        static const std::array<SinCos, kSteps + 1> table = [] {
            std::array<SinCos, kSteps + 1> t{};
            for (int i = 0; i <= kSteps; ++i) t[idx(i)] = fast_sincos(i * kStepRad);
            return t;
        }();
        return table;
    }

    Sample sample(double arc_rad, SinCos turn) const {
        Sample out;
        out.arc_rad = arc_rad;
        out.straight_m = edge_.straight_m(turn.cos, turn.sin, branch_);
        const double reverse_m = arc_rad * r_ + out.straight_m;
        out.margins = {edge_.room_m2(turn.cos), out.straight_m - bounds_.min_straight_m,
                       bounds_.max_straight_m - out.straight_m, bounds_.max_length_m - reverse_m};
        out.usable = std::all_of(out.margins.begin(), out.margins.end(), [](double m) { return m >= 0.0; });
        if (!out.usable) return out;
        out.arcs = edge_.forward(turn.cos, turn.sin, out.straight_m);
        if (reverse_m <= bounds_.budget_m) out.value = objective_(edge_.forward_m(out.arcs), reverse_m);
        return out;
    }
    Sample sample(double arc_rad) const { return sample(arc_rad, fast_sincos(arc_rad)); }

    // What lies between two neighbouring samples: a jump, a stretch's end, or
    // a stretch too short to hold a sample.
    void between(const Sample& a, const Sample& b) {
        if (a.usable && b.usable) {
            if (jumps(a, b)) jump(a, b);
        } else if (a.usable || b.usable) {
            const Sample& inside = a.usable ? a : b;
            const Sample end = stretch_end(inside, a.usable ? b : a);
            candidate(end, inside);
            if (jumps(inside, end)) jump(inside, end);
        } else {
            hidden_stretch(a, b);
        }
    }

    static bool jumps(const Sample& a, const Sample& b) {
        return wrapped(a.arcs.first_rad, b.arcs.first_rad) || wrapped(a.arcs.last_rad, b.arcs.last_rad);
    }

    // Bisection to a jump; the side where the wrapping arc is short is the low one.
    void jump(Sample a, Sample b) {
        const Sample a_side = a, b_side = b;
        const bool first = wrapped(a.arcs.first_rad, b.arcs.first_rad);
        for (int step = 0; step < kMaxArcBisectionSteps && std::abs(b.arc_rad - a.arc_rad) > kTolRad; ++step) {
            const Sample mid = sample(0.5 * (a.arc_rad + b.arc_rad));
            if (!mid.usable) return;  // a stretch's end lies between as well: not a plain jump
            (jumps(a, mid) ? b : a) = mid;
        }
        const auto turn = [&](const Sample& s) { return first ? s.arcs.first_rad : s.arcs.last_rad; };
        const bool low_is_a = turn(a) < turn(b);
        candidate(low_is_a ? a : b, low_is_a ? a_side : b_side);
    }

    // The last usable point between a usable sample and an unusable one.
    Sample stretch_end(Sample usable, Sample unusable) const {
        for (int step = 0; step < kMaxArcBisectionSteps && std::abs(unusable.arc_rad - usable.arc_rad) > kTolRad;
             ++step) {
            const Sample mid = sample(0.5 * (usable.arc_rad + unusable.arc_rad));
            (mid.usable ? usable : unusable) = mid;
        }
        return usable;
    }

    // Two unusable samples can hold a usable stretch between them: one limit
    // holds on one side, another on the other (the straight long enough only
    // where the reverse is too long). Where a margin changes sign, its crossing
    // is found by bisection; if the crossing is usable, the stretch around it
    // is followed.
    void hidden_stretch(const Sample& a, const Sample& b) {
        for (std::size_t m = 0; m < a.margins.size(); ++m) {
            if ((a.margins[m] >= 0.0) == (b.margins[m] >= 0.0)) continue;  // false for NaN: no crossing to find
            Sample held = a.margins[m] >= 0.0 ? a : b;
            Sample broken = a.margins[m] >= 0.0 ? b : a;
            for (int step = 0; step < kMaxArcBisectionSteps && std::abs(held.arc_rad - broken.arc_rad) > kTolRad;
                 ++step) {
                const Sample mid = sample(0.5 * (held.arc_rad + broken.arc_rad));
                (mid.margins[m] >= 0.0 ? held : broken) = mid;
            }
            if (held.usable && std::isfinite(held.value)) follow(held, a, b);
        }
    }

    // A minimum followed between its neighbours: golden-section steps within
    // the usable stretch (its ends, where a neighbour is unusable, by
    // bisection), each end tried as well.
    void follow(const Sample& here, const Sample& before, const Sample& after) {
        const Sample lo = before.usable ? before : stretch_end(here, before);
        const Sample hi = after.usable ? after : stretch_end(here, after);
        candidate(lo, here);
        candidate(hi, here);
        for (const Sample* end : {&lo, &hi})
            if (jumps(here, *end)) jump(here, *end);
        const auto at = [this](double arc_rad) { return sample(arc_rad); };
        candidate(golden_section(at, lo.arc_rad, hi.arc_rad, kTolRad, here), here);
    }

    // The true shortest forward path decides. It is never longer than the
    // two-arc one, except a hair from a jump, where rounding can land it on
    // the far side: the point then steps back towards `inner`, a sample on
    // its own side.
    void candidate(const Sample& at, const Sample& inner) {
        if (!at.usable || !std::isfinite(at.value)) return;
        Sample point = at;
        for (double back_rad = kTolRad;; back_rad *= 10.0) {
            const double value = try_shape_({side_, point.arc_rad, point.straight_m});
            if (value <= point.value + kMatchTol || back_rad > std::abs(inner.arc_rad - at.arc_rad)) return;
            point = sample(at.arc_rad + std::copysign(back_rad, inner.arc_rad - at.arc_rad));
            if (!point.usable || !std::isfinite(point.value)) return;
        }
    }

    const ArcArcEdge& edge_;
    Steer side_;
    int branch_;
    double r_;
    const ReverseObjective& objective_;
    const EdgeWalkBounds& bounds_;
    const std::function<double(const ReverseShape&)>& try_shape_;
};

}  // namespace

void walk_arc_arc_edges(const Pose& from, const Pose& dump, double turning_radius_m,
                        const ReverseObjective& objective, const EdgeWalkBounds& bounds,
                        const std::function<double(const ReverseShape&)>& try_shape) {
    for (Steer side : {Steer::Left, Steer::Right}) {
        const ArcArcEdge edge(from, dump, turning_radius_m, side);
        for (int branch : {1, -1}) EdgeWalk(edge, side, branch, turning_radius_m, objective, bounds, try_shape).run();
    }
}

}  // namespace haulpath
