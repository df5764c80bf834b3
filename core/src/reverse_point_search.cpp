// Search over the reverse point's free parameters: the reverse arc's hand and
// turn, and the straight's length. The objective is not smooth (the shortest
// Dubins path to the cusp changes word, and can jump, as the cusp moves), so a
// coarse scan finds the basins and Nelder-Mead steps refine the best few.
#include "haulpath/reverse_point_search.h"

#include <algorithm>
#include <array>

#include "haulpath/arc_arc_edge.h"

namespace haulpath {
namespace {

// The coarse scan: the arc in 5 degree steps, the straight in eighths of a radius.
constexpr double kArcStepRad = 5.0 * kPi / 180.0;
constexpr int kScanArcSteps = 72;  // a full turn
constexpr double kStraightStepRadii = 0.125;
// A straight this much longer than the minimum (a full turning circle) is never
// what a driver does; with Table 1's speeds the pruning below stops far sooner.
constexpr double kMaxExtraStraightRadii = kTwoPi;
// Refinement ends when the simplex is this small (first roughly, for every
// basin, then finely, for the best), or after this many steps.
constexpr double kRoughTolM = 0.05;
constexpr double kSimplexTolM = 1e-3;
constexpr int kMaxSimplexSteps = 60;
constexpr double kRestartStepFraction = 0.25;
// The arc-arc edges are sampled at every degree of the reverse arc, and each
// sampled minimum is followed to this turn.
constexpr int kEdgeSteps = 360;
constexpr double kEdgeStepRad = kTwoPi / kEdgeSteps;
constexpr double kEdgeTolRad = 1e-8;
// How far above the two-arc path's value the true one may come (rounding).
constexpr double kEdgeMatchTol = 1e-9;
// Basins refined: the best scan cells that are not neighbours of each other.
constexpr std::size_t kRefined = 3;
constexpr std::size_t kKeptCells = 8;

struct Cell {
    double value = INFINITY;
    ReverseShape shape;
    int arc_step = 0;
    int straight_step = 0;
};

bool neighbours(const Cell& a, const Cell& b) {
    return a.shape.side == b.shape.side && std::abs(a.arc_step - b.arc_step) <= 1 &&
           std::abs(a.straight_step - b.straight_step) <= 1;
}

class Search {
public:
    Search(const Pose& from, const Pose& dump, double r, WordSet words, const ApproachObjective& objective,
           const ReverseLimits& limits)
        : from_(from), dump_(dump), r_(r), words_(words), objective_(objective), limits_(limits),
          straight_hi_m_(std::fmin(limits.min_straight_m + kMaxExtraStraightRadii * r, limits.max_length_m)),
          inbound_floor_(objective.inbound(0.0)), exit_(direction(dump.heading_rad)) {}

    void scan() {
        const double step_m = kStraightStepRadii * r_;
        for (int j = 0;; ++j) {
            const double s = limits_.min_straight_m + j * step_m;
            if (s > straight_hi_m_) break;
            // Reversing costs more the longer it is, and the inbound costs at
            // least its fixed part: once that alone reaches the best, every
            // longer reverse is worse.
            if (objective_.reverse(s) + inbound_floor_ >= best_value_) break;
            for (int i = 0;; ++i) {
                const double arc_rad = i * kArcStepRad;
                if (i > kScanArcSteps || arc_rad > arc_hi_rad(s)) break;
                const double reverse_cost = objective_.reverse(arc_rad * r_ + s);
                if (reverse_cost + inbound_floor_ >= best_value_) break;
                for (Steer side : {Steer::Left, Steer::Right}) {
                    if (i == 0 && side == Steer::Right) continue;  // no arc: one shape, not two
                    const ReverseShape shape{side, arc_rad, s};
                    const Pose cusp = scan_cusp(shape, i);
                    // The forward path is at least as long as the straight line to the cusp.
                    const double straight_line_m = norm(cusp.position() - from_.position());
                    if (reverse_cost + objective_.inbound(straight_line_m) >= best_value_) continue;
                    keep({evaluate_at(shape, cusp), shape, i, j});
                }
            }
        }
    }

    // Each hand's arc-arc edge, both branches: a sampled minimum is followed by
    // golden-section steps between its neighbours, and where a neighbour lies
    // off the edge's usable stretch (the straight too short or too long, the
    // reverse too long, the circles unable to touch), by bisection to the
    // stretch's end, where the minimum often is.
    void walk_edges() {
        for (Steer side : {Steer::Left, Steer::Right}) {
            const ArcArcEdge edge(from_, dump_, r_, side);
            for (int branch : {1, -1}) walk_edge(edge, side, branch);
        }
    }

    // The domain's far corners, where the longest arc the maximum length allows
    // meets the shortest straight: the scan's steps stop short of them.
    void try_corners() {
        const double arc_rad = arc_hi_rad(limits_.min_straight_m);
        if (!std::isfinite(limits_.max_length_m) || arc_rad >= kTwoPi) return;
        for (Steer side : {Steer::Left, Steer::Right}) evaluate({side, arc_rad, limits_.min_straight_m});
    }

    // A shape from elsewhere (the paper's reverse point), refined like a scan cell.
    void add_seed(const ReverseShape& shape) {
        if (shape.straight_m < limits_.min_straight_m || shape.length_m(r_) > limits_.max_length_m) return;
        seed_ = Cell{evaluate(shape), shape, -10, -10};
    }

    void refine() {
        std::array<Cell, kRefined + 1> chosen{};
        std::size_t count = 0;
        for (std::size_t k = 0; k < kept_count_ && count < kRefined; ++k) {
            const bool near_chosen = std::any_of(chosen.begin(), chosen.begin() + static_cast<long>(count),
                                                 [&](const Cell& c) { return neighbours(c, kept_[k]); });
            if (!near_chosen) chosen[count++] = kept_[k];
        }
        // The seed has been evaluated, which is all the guarantee needs; it is
        // refined only when the scan found nothing better.
        if (seed_ && (count == 0 || seed_->value < chosen[0].value)) chosen[count++] = *seed_;
        // Each basin is first followed roughly; only the best is then polished.
        bool any = false;
        Point best_rough;
        Steer best_side = Steer::Left;
        for (std::size_t k = 0; k < count; ++k) {
            if (corner_is_local_minimum(chosen[k])) continue;
            const Steer side = chosen[k].shape.side;
            Point start = clamped(chosen[k].shape.arc_rad * r_, chosen[k].shape.straight_m);
            start.value = chosen[k].value;
            const Point rough = nelder_mead(side, start, first_step_m(), kRoughTolM);
            if (!any || rough.value < best_rough.value) {
                best_rough = rough;
                best_side = side;
                any = true;
            }
        }
        // A fresh, smaller simplex: one squeezed against a limit of the domain
        // can stall short of the minimum.
        if (any) nelder_mead(best_side, best_rough, kRestartStepFraction * first_step_m(), kSimplexTolM);
    }

    bool found() const { return std::isfinite(best_value_); }
    const ReverseShape& best() const { return best_shape_; }

private:
    // A point of an edge at reverse turn `arc_rad`: the objective from the
    // two-arc forward path, INFINITY where the edge is unusable and where the
    // reverse alone already costs more than the best (no minimum lies there);
    // and the margins of what makes it usable, each at least zero where it is.
    struct EdgeSample {
        double arc_rad = 0.0;
        double straight_m = NAN;
        double value = INFINITY;
        bool usable = false;
        // The circles' room to touch, and the straight's and reverse's limits.
        std::array<double, 4> margins{};
    };
    EdgeSample edge_sample(const ArcArcEdge& edge, int branch, double arc_rad, SinCos turn) const {
        EdgeSample out;
        out.arc_rad = arc_rad;
        out.straight_m = edge.straight_m(turn.cos, turn.sin, branch);
        const double reverse_m = arc_rad * r_ + out.straight_m;
        out.margins = {edge.room_m2(turn.cos), out.straight_m - limits_.min_straight_m, straight_hi_m_ - out.straight_m,
                       limits_.max_length_m - reverse_m};
        out.usable = std::all_of(out.margins.begin(), out.margins.end(), [](double m) { return m >= 0.0; });
        if (!out.usable) return out;
        const double reverse_cost = objective_.reverse(reverse_m);
        if (reverse_cost + inbound_floor_ >= best_value_) return out;
        out.value = reverse_cost + objective_.inbound(edge.forward_m(turn.cos, turn.sin, out.straight_m));
        return out;
    }
    EdgeSample edge_sample(const ArcArcEdge& edge, int branch, double arc_rad) const {
        return edge_sample(edge, branch, arc_rad, fast_sincos(arc_rad));
    }

    void walk_edge(const ArcArcEdge& edge, Steer side, int branch) {
        const double arc_hi = arc_hi_rad(limits_.min_straight_m);
        const int steps = std::min(kEdgeSteps, static_cast<int>(arc_hi / kEdgeStepRad));
        std::array<EdgeSample, kEdgeSteps + 2> samples;
        int count = 0;
        for (int i = 0; i <= steps; ++i) {
            samples[static_cast<std::size_t>(count++)] =
                edge_sample(edge, branch, i * kEdgeStepRad, edge_turns()[static_cast<std::size_t>(i)]);
        }
        if (arc_hi > samples[static_cast<std::size_t>(count - 1)].arc_rad)
            samples[static_cast<std::size_t>(count++)] = edge_sample(edge, branch, arc_hi);
        for (int i = 0; i < count; ++i) {
            const EdgeSample& here = samples[static_cast<std::size_t>(i)];
            const EdgeSample* before = i > 0 ? &samples[static_cast<std::size_t>(i - 1)] : nullptr;
            const EdgeSample* after = i + 1 < count ? &samples[static_cast<std::size_t>(i + 1)] : nullptr;
            if (after && !here.usable && !after->usable) find_hidden_stretch(edge, side, branch, here, *after);
            if (!std::isfinite(here.value)) continue;
            if ((before && before->value < here.value) || (after && after->value <= here.value)) continue;
            follow(edge, side, branch, here, before ? *before : here, after ? *after : here);
        }
    }

    // A sampled minimum, followed between its neighbours: by golden-section
    // steps, and where a neighbour is unusable, by bisection to the usable
    // stretch's end, where the minimum often is.
    void follow(const ArcArcEdge& edge, Steer side, int branch, const EdgeSample& here, const EdgeSample& before,
                const EdgeSample& after) {
        const EdgeSample lo = before.usable ? before : stretch_end(edge, branch, here, before);
        const EdgeSample hi = after.usable ? after : stretch_end(edge, branch, here, after);
        for (const EdgeSample* end : {&lo, &hi}) {
            if (std::isfinite(end->value)) evaluate_edge(edge, side, branch, *end, here);
        }
        evaluate_edge(edge, side, branch, golden(edge, branch, lo.arc_rad, hi.arc_rad, here), here);
    }

    // Two unusable samples can hold a usable stretch between them, too short
    // for the samples to see: one limit holds on one side, another on the
    // other (the straight long enough only where the reverse is too long).
    // Where a margin changes sign, its crossing is found by bisection; if the
    // crossing is usable, the stretch around it is followed.
    void find_hidden_stretch(const ArcArcEdge& edge, Steer side, int branch, const EdgeSample& a,
                             const EdgeSample& b) {
        for (std::size_t m = 0; m < a.margins.size(); ++m) {
            if (!((a.margins[m] < 0.0 && b.margins[m] >= 0.0) || (a.margins[m] >= 0.0 && b.margins[m] < 0.0)))
                continue;
            EdgeSample held = a.margins[m] >= 0.0 ? a : b;
            EdgeSample broken = a.margins[m] >= 0.0 ? b : a;
            while (std::abs(held.arc_rad - broken.arc_rad) > kEdgeTolRad) {
                const EdgeSample mid = edge_sample(edge, branch, 0.5 * (held.arc_rad + broken.arc_rad));
                (mid.margins[m] >= 0.0 ? held : broken) = mid;
            }
            if (held.usable && std::isfinite(held.value)) follow(edge, side, branch, held, a, b);
        }
    }

    // The last usable point between a usable sample and an unusable one.
    EdgeSample stretch_end(const ArcArcEdge& edge, int branch, EdgeSample usable, EdgeSample unusable) const {
        while (std::abs(unusable.arc_rad - usable.arc_rad) > kEdgeTolRad) {
            const EdgeSample mid = edge_sample(edge, branch, 0.5 * (usable.arc_rad + unusable.arc_rad));
            (mid.usable ? usable : unusable) = mid;
        }
        return usable;
    }

    // Golden-section search on [lo, hi], returning the best point seen (never
    // worse than `start`): the edge's objective may jump where the first arc
    // passes a full turn, and the search then closes on the jump from below.
    EdgeSample golden(const ArcArcEdge& edge, int branch, double lo, double hi, const EdgeSample& start) const {
        constexpr double kInvPhi = 0.6180339887498949;
        EdgeSample best = start;
        double a = lo, b = hi;
        double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
        EdgeSample f1 = edge_sample(edge, branch, x1), f2 = edge_sample(edge, branch, x2);
        while (b - a > kEdgeTolRad) {
            if (f1.value < f2.value) {
                b = x2;
                x2 = x1;
                f2 = f1;
                x1 = b - kInvPhi * (b - a);
                f1 = edge_sample(edge, branch, x1);
            } else {
                a = x1;
                x1 = x2;
                f1 = f2;
                x2 = a + kInvPhi * (b - a);
                f2 = edge_sample(edge, branch, x2);
            }
            for (const EdgeSample* f : {&f1, &f2})
                if (f->value < best.value) best = *f;
        }
        return best;
    }

    // The true shortest forward path at an edge point decides. It is never
    // longer than the two-arc one, except a hair from a jump (the first arc
    // passing a full turn), where rounding can land it on the far side: the
    // point then steps back towards `inner`, the sample it was followed from.
    void evaluate_edge(const ArcArcEdge& edge, Steer side, int branch, const EdgeSample& at, const EdgeSample& inner) {
        if (!at.usable) return;
        EdgeSample point = at;
        for (double back_rad = kEdgeTolRad;; back_rad *= 10.0) {
            const double value = evaluate({side, point.arc_rad, point.straight_m});
            if (value <= point.value + kEdgeMatchTol || back_rad > std::abs(inner.arc_rad - at.arc_rad)) return;
            point = edge_sample(edge, branch, at.arc_rad + std::copysign(back_rad, inner.arc_rad - at.arc_rad));
            if (!point.usable) return;
        }
    }

    static const std::array<SinCos, kEdgeSteps + 1>& edge_turns() {
        static const std::array<SinCos, kEdgeSteps + 1> table = [] {
            std::array<SinCos, kEdgeSteps + 1> t{};
            for (int i = 0; i <= kEdgeSteps; ++i) t[static_cast<std::size_t>(i)] = fast_sincos(i * kEdgeStepRad);
            return t;
        }();
        return table;
    }

    // reverse_shape_cusp for a scan cell, with the arc's sine and cosine from
    // a table: the scan visits many more cells than it evaluates.
    Pose scan_cusp(const ReverseShape& shape, int arc_step) const {
        const SinCos& turn = scan_turns()[static_cast<std::size_t>(arc_step)];
        const double k = shape.side == Steer::Left ? 1.0 : -1.0;
        const Vec2 centre = dump_.position() + shape.straight_m * exit_ + (k * r_) * perp(exit_);
        // The exit direction turned by k * arc.
        const Vec2 facing{exit_.x_m * turn.cos - k * exit_.y_m * turn.sin, k * exit_.x_m * turn.sin + exit_.y_m * turn.cos};
        const Vec2 at = centre - (k * r_) * perp(facing);
        return {at.x_m, at.y_m, wrap_two_pi(dump_.heading_rad + k * shape.arc_rad)};
    }

    static const std::array<SinCos, kScanArcSteps + 1>& scan_turns() {
        static const std::array<SinCos, kScanArcSteps + 1> table = [] {
            std::array<SinCos, kScanArcSteps + 1> t{};
            for (int i = 0; i <= kScanArcSteps; ++i) t[static_cast<std::size_t>(i)] = fast_sincos(i * kArcStepRad);
            return t;
        }();
        return table;
    }

    double arc_hi_rad(double straight_m) const {
        return std::fmin(kTwoPi, (limits_.max_length_m - straight_m) / r_);
    }

    double evaluate_at(const ReverseShape& shape, const Pose& cusp) {
        const double forward_m = dubins_shortest_length_m(from_, cusp, r_, words_);
        const double value = objective_(forward_m, shape.length_m(r_));
        if (value < best_value_) {
            best_value_ = value;
            best_shape_ = shape;
        }
        return value;
    }
    double evaluate(const ReverseShape& shape) { return evaluate_at(shape, reverse_shape_cusp(dump_, r_, shape)); }

    // The best scan cells, best first.
    void keep(const Cell& cell) {
        if (kept_count_ == kKeptCells && cell.value >= kept_[kKeptCells - 1].value) return;
        std::size_t at = std::min(kept_count_, kKeptCells - 1);
        while (at > 0 && kept_[at - 1].value > cell.value) {
            kept_[at] = kept_[at - 1];
            --at;
        }
        kept_[at] = cell;
        kept_count_ = std::min(kept_count_ + 1, kKeptCells);
    }

    // Most often the best reverse is the shortest allowed: no arc and the
    // minimum straight, a corner of the domain. When the objective rises from
    // the corner along both edges, both a hair away and half a scan step away,
    // the corner is taken as it is.
    bool corner_is_local_minimum(const Cell& cell) {
        if (cell.shape.arc_rad != 0.0 || cell.shape.straight_m != limits_.min_straight_m) return false;
        const double s = limits_.min_straight_m;
        for (double step_m : {kSimplexTolM, 0.5 * kStraightStepRadii * r_}) {
            if (s + step_m > straight_hi_m_ || step_m > arc_hi_rad(s) * r_) return false;
            for (Steer side : {Steer::Left, Steer::Right}) {
                if (evaluate({side, step_m / r_, s}) < cell.value) return false;
            }
            if (evaluate({Steer::Left, 0.0, s + step_m}) < cell.value) return false;
        }
        return true;
    }

    // A point of the search in metres, (arc length, straight), moved into the
    // domain: the straight within its range, then the arc within the turn and
    // the maximum length.
    struct Point {
        double arc_m = 0.0;
        double straight_m = 0.0;
        double value = INFINITY;
    };
    Point clamped(double arc_m, double straight_m) const {
        Point p;
        p.straight_m = std::fmin(std::fmax(straight_m, limits_.min_straight_m), straight_hi_m_);
        p.arc_m = std::fmin(std::fmax(arc_m, 0.0), arc_hi_rad(p.straight_m) * r_);
        return p;
    }
    void evaluate_point(Point& p, Steer side) { p.value = evaluate({side, p.arc_m / r_, p.straight_m}); }

    double first_step_m() const { return 0.5 * std::fmin(kArcStepRad * r_, kStraightStepRadii * r_); }

    // Nelder-Mead on (arc length, straight), both in metres so that one
    // tolerance fits both: the valleys of the objective run diagonally (a longer
    // straight trades against a shorter arc), which searches along one
    // parameter at a time follow only slowly. Returns the best vertex.
    Point nelder_mead(Steer side, const Point& start, double step_m, double tol_m) {
        std::array<Point, 3> simplex{};
        simplex[0] = start;
        // The first steps go into the domain, away from the limits the cell may sit on.
        const double arc_dir = simplex[0].arc_m + step_m <= arc_hi_rad(simplex[0].straight_m) * r_ ? 1.0 : -1.0;
        const double straight_dir = simplex[0].straight_m + step_m <= straight_hi_m_ ? 1.0 : -1.0;
        simplex[1] = clamped(simplex[0].arc_m + arc_dir * step_m, simplex[0].straight_m);
        simplex[2] = clamped(simplex[0].arc_m, simplex[0].straight_m + straight_dir * step_m);
        evaluate_point(simplex[1], side);
        evaluate_point(simplex[2], side);
        const auto by_value = [](const Point& a, const Point& b) { return a.value < b.value; };
        for (int iteration = 0; iteration < kMaxSimplexSteps; ++iteration) {
            std::sort(simplex.begin(), simplex.end(), by_value);
            const double size_m = std::fmax(norm({simplex[1].arc_m - simplex[0].arc_m,
                                                  simplex[1].straight_m - simplex[0].straight_m}),
                                            norm({simplex[2].arc_m - simplex[0].arc_m,
                                                  simplex[2].straight_m - simplex[0].straight_m}));
            if (size_m < tol_m) break;
            const double mid_arc = 0.5 * (simplex[0].arc_m + simplex[1].arc_m);
            const double mid_straight = 0.5 * (simplex[0].straight_m + simplex[1].straight_m);
            const auto along = [&](double t) {
                Point p = clamped(mid_arc + t * (simplex[2].arc_m - mid_arc),
                                  mid_straight + t * (simplex[2].straight_m - mid_straight));
                evaluate_point(p, side);
                return p;
            };
            const Point reflected = along(-1.0);
            if (reflected.value < simplex[0].value) {
                const Point expanded = along(-2.0);
                simplex[2] = expanded.value < reflected.value ? expanded : reflected;
            } else if (reflected.value < simplex[1].value) {
                simplex[2] = reflected;
            } else {
                const Point contracted = reflected.value < simplex[2].value ? along(-0.5) : along(0.5);
                if (contracted.value < std::fmin(reflected.value, simplex[2].value)) {
                    simplex[2] = contracted;
                } else {
                    // Shrink towards the best point.
                    for (std::size_t k = 1; k < 3; ++k) {
                        simplex[k] = clamped(0.5 * (simplex[0].arc_m + simplex[k].arc_m),
                                             0.5 * (simplex[0].straight_m + simplex[k].straight_m));
                        evaluate_point(simplex[k], side);
                    }
                }
            }
        }
        return *std::min_element(simplex.begin(), simplex.end(), by_value);
    }

    const Pose& from_;
    const Pose& dump_;
    double r_;
    WordSet words_;
    const ApproachObjective& objective_;
    ReverseLimits limits_;
    double straight_hi_m_;
    double inbound_floor_;
    Vec2 exit_;

    double best_value_ = INFINITY;
    ReverseShape best_shape_;
    std::array<Cell, kKeptCells> kept_{};
    std::size_t kept_count_ = 0;
    std::optional<Cell> seed_;
};

}  // namespace

Pose reverse_shape_cusp(const Pose& dump, double turning_radius_m, const ReverseShape& shape) {
    const Vec2 e = direction(dump.heading_rad);
    const Vec2 q = dump.position() + shape.straight_m * e;
    // Driving forward on an arc of hand k (+1 left) turns the heading by k*arc
    // about the centre on the truck's k side.
    const double k = shape.side == Steer::Left ? 1.0 : -1.0;
    const Vec2 centre = q + (k * turning_radius_m) * perp(e);
    const double heading_rad = dump.heading_rad + k * shape.arc_rad;
    const Vec2 at = centre - (k * turning_radius_m) * perp(direction(heading_rad));
    return {at.x_m, at.y_m, wrap_two_pi(heading_rad)};
}

ReverseApproach reverse_approach_shaped(const Pose& from, const Pose& dump, double turning_radius_m,
                                        WordSet words, const ReverseShape& shape) {
    ReverseApproach out;
    out.reverse_point = reverse_shape_cusp(dump, turning_radius_m, shape);
    out.forward = dubins_shortest_path(from, out.reverse_point, turning_radius_m, words);
    out.reverse.start = out.reverse_point;
    out.reverse.turning_radius_m = turning_radius_m;
    out.reverse.push(shape.side, Gear::Reverse, shape.arc_rad * turning_radius_m);
    out.reverse.push(Steer::Straight, Gear::Reverse, shape.straight_m);
    return out;
}

std::optional<ReverseShape> search_reverse_shape(const Pose& from, const Pose& dump, double turning_radius_m,
                                                 WordSet words, const ApproachObjective& objective,
                                                 const ReverseLimits& limits,
                                                 const std::optional<ReverseShape>& seed) {
    if (limits.max_length_m < limits.min_straight_m) return std::nullopt;
    Search search(from, dump, turning_radius_m, words, objective, limits);
    // The seed first: a good early best lets the scan prune more.
    if (seed) search.add_seed(*seed);
    search.scan();
    search.try_corners();
    search.walk_edges();
    search.refine();
    if (!search.found()) return std::nullopt;
    return search.best();
}

}  // namespace haulpath
