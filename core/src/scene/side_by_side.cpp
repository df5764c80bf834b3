#include "side_by_side.h"

#include <algorithm>
#include <cstdint>

namespace haulpath {
namespace {

struct Nearest {
    double distance_m = INFINITY;
    const TracePiece* piece = nullptr;  // trace b's piece it is nearest
};

// A point's nearest piece, valid only for the pair whose stamp it carries:
// the array is kept by each thread from pair to pair, and clearing the whole
// of it for every pair (most of whose points are far from the other trip)
// cost more than the measuring.
struct StampedNearest {
    Nearest nearest;
    std::uint64_t stamp = 0;
};

Vec2 unit(Vec2 v) {
    const double n = norm(v);
    return n > 0.0 ? (1.0 / n) * v : Vec2{};
}

// Where on an arc the nearest point to `p` lies: within its sweep (then the
// circle's nearest point), else at an end.
// By the signs of cross products with the radii to the arc's ends, no angle
// worked out: this is asked of every point near every arc of a site.
bool within_sweep(const TracePiece& arc, Vec2 r) {
    const double sweep_rad = std::fabs(arc.sweep_rad);
    if (sweep_rad >= kTwoPi) return true;
    const double sign = arc.sweep_rad >= 0.0 ? 1.0 : -1.0;
    const Vec2 first = arc.from - arc.centre, last = arc.to - arc.centre;
    if (sweep_rad <= kPi) return sign * cross(first, r) >= 0.0 && sign * cross(r, last) >= 0.0;
    // More than a half turn: within unless strictly inside the rest of the
    // circle, which is less than one.
    return !(sign * cross(last, r) > 0.0 && sign * cross(r, first) > 0.0);
}

// Exact distance from a point to a straight or an arc, kept in `best` when
// nearer than what it holds.
void measure(const TracePiece& piece, Vec2 p, Nearest& best) {
    double d_m;
    if (!piece.arc) {
        const Vec2 ab = piece.to - piece.from;
        const double len2 = dot(ab, ab);
        const double u = len2 > 0.0 ? std::clamp(dot(p - piece.from, ab) / len2, 0.0, 1.0) : 0.0;
        d_m = norm(p - (piece.from + u * ab));
    } else {
        const Vec2 r = p - piece.centre;
        // No point of the arc is nearer than its whole circle.
        if (!(std::fabs(norm(r) - piece.radius_m) < best.distance_m)) return;
        d_m = within_sweep(piece, r) ? std::fabs(norm(r) - piece.radius_m)
                                     : std::min(norm(p - piece.from), norm(p - piece.to));
    }
    if (d_m < best.distance_m) best = {d_m, &piece};
}

// The direction trace b is driven at its point nearest `p` on `piece`:
// worked out only for the points a run is made of.
Vec2 travel_at(const TracePiece& piece, Vec2 p) {
    if (!piece.arc) return unit(piece.to - piece.from);
    const Vec2 r = p - piece.centre;
    const double sign = piece.sweep_rad >= 0.0 ? 1.0 : -1.0;
    if (within_sweep(piece, r)) return sign * perp(unit(r));
    const Vec2 end = norm(p - piece.from) <= norm(p - piece.to) ? piece.from : piece.to;
    return sign * perp(unit(end - piece.centre));
}

// The points of straight `own` inside the extent of `other` grown by
// `by_m`, found by clipping the straight to that box (Liang and Barsky's
// parametric clip), and, when `other` is a straight, within `by_m` of its
// line: false when none is.
bool clip_to_points(const TracePiece& own, const TracePiece& other, double by_m, std::size_t& first,
                    std::size_t& last) {
    const Extent& box = other.extent;
    const Vec2 d = own.to - own.from;
    double t0 = 0.0, t1 = 1.0;
    const auto clip = [&](double denom, double num) {
        // The part where denom * t <= num.
        if (denom == 0.0) return num >= 0.0;
        const double t = num / denom;
        if (denom > 0.0) t1 = std::min(t1, t);
        else t0 = std::max(t0, t);
        return t0 <= t1;
    };
    if (!clip(-d.x_m, own.from.x_m - (box.x0_m - by_m)) || !clip(d.x_m, (box.x1_m + by_m) - own.from.x_m) ||
        !clip(-d.y_m, own.from.y_m - (box.y0_m - by_m)) || !clip(d.y_m, (box.y1_m + by_m) - own.from.y_m))
        return false;
    if (!other.arc) {
        // The signed distance to the other's line is linear along own.
        const Vec2 along = other.to - other.from;
        const double len_m = norm(along);
        if (len_m > 0.0) {
            const Vec2 normal = (1.0 / len_m) * perp(along);
            const double at0 = dot(normal, own.from - other.from), rate = dot(normal, d);
            if (!clip(rate, by_m - at0) || !clip(-rate, by_m + at0)) return false;
        }
    }
    const double steps = static_cast<double>(own.last_point - own.first_point);
    const double lo = std::floor(t0 * steps) - 1.0, hi = std::ceil(t1 * steps) + 1.0;
    first = static_cast<std::size_t>(own.first_point + static_cast<int>(std::max(0.0, lo)));
    last = static_cast<std::size_t>(own.first_point + static_cast<int>(std::min(steps, hi)));
    return true;
}

}  // namespace

void Extent::add(Vec2 p) {
    x0_m = std::min(x0_m, p.x_m);
    y0_m = std::min(y0_m, p.y_m);
    x1_m = std::max(x1_m, p.x_m);
    y1_m = std::max(y1_m, p.y_m);
}

Trace trace_of(const VariantResult& variant, double step_m) {
    Trace t;
    // A chord is no longer than its arc, nor a step than step_m.
    t.step_m = step_m;
    double offset_m = 0.0;
    const auto add_point = [&](Vec2 p, Vec2 travel, double along_m, int section) {
        t.at.push_back(p);
        t.travel.push_back(travel);
        t.along_m.push_back(along_m);
        t.section.push_back(section);
        t.extent.add(p);
    };
    // The points and pieces counted first, so that the trace is allocated once.
    std::size_t points = 1, pieces = 0;
    for (const Section& section : variant.sections) {
        for (const Segment& seg : section.path.segments) {
            if (!(seg.length_m > 0.0)) continue;
            points += static_cast<std::size_t>(std::max(1.0, std::ceil(seg.length_m / step_m)));
            ++pieces;
        }
    }
    t.at.reserve(points);
    t.travel.reserve(points);
    t.along_m.reserve(points);
    t.section.reserve(points);
    t.pieces.reserve(pieces);
    for (std::size_t s = 0; s < variant.sections.size(); ++s) {
        const Path& path = variant.sections[s].path;
        const int section = static_cast<int>(s);
        Pose at = path.start;
        for (const Segment& seg : path.segments) {
            if (!(seg.length_m > 0.0)) continue;
            const Pose next = advance(at, seg, path.turning_radius_m);
            const double forward = seg.gear == Gear::Forward ? 1.0 : -1.0;
            TracePiece piece;
            piece.section = section;
            piece.from = at.position();
            piece.to = next.position();
            piece.extent.add(piece.from);
            piece.extent.add(piece.to);
            // Points a step apart along the segment, its start kept once (the
            // trip's first point, or the end of the segment before).
            const int steps = std::max(1, static_cast<int>(std::ceil(seg.length_m / step_m)));
            const Vec2 facing = direction(at.heading_rad);
            if (t.at.empty()) add_point(piece.from, forward * facing, offset_m, section);
            piece.first_point = static_cast<int>(t.at.size()) - 1;
            if (seg.steer == Steer::Straight) {
                for (int k = 1; k <= steps; ++k)
                    add_point(piece.from + (static_cast<double>(k) / steps) * (piece.to - piece.from), forward * facing,
                              offset_m + seg.length_m * k / steps, section);
            } else {
                const double side = seg.steer == Steer::Left ? 1.0 : -1.0;
                piece.arc = true;
                piece.radius_m = path.turning_radius_m;
                piece.centre = piece.from + (side * path.turning_radius_m) * perp(facing);
                const Vec2 r0 = piece.from - piece.centre;
                piece.start_rad = std::atan2(r0.y_m, r0.x_m);
                piece.sweep_rad = side * forward * seg.length_m / path.turning_radius_m;
                // Each step turns the radius by the same angle: one rotation, no
                // trigonometry per point.
                const double turn = piece.sweep_rad / steps;
                const double c = std::cos(turn), sn = std::sin(turn);
                Vec2 r = r0;
                const double travel_sign = piece.sweep_rad >= 0.0 ? 1.0 : -1.0;
                for (int k = 1; k <= steps; ++k) {
                    r = {c * r.x_m - sn * r.y_m, sn * r.x_m + c * r.y_m};
                    const Vec2 p = k == steps ? piece.to : piece.centre + r;
                    add_point(p, travel_sign * (1.0 / piece.radius_m) * perp(r), offset_m + seg.length_m * k / steps,
                              section);
                }
                // The arc's extent: its ends and the circle's extremes it passes.
                for (int q = 0; q < 4; ++q) {
                    const double a = q * kHalfPi;
                    const double rel = piece.sweep_rad >= 0.0 ? wrap_two_pi(a - piece.start_rad)
                                                              : wrap_two_pi(piece.start_rad - a);
                    if (rel <= std::fabs(piece.sweep_rad))
                        piece.extent.add(piece.centre + piece.radius_m * direction(a));
                }
            }
            piece.last_point = static_cast<int>(t.at.size()) - 1;
            t.pieces.push_back(piece);
            offset_m += seg.length_m;
            at = next;
        }
    }
    return t;
}

std::vector<Alongside> alongside_runs(const Trace& a, const Trace& b, double width_m) {
    std::vector<Alongside> runs;
    alongside_runs(a, b, width_m, runs);
    return runs;
}

void alongside_runs(const Trace& a, const Trace& b, double width_m, std::vector<Alongside>& runs) {
    runs.clear();
    if (a.empty() || b.empty() || !(width_m > 0.0)) return;
    const std::size_t n = a.at.size();
    // Each thread's own, kept from one pair to the next: a site of a
    // thousand routes has half a million pairs, and this is most of their
    // allocation.
    thread_local std::vector<StampedNearest> near_points;
    thread_local std::uint64_t pair_stamp = 0;
    if (near_points.size() < n) near_points.resize(n);
    const std::uint64_t stamp = ++pair_stamp;
    // The points measured lie in [lo, hi]; none outside is near.
    std::size_t lo = n, hi = 0;
    // A point is measured against each of b's pieces it may be within the
    // width of, or next to a point that is (for where a run's ends are
    // interpolated): within the reach. Only points within the reach of b's
    // extent can be, so a piece of a's that is not is passed over whole, and
    // of b's pieces only those within the reach of the piece's own extent
    // are measured against.
    const double reach_m = width_m + a.step_m;
    std::size_t measured = 0;  // the points before this one are done
    struct Nearby {
        const TracePiece* piece;
        std::size_t first, last;  // the points of own that may lie within its width
    };
    thread_local std::vector<Nearby> nearby;
    for (const TracePiece& own : a.pieces) {
        if (!own.extent.meets(b.extent, reach_m)) continue;
        const std::size_t from = std::max(measured, static_cast<std::size_t>(own.first_point));
        const std::size_t to = static_cast<std::size_t>(own.last_point);
        measured = to + 1;
        nearby.clear();
        for (const TracePiece& piece : b.pieces) {
            if (!piece.extent.meets(own.extent, reach_m)) continue;
            Nearby n{&piece, from, to};
            // A straight's points are evenly spaced: only those where it
            // passes through the piece's box grown by the reach, and within
            // the reach of a straight's line, can be near it (a point more
            // either side, for rounding).
            if (!own.arc && !clip_to_points(own, piece, reach_m, n.first, n.last)) continue;
            n.first = std::max(n.first, from);
            if (n.first > n.last) continue;
            nearby.push_back(n);
        }
        for (const Nearby& n : nearby) {
            for (std::size_t k = n.first; k <= n.last; ++k) {
                const Vec2 p = a.at[k];
                if (!n.piece->extent.holds(p, reach_m)) continue;
                StampedNearest& at = near_points[k];
                if (at.stamp != stamp) at = {Nearest{}, stamp};
                measure(*n.piece, p, at.nearest);
                lo = std::min(lo, k);
                hi = std::max(hi, k);
            }
        }
    }
    if (lo > hi) return;
    static const Nearest far_away;
    const auto nearest = [&](std::size_t k) -> const Nearest& {
        return near_points[k].stamp == stamp ? near_points[k].nearest : far_away;
    };
    const auto inside = [&](std::size_t k) { return nearest(k).distance_m < width_m; };
    // Along the chord from point `out` (outside the width) to point `in`
    // (inside), where the distance is the width, taken as linear between.
    const auto at_width = [&](std::size_t out, std::size_t in, double& along_m, Vec2& at) {
        const double d0 = nearest(out).distance_m, d1 = nearest(in).distance_m;
        const double u = std::isfinite(d0) && d0 > d1 ? std::clamp((d0 - width_m) / (d0 - d1), 0.0, 1.0) : 1.0;
        along_m = a.along_m[out] + u * (a.along_m[in] - a.along_m[out]);
        at = a.at[out] + u * (a.at[in] - a.at[out]);
    };
    std::size_t k = lo;
    while (k <= hi) {
        if (!inside(k)) {
            ++k;
            continue;
        }
        Alongside run;
        run.first = static_cast<int>(k);
        run.gap_m = nearest(k).distance_m;
        run.section_b = nearest(k).piece->section;
        double dot_sum = 0.0;
        for (; k <= hi && inside(k); ++k) {
            run.last = static_cast<int>(k);
            run.gap_m = std::min(run.gap_m, nearest(k).distance_m);
            dot_sum += dot(a.travel[k], travel_at(*nearest(k).piece, a.at[k]));
        }
        if (run.last == run.first) continue;
        const std::size_t first = run.first, last = run.last;
        run.from_m = a.along_m[first];
        run.from = a.at[first];
        run.to_m = a.along_m[last];
        run.to = a.at[last];
        if (first > 0) at_width(first - 1, first, run.from_m, run.from);
        if (last + 1 < n) at_width(last + 1, last, run.to_m, run.to);
        run.same_direction = dot_sum > 0.0;
        runs.push_back(run);
    }
}

}  // namespace haulpath
