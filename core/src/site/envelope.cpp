#include "haulpath/site/envelope.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <clipper.hpp>

#include "haulpath/geom/distance.h"

namespace haulpath {

namespace {

// Clipper works on integers: 1e4 per metre (0.1 mm) about the first path's
// start. Coordinates are kept within 1e9, under Clipper's loRange (2^30), so
// that it stays in 64-bit arithmetic; a wider spread takes a coarser grid.
constexpr double kGridPerM = 1e4;
constexpr double kMaxGridCoord = 1e9;

// Rounding to the grid moves a vertex by at most 0.71 grid units. Every piece
// is made from the body grown by a unit, so a point of the true region lies a
// unit inside some piece and rounding keeps it there. One seam needs more: on
// an arc the sweep of the leading edge starts on the body at the arc's start,
// and a point near that seam could fall into a crack between the two rounded
// pieces; the body at each arc's start is grown by three units, so that it
// holds the seam's neighbourhood whatever the rounding does.
constexpr double kGrowUnits = 1.0;
constexpr double kArcStartGrowUnits = 3.0;
constexpr double kRoundingUnits = 0.71;

struct Grid {
    Vec2 origin;
    double per_m = kGridPerM;
    double unit_m() const { return 1.0 / per_m; }
    // What growing and rounding add at most.
    double excess_m() const { return (kArcStartGrowUnits + kRoundingUnits) / per_m; }

    ClipperLib::IntPoint to_int(Vec2 p) const {
        return {static_cast<ClipperLib::cInt>(std::llround((p.x_m - origin.x_m) * per_m)),
                static_cast<ClipperLib::cInt>(std::llround((p.y_m - origin.y_m) * per_m))};
    }
    Vec2 to_world(const ClipperLib::IntPoint& p) const {
        return {origin.x_m + static_cast<double>(p.X) / per_m, origin.y_m + static_cast<double>(p.Y) / per_m};
    }
};

// The turn of an arc segment: its centre and signed sweep, as the clearance's
// motion (a left arc driven forward turns counter-clockwise; reversing turns
// the other way).
struct Turn {
    Vec2 centre;
    double sweep_rad = 0.0;
};

Turn turn_of(const Pose& start, const Segment& segment, double r) {
    const double s_m = segment.gear == Gear::Forward ? segment.length_m : -segment.length_m;
    const double k = segment.steer == Steer::Left ? 1.0 : -1.0;
    return {start.position() + (k * r) * perp(direction(start.heading_rad)), k * s_m / r};
}

// Andrew's monotone chain: the convex hull, counter-clockwise.
Polygon convex_hull(std::vector<Vec2> points) {
    std::sort(points.begin(), points.end(),
              [](Vec2 a, Vec2 b) { return a.x_m < b.x_m || (a.x_m == b.x_m && a.y_m < b.y_m); });
    Polygon hull(2 * points.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        while (k >= 2 && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0.0) --k;
        hull[k++] = points[i];
    }
    for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0.0) --k;
        hull[k++] = points[i];
    }
    hull.resize(k > 1 ? k - 1 : k);
    return hull;
}

// Rotation about a centre by a precomputed angle.
struct Rotation {
    double cos = 1.0, sin = 0.0;
    Vec2 about(Vec2 centre, Vec2 p) const {
        const Vec2 r = p - centre;
        return centre + Vec2{r.x_m * cos - r.y_m * sin, r.x_m * sin + r.y_m * cos};
    }
};

class PieceSet {
public:
    PieceSet(const Grid& grid, const BodyShape& body)
        : grid_(grid), body_(grown(body, kGrowUnits)), arc_start_body_(grown(body, kArcStartGrowUnits)) {}

    void add(const Polygon& polygon) {
        ClipperLib::Path path;
        path.reserve(polygon.size());
        for (Vec2 p : polygon) path.push_back(grid_.to_int(p));
        // Non-zero filling unions only pieces wound alike.
        if (!ClipperLib::Orientation(path)) ClipperLib::ReversePath(path);
        pieces_.push_back(std::move(path));
    }

    BodyShape grown(const BodyShape& b, double units) const {
        const double by_m = units * grid_.unit_m();
        return {b.front_m + by_m, b.rear_m + by_m, b.half_width_m + by_m};
    }

    void body_at(const Pose& pose, bool arc_start) {
        const std::array<Vec2, 4> c = body_corners(arc_start ? arc_start_body_ : body_, pose);
        add(Polygon(c.begin(), c.end()));
    }

    // A straight: the body translates, and sweeps the hull of its two places.
    void straight(const Pose& from, const Pose& to) {
        const std::array<Vec2, 4> a = body_corners(body_, from), b = body_corners(body_, to);
        std::vector<Vec2> points(a.begin(), a.end());
        points.insert(points.end(), b.begin(), b.end());
        add(convex_hull(points));
    }

    // An arc: the outline's chains swept in `steps` equal steps. Returns how far
    // the drawn circles reach beyond the true ones.
    double arc(const Pose& from, const Turn& turn, int steps) {
        const std::array<Vec2, 4> corners = body_corners(body_, from);
        const Vec2 c = turn.centre;
        // The outline with the centre's feet on its edges: between two
        // neighbours the distance from the centre only rises or only falls.
        std::vector<Vec2> ring;
        for (std::size_t i = 0; i < 4; ++i) {
            const Vec2 a = corners[i], b = corners[(i + 1) % 4];
            ring.push_back(a);
            const double t = dot(c - a, b - a) / dot(b - a, b - a);
            if (t > 0.0 && t < 1.0) ring.push_back(a + t * (b - a));
        }
        const std::size_t n = ring.size();
        std::vector<double> d(n);
        for (std::size_t i = 0; i < n; ++i) d[i] = norm(ring[i] - c);
        // Start the walk at a local minimum so that every chain is whole.
        std::size_t first = 0;
        for (std::size_t i = 1; i < n; ++i)
            if (d[i] < d[first]) first = i;

        const double step_rad = turn.sweep_rad / steps;
        rotations_.resize(static_cast<std::size_t>(steps) + 1);
        for (int k = 0; k <= steps; ++k) rotations_[k] = {std::cos(k * step_rad), std::sin(k * step_rad)};
        const Rotation half{std::cos(0.5 * step_rad), std::sin(0.5 * step_rad)};
        const double outward = 1.0 / half.cos;  // the tangents at two steps meet this far out

        double excess_m = 0.0;
        std::vector<Vec2> chain;
        const auto sweep_chain = [&]() {
            // `chain` rises in distance from the centre, from the inner circle
            // (r_in) to the outer (r_out).
            const Vec2 inner = chain.front(), outer = chain.back();
            const double r_in = norm(inner - c), r_out = norm(outer - c);
            excess_m = std::max({excess_m, r_out * (outward - 1.0), r_in * (1.0 - half.cos)});
            Polygon piece(chain.begin(), chain.end());
            // Along the outer circle outside it: where the tangents at each two
            // steps meet.
            const Vec2 out_mid = c + outward * (half.about(Vec2{}, outer - c));
            for (int k = 0; k < steps; ++k) piece.push_back(rotations_[k].about(c, out_mid));
            for (std::size_t i = chain.size(); i-- > 0;) piece.push_back(rotations_[steps].about(c, chain[i]));
            // Back along the inner circle inside it: its chords, between points
            // at the half steps. Where the outer tangents come nearest the
            // centre (the whole steps) the chords are a sagitta inside the
            // inner circle, and where the chords come nearest (the half steps)
            // the tangents are as far outside the outer one, so the two never
            // meet, even when the circles are one (a chain across the motion).
            const Vec2 in_mid = half.about(c, inner);
            for (int k = steps - 1; k >= 0; --k) piece.push_back(rotations_[k].about(c, in_mid));
            add(piece);
        };
        // Only the outline's leading part matters: a point the body reaches
        // after the start is first reached through an edge whose outward
        // normal faces the way that edge moves. On each piece of an edge
        // between a corner and the centre's foot it faces one way throughout.
        // Chains: runs of leading pieces whose distance keeps one direction; a
        // falling run is turned round.
        const auto flush = [&](int dir) {
            if (chain.empty()) return;
            if (dir < 0) std::reverse(chain.begin(), chain.end());
            sweep_chain();
            chain.clear();
        };
        int direction_now = 0;
        for (std::size_t step = 0; step < n; ++step) {
            const std::size_t i = (first + step) % n, j = (i + 1) % n;
            // The ring runs counter-clockwise: (dy, -dx) points out of the body.
            const Vec2 edge = ring[j] - ring[i], outward{edge.y_m, -edge.x_m};
            const Vec2 moving = turn.sweep_rad * perp(0.5 * (ring[i] + ring[j]) - c);
            const bool leading = dot(outward, moving) > 0.0;
            const int dir = d[j] >= d[i] ? 1 : -1;
            if (!leading || dir != direction_now) flush(direction_now);
            direction_now = dir;
            if (!leading) continue;
            if (chain.empty()) chain.push_back(ring[i]);
            chain.push_back(ring[j]);
        }
        flush(direction_now);
        return excess_m;
    }

    std::vector<Polygon> unite() const {
        ClipperLib::Clipper clipper;
        clipper.AddPaths(pieces_, ClipperLib::ptSubject, true);
        ClipperLib::Paths united;
        clipper.Execute(ClipperLib::ctUnion, united, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
        std::vector<Polygon> outlines;
        outlines.reserve(united.size());
        for (const ClipperLib::Path& path : united) {
            Polygon outline;
            outline.reserve(path.size());
            for (const ClipperLib::IntPoint& p : path) outline.push_back(grid_.to_world(p));
            outlines.push_back(std::move(outline));
        }
        return outlines;
    }

private:
    const Grid& grid_;
    BodyShape body_, arc_start_body_;
    std::vector<ClipperLib::Path> pieces_;
    std::vector<Rotation> rotations_;
};

bool finite(const Pose& p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.heading_rad); }

bool is_arc(const Segment& segment) { return segment.steer != Steer::Straight && segment.length_m > 0.0; }

}  // namespace

double Envelope::area_m2() const {
    double twice_m2 = 0.0;
    for (const Polygon& outline : outlines) twice_m2 += twice_signed_area(outline);
    return 0.5 * twice_m2;
}

bool Envelope::contains(Vec2 point) const {
    bool inside = false;
    for (const Polygon& outline : outlines) {
        const std::size_t n = outline.size();
        for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
            const Vec2 a = outline[i], b = outline[j];
            if (point_segment(point, a, b).distance_m == 0.0) return true;
            if ((a.y_m > point.y_m) != (b.y_m > point.y_m) &&
                point.x_m < a.x_m + (point.y_m - a.y_m) * (b.x_m - a.x_m) / (b.y_m - a.y_m))
                inside = !inside;
        }
    }
    return inside;
}

Envelope swept_envelope(const Path& path, const BodyShape& body, double tolerance_m) {
    return swept_envelope(std::vector<const Path*>{&path}, body, tolerance_m);
}

Envelope swept_envelope(const std::vector<const Path*>& paths, const BodyShape& body, double tolerance_m) {
    Envelope envelope;
    if (paths.empty()) return envelope;
    if (!(tolerance_m >= kMinEnvelopeToleranceM)) tolerance_m = std::isnan(tolerance_m) ? kEnvelopeToleranceM
                                                                                        : kMinEnvelopeToleranceM;
    const auto fail = [&]() {
        envelope.ok = false;
        envelope.excess_m = INFINITY;
        return envelope;
    };
    if (!(std::isfinite(body.front_m) && std::isfinite(body.rear_m) && std::isfinite(body.half_width_m)))
        return fail();

    // How far anything drawn can lie from the origin, to choose the grid; and
    // the arcs' total turn, to bound the steps.
    Grid grid;
    grid.origin = paths.front()->start.position();
    const double reach_m = std::hypot(std::max(std::fabs(body.front_m), std::fabs(body.rear_m)), body.half_width_m) + 1.0;
    double extent_m = 0.0, turn_rad = 0.0, widest_m = 0.0;
    int arcs = 0;
    for (const Path* path : paths) {
        const double r = path->turning_radius_m;
        if (!finite(path->start) || !std::isfinite(path->length_m()) || !std::isfinite(r)) return fail();
        double arc_reach_m = 0.0;
        for (const Segment& segment : path->segments) {
            if (!is_arc(segment)) continue;
            if (!(r > 0.0)) return fail();
            ++arcs;
            turn_rad += segment.length_m / r;
            // The farthest corner's radius about the arc's centre, and a
            // millimetre for the pieces' growth (a few grid units).
            widest_m = std::max(widest_m, std::hypot(std::max(std::fabs(body.front_m), std::fabs(body.rear_m)),
                                                     r + std::fabs(body.half_width_m)) + 0.001);
            arc_reach_m = 2.1 * (r + reach_m);  // the outer tangents reach at most 1.09 of it from the centre
        }
        extent_m = std::max(extent_m, norm(path->start.position() - grid.origin) + path->length_m() + reach_m +
                                          arc_reach_m + 1.0);
    }
    if (!std::isfinite(extent_m)) return fail();
    grid.per_m = std::min(kGridPerM, kMaxGridCoord / extent_m);
    // The grid's share must leave most of the tolerance to the arcs.
    if (grid.excess_m() > 0.5 * tolerance_m) return fail();
    const double arc_budget_m = tolerance_m - grid.excess_m();

    // The step on every arc: the outer tangents of the farthest corner stay
    // within the budget (r (sec(step / 2) - 1) <= budget), at most an eighth
    // of a turn, and all the steps within the cap.
    double step_rad = kPi / 4.0;
    if (widest_m > 0.0) step_rad = std::min(step_rad, 2.0 * std::acos(widest_m / (widest_m + arc_budget_m)));
    if (turn_rad / step_rad + arcs > kMaxEnvelopeArcSteps) {
        // Even eighth turns would not fit: the paths are no haul road's.
        if (arcs >= kMaxEnvelopeArcSteps || turn_rad > (kMaxEnvelopeArcSteps - arcs) * (kPi / 4.0)) return fail();
        step_rad = turn_rad / (kMaxEnvelopeArcSteps - arcs);
    }

    PieceSet pieces(grid, body);
    double arc_excess_m = 0.0;
    for (const Path* path : paths) {
        const double r = path->turning_radius_m;
        Pose pose = path->start;
        // The body where a path of no length stands; a straight's hull holds
        // its ends, and each arc adds the body at its start.
        if (std::none_of(path->segments.begin(), path->segments.end(),
                         [](const Segment& s) { return s.length_m > 0.0; }))
            pieces.body_at(pose, false);
        for (const Segment& segment : path->segments) {
            if (!(segment.length_m > 0.0)) continue;
            const Pose next = advance(pose, segment, r);
            if (segment.steer == Steer::Straight) {
                pieces.straight(pose, next);
            } else {
                const Turn turn = turn_of(pose, segment, r);
                pieces.body_at(pose, true);
                const int steps = std::max(1, static_cast<int>(std::ceil(std::fabs(turn.sweep_rad) / step_rad)));
                arc_excess_m = std::max(arc_excess_m, pieces.arc(pose, turn, steps));
            }
            pose = next;
        }
    }
    envelope.outlines = pieces.unite();
    envelope.excess_m = arc_excess_m + grid.excess_m();
    return envelope;
}

}  // namespace haulpath
