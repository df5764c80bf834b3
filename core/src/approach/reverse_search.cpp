// Search over the reverse point's free parameters: the reverse arc's hand and
// turn, and the straight's length. The objective is not smooth (the shortest
// Dubins path to the cusp changes word, and can jump, as the cusp moves), so a
// coarse scan finds the broad basins and Nelder-Mead steps refine the best few,
// while a walk along the arc-arc edges (arc_arc_edge_walk.h) finds the thin
// basins there, where the minimum most often is.
#include "haulpath/approach/reverse_search.h"

#include <algorithm>
#include <array>

#include "haulpath/approach/reverse_search_edge_walk.h"
#include "haulpath/geom/golden_section.h"

namespace haulpath {
namespace {

// The coarse scan: the arc in 10 degree steps, the straight in quarters of a
// radius. The thin basins are the edge walk's, short arcs at the shortest
// straight near_corner's; these steps suffice for the rest (of 24,000 random
// layouts none did worse than a 0.5 degree by 0.5 m search).
constexpr double kArcStepRad = 10.0 * kPi / 180.0;
constexpr int kScanArcSteps = 36;  // a full turn
constexpr double kStraightStepRadii = 0.25;
// A straight this much longer than the minimum (a full turning circle) is never
// what a driver does; with Table 1's speeds the pruning below stops far sooner.
constexpr double kMaxExtraStraightRadii = kTwoPi;
// Refinement ends when the simplex is this small (first roughly, for every
// basin, then finely, for the best), or after this many steps.
constexpr double kRoughTolM = 0.05;
constexpr double kSimplexTolM = 1e-3;
constexpr int kMaxSimplexSteps = 60;
constexpr double kRestartStepFraction = 0.25;
// Below the scan's first arc step at the shortest straight: degree steps, then
// golden-section steps to this.
constexpr int kNearCornerSteps = 10;
constexpr double kNearCornerStepRad = kArcStepRad / kNearCornerSteps;
constexpr double kNearCornerTolRad = 1e-6;
// The reverse budget is found to this, within this bound; every bisection and
// scan here also stops after a fixed number of steps, so no input can keep a
// search going (a tolerance below the spacing of doubles would, otherwise).
constexpr double kBudgetTolM = 1e-3;
constexpr double kMaxBudgetM = 1e5;
constexpr int kMaxBisectionSteps = 100;
constexpr int kMaxScanStraights = 64;
// Basins refined: the best scan cells that are not neighbours of each other.
constexpr std::size_t kRefined = 1;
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
    Search(const Pose& from, const Pose& dump, double r, WordSet words, const ReverseObjective& objective,
           const ReverseLimits& limits)
        : from_(from), dump_(dump), r_(r), words_(words), objective_(objective), limits_(limits),
          straight_hi_m_(std::fmin(limits.min_straight_m + kMaxExtraStraightRadii * r, limits.max_length_m)),
          inbound_floor_(objective.inbound(0.0)), exit_(direction(dump.heading_rad)) {}

    void scan() {
        const double step_m = kStraightStepRadii * r_;
        for (int j = 0; j < kMaxScanStraights; ++j) {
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

    // The arc-arc edges, where the best reverse point so often lies in a basin
    // too thin for the scan.
    void walk_edges() {
        EdgeWalkBounds bounds;
        bounds.min_straight_m = limits_.min_straight_m;
        bounds.max_straight_m = straight_hi_m_;
        bounds.max_length_m = limits_.max_length_m;
        bounds.budget_m = reverse_budget_m();
        walk_arc_arc_edges(from_, dump_, r_, objective_, bounds,
                           [this](const ReverseShape& shape) { return evaluate(shape); });
    }

    // The domain's far corners, where the longest arc the maximum length allows
    // meets the shortest straight: the scan's steps stop short of them.
    void try_corners() {
        const double arc_rad = arc_hi_rad(limits_.min_straight_m);
        if (!std::isfinite(limits_.max_length_m) || arc_rad >= kTwoPi) return;
        for (Steer side : {Steer::Left, Steer::Right}) evaluate({side, arc_rad, limits_.min_straight_m});
    }

    // Short reverse arcs before the shortest straight, the most common best
    // reverse, in finer steps than the scan's first: where the forward path
    // shortens faster than the arc costs (a reverse speed near the forward
    // one), a dip lies there that the corner's own test, a hair away, misses.
    // A sample better than the best is followed by golden-section steps.
    void near_corner() {
        const double s = limits_.min_straight_m;
        const double arc_hi = std::fmin(arc_hi_rad(s), kArcStepRad);
        struct Probe {
            double arc_rad = 0.0;
            double value = INFINITY;
        };
        const Probe corner{0.0, evaluate({Steer::Left, 0.0, s})};
        for (Steer side : {Steer::Left, Steer::Right}) {
            Probe best = corner;
            for (int i = 1; i < kNearCornerSteps && i * kNearCornerStepRad <= arc_hi; ++i) {
                const Probe probe{i * kNearCornerStepRad, evaluate({side, i * kNearCornerStepRad, s})};
                if (probe.value < best.value) best = probe;
            }
            if (best.arc_rad == 0.0) continue;
            const auto at = [&](double arc_rad) { return Probe{arc_rad, evaluate({side, arc_rad, s})}; };
            golden_section(at, best.arc_rad - kNearCornerStepRad,
                           std::fmin(best.arc_rad + kNearCornerStepRad, arc_hi), kNearCornerTolRad, best);
        }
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

    // The longest reverse that could still beat the best: its cost alone, with
    // the inbound's fixed part, stays below it. The cost rises with the length,
    // so bisection finds it.
    double reverse_budget_m() const {
        if (!std::isfinite(best_value_)) return INFINITY;
        const auto within = [&](double m) { return objective_.reverse(m) + inbound_floor_ < best_value_; };
        double lo = 0.0, hi = std::fmax(limits_.min_straight_m, r_);
        while (within(hi)) {
            lo = hi;
            hi *= 2.0;
            if (hi > kMaxBudgetM) return INFINITY;
        }
        for (int step = 0; step < kMaxBisectionSteps && hi - lo > kBudgetTolM; ++step)
            (within(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
        return hi;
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
    const ReverseObjective& objective_;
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
                                                 WordSet words, const ReverseObjective& objective,
                                                 const ReverseLimits& limits,
                                                 const std::optional<ReverseShape>& seed) {
    if (limits.max_length_m < limits.min_straight_m) return std::nullopt;
    Search search(from, dump, turning_radius_m, words, objective, limits);
    // The seed first: a good early best lets the scan prune more.
    if (seed) search.add_seed(*seed);
    search.scan();
    search.try_corners();
    search.near_corner();
    search.walk_edges();
    search.refine();
    if (!search.found()) return std::nullopt;
    return search.best();
}

}  // namespace haulpath
