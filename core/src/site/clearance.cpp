#include "haulpath/site/clearance.h"

#include <algorithm>
#include <cmath>

#include "haulpath/geom/distance.h"

namespace haulpath {

namespace {

// The box of an arc: its ends and whichever compass points it passes.
Box arc_box(const Arc& arc) {
    Box box;
    box.add(arc.at(0.0));
    box.add(arc.at(1.0));
    for (int quarter = 0; quarter < 4; ++quarter) {
        const double angle = quarter * kHalfPi;
        const double from = arc.sweep_rad >= 0.0 ? arc.start_rad : arc.start_rad + arc.sweep_rad;
        const double delta = wrap_two_pi(angle - from);
        if (delta <= std::fabs(arc.sweep_rad)) box.add(arc.centre + arc.radius_m * direction(angle));
    }
    return box;
}

Box segment_box(Vec2 a, Vec2 b) {
    Box box;
    box.add(a);
    box.add(b);
    return box;
}

// One segment of a path: the body translates by `delta`, or turns by `sweep`
// about `centre`.
struct Motion {
    bool turning = false;
    Vec2 delta;
    Vec2 centre;
    double sweep_rad = 0.0;

    // Where a point of the body at the segment's start is at parameter t.
    Vec2 carry(Vec2 p, double t) const {
        if (!turning) return p + t * delta;
        const SinCos sc = fast_sincos(t * sweep_rad);
        const Vec2 r = p - centre;
        return centre + Vec2{r.x_m * sc.cos - r.y_m * sc.sin, r.x_m * sc.sin + r.y_m * sc.cos};
    }
};

Motion motion_of(const Pose& start, const Segment& segment, double r) {
    const double s_m = segment.gear == Gear::Forward ? segment.length_m : -segment.length_m;
    Motion m;
    if (segment.steer == Steer::Straight) {
        m.delta = s_m * direction(start.heading_rad);
        return m;
    }
    const double k = segment.steer == Steer::Left ? 1.0 : -1.0;
    m.turning = true;
    m.centre = start.position() + (k * r) * perp(direction(start.heading_rad));
    m.sweep_rad = k * s_m / r;
    return m;
}

// A point's trace over the segment: in the world for a body corner, relative
// to the body at the segment's start (the motion undone) for an obstacle's
// vertex. Its distance to a fixed edge, and where along the segment.
struct PointTrace {
    bool turning = false;
    Vec2 from, to;  // a straight trace
    Arc arc;
    Box box;

    Closest to_edge(Vec2 a, Vec2 b) const { return turning ? arc_segment(arc, a, b) : segment_segment(from, to, a, b); }

    // A cheap lower bound on to_edge's distance, tighter than the boxes'. A
    // straight trace: the edge's distance from the trace's line when both its
    // ends lie on one side. An arc: how far the edge stays outside or inside
    // the arc's circle.
    double edge_lower_bound_m(Vec2 a, Vec2 b) const {
        if (turning) {
            const double r = arc.radius_m;
            const double far_m = std::max(norm(a - arc.centre), norm(b - arc.centre));
            if (far_m < r) return r - far_m;
            return std::max(0.0, point_segment(arc.centre, a, b).distance_m - r);
        }
        const Vec2 d = to - from;
        const double length_m = norm(d);
        if (!(length_m > 0.0)) return 0.0;
        const double da = cross(d, a - from) / length_m, db = cross(d, b - from) / length_m;
        if ((da > 0.0) != (db > 0.0)) return 0.0;
        return std::min(std::fabs(da), std::fabs(db));
    }
};

PointTrace point_trace_of(Vec2 p, const Motion& m, bool undone) {
    PointTrace trace;
    trace.turning = m.turning;
    if (m.turning) {
        trace.arc = arc_of_point(p, m.centre, undone ? -m.sweep_rad : m.sweep_rad);
        trace.box = arc_box(trace.arc);
    } else {
        trace.from = p;
        trace.to = undone ? p - m.delta : p + m.delta;
        trace.box = segment_box(trace.from, trace.to);
    }
    return trace;
}

Polygon corners_polygon(const std::array<Vec2, 4>& corners) { return Polygon(corners.begin(), corners.end()); }

// Whether the segments cross at a point inside both (touching does not count).
bool cross_properly(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
    const double d1 = cross(b1 - b0, a0 - b0), d2 = cross(b1 - b0, a1 - b0);
    const double d3 = cross(a1 - a0, b0 - a0), d4 = cross(a1 - a0, b1 - a0);
    return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

// Part of the body lies outside the boundary: a corner out, or an edge across it.
bool body_outside_boundary(const std::array<Vec2, 4>& corners, const Polygon& boundary) {
    for (Vec2 corner : corners)
        if (!point_in_polygon(corner, boundary)) return true;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < boundary.size(); ++j)
            if (cross_properly(corners[i], corners[(i + 1) % 4], boundary[j], boundary[(j + 1) % boundary.size()]))
                return true;
    return false;
}

// The distance from a point to the body's rectangle (0 inside): in the
// rectangle's own frame, from its rear left corner along two of its edges.
double point_rectangle_distance(Vec2 p, const std::array<Vec2, 4>& corners) {
    const Vec2 along = corners[3] - corners[0], across = corners[1] - corners[0];
    const double length_m = norm(along), width_m = norm(across);
    if (!(length_m > 0.0) || !(width_m > 0.0)) return point_segment(p, corners[0], corners[2]).distance_m;
    const Vec2 d = p - corners[0];
    const double u = dot(d, along) / length_m, v = dot(d, across) / width_m;
    const double du = std::max({-u, 0.0, u - length_m}), dv = std::max({-v, 0.0, v - width_m});
    return std::sqrt(du * du + dv * dv);
}

// Nearer than the best so far, or as near and sooner: a contact is reported
// where it begins.
bool nearer(const Closest& c, const Approach& best) {
    return c.distance_m < best.clearance_m || (c.distance_m == best.clearance_m && c.t < best.along_m);
}

// Clearly beyond `limit`: farther than it by more than the last bits in which
// a cheap lower bound and an exact distance may differ, so skipping the pair
// changes nothing.
bool clearly_beyond(double lower_bound_m, double limit_m) { return lower_bound_m > limit_m * (1.0 + 1e-9) + 1e-9; }

double point_box_distance(Vec2 p, const Box& box) {
    const double dx = std::max({box.min.x_m - p.x_m, 0.0, p.x_m - box.max.x_m});
    const double dy = std::max({box.min.y_m - p.y_m, 0.0, p.y_m - box.max.y_m});
    return std::sqrt(dx * dx + dy * dy);
}

// The nearest the body comes to one obstacle over one segment; `bound` is the
// distance beyond which nothing matters (pairs whose boxes are farther apart
// are skipped).
Approach segment_approach(const std::array<Vec2, 4>& corners, const Motion& motion, const Obstacles::Item& item,
                          const Box& swept_box, double bound) {
    Approach best;
    best.obstacle = item.barrier;
    const Polygon& outline = *item.outline;
    const std::size_t n = outline.size();
    const std::size_t chunk_edges = Obstacles::kChunkEdges;
    // Body corners against the obstacle's edges.
    for (Vec2 corner : corners) {
        const PointTrace trace = point_trace_of(corner, motion, false);
        if (!item.keep_inside && box_distance(trace.box, item.box) >= std::min(bound, best.clearance_m)) continue;
        for (std::size_t j = 0; j < n; ++j) {
            // A run of edges whose box is as far as that skips each of them.
            if (j % chunk_edges == 0 &&
                box_distance(trace.box, item.chunks[j / chunk_edges]) >= std::min(bound, best.clearance_m)) {
                j += chunk_edges - 1;
                continue;
            }
            const Vec2 a = outline[j], b = outline[(j + 1) % n];
            if (box_distance(trace.box, segment_box(a, b)) >= std::min(bound, best.clearance_m)) continue;
            if (clearly_beyond(trace.edge_lower_bound_m(a, b), std::min(bound, best.clearance_m))) continue;
            const Closest c = trace.to_edge(a, b);
            if (nearer(c, best)) {
                best.clearance_m = c.distance_m;
                best.along_m = c.t;
                best.body_point = c.on_first;
                best.obstacle_point = c.on_second;
            }
        }
    }
    // The obstacle's vertices, seen from the body, against the body's edges.
    Box body_box;
    for (Vec2 corner : corners) body_box.add(corner);
    for (std::size_t j = 0; j < n; ++j) {
        if (j % chunk_edges == 0 &&
            clearly_beyond(box_distance(swept_box, item.chunks[j / chunk_edges]), std::min(bound, best.clearance_m))) {
            j += chunk_edges - 1;
            continue;
        }
        // A vertex farther from every place of the body over the segment (its
        // swept box) than matters needs no trace.
        if (clearly_beyond(point_box_distance(outline[j], swept_box), std::min(bound, best.clearance_m))) continue;
        const PointTrace trace = point_trace_of(outline[j], motion, true);
        if (box_distance(trace.box, body_box) >= std::min(bound, best.clearance_m)) continue;
        for (std::size_t i = 0; i < 4; ++i) {
            const Vec2 a = corners[i], b = corners[(i + 1) % 4];
            if (clearly_beyond(std::max(box_distance(trace.box, segment_box(a, b)), trace.edge_lower_bound_m(a, b)),
                               std::min(bound, best.clearance_m)))
                continue;
            const Closest c = trace.to_edge(corners[i], corners[(i + 1) % 4]);
            if (nearer(c, best)) {
                best.clearance_m = c.distance_m;
                best.along_m = c.t;
                best.obstacle_point = outline[j];
                best.body_point = motion.carry(c.on_second, c.t);
            }
        }
    }
    return best;
}

}  // namespace

namespace {

std::vector<Box> chunk_boxes(const Polygon& outline) {
    std::vector<Box> chunks;
    const std::size_t n = outline.size();
    for (std::size_t j = 0; j < n; j += Obstacles::kChunkEdges) {
        Box box;
        for (std::size_t k = j; k < std::min(n, j + Obstacles::kChunkEdges); ++k) {
            box.add(outline[k]);
            box.add(outline[(k + 1) % n]);
        }
        chunks.push_back(box);
    }
    return chunks;
}

// A body that meets an obstacle part-way along a segment: where it first
// does, by halving the stretch of the segment from its start that holds the
// meeting, and the meeting marked as an overlap (the body goes on into the
// barrier, or out of the boundary). `met`: the approach over the whole
// segment, which meets it somewhere; its fraction along is the segment's.
Approach first_contact(const Pose& start, const Segment& segment, double r, const std::array<Vec2, 4>& corners,
                       const Obstacles::Item& item, Approach met) {
    met.overlapping = true;
    // Halving to a micrometre of the segment, or to the last bit of a double.
    constexpr double kWithinM = 1e-6;
    constexpr int kMaxHalvings = 60;
    double clear = 0.0, meets = 1.0;  // fractions: [0, clear] keeps off it, [0, meets] meets it
    for (int k = 0; k < kMaxHalvings && (meets - clear) * segment.length_m > kWithinM; ++k) {
        const double mid = 0.5 * (clear + meets);
        if (!(mid > clear && mid < meets)) break;
        Segment part = segment;
        part.length_m = segment.length_m * mid;
        const Motion motion = motion_of(start, part, r);
        Box swept_box;
        for (Vec2 corner : corners) swept_box.add(point_trace_of(corner, motion, false).box);
        // Only whether it meets matters: anything farther than a hair is culled.
        const Approach a = segment_approach(corners, motion, item, swept_box, kWithinM);
        if (a.clearance_m == 0.0) {
            meets = mid;
            met.along_m = a.along_m * mid;
            met.body_point = a.body_point;
            met.obstacle_point = a.obstacle_point;
        } else {
            clear = mid;
        }
    }
    return met;
}

}  // namespace

Obstacles::Obstacles(const std::vector<Barrier>& barriers, const Polygon* boundary) {
    for (std::size_t i = 0; i < barriers.size(); ++i)
        items_.push_back({&barriers[i].vertices, bounding_box(barriers[i].vertices), static_cast<int>(i), false,
                          chunk_boxes(barriers[i].vertices)});
    if (boundary && !boundary->empty())
        items_.push_back({boundary, bounding_box(*boundary), kBoundary, true, chunk_boxes(*boundary)});
}

int first_conflict(const Path& path, const BodyShape& body, const Obstacles& obstacles, double margin_m,
                   bool start_clear) {
    if (obstacles.empty()) return kNoObstacle;
    const double r = path.turning_radius_m;
    Pose pose = path.start;
    std::vector<Segment> segments = path.segments;
    if (segments.empty()) segments.push_back({Steer::Straight, Gear::Forward, 0.0});
    bool first = !start_clear;
    for (const Segment& segment : segments) {
        const std::array<Vec2, 4> corners = body_corners(body, pose);
        const Motion motion = motion_of(pose, segment, r);
        Box body_box, swept_box;
        for (Vec2 corner : corners) {
            body_box.add(corner);
            swept_box.add(point_trace_of(corner, motion, false).box);
        }
        const Polygon body_outline = corners_polygon(corners);
        for (const Obstacles::Item& item : obstacles.items()) {
            if (!item.keep_inside && box_distance(swept_box, item.box) >= margin_m) continue;
            // Only the first placing can start inside: a later one would have
            // come there by passing within the margin on the segment before.
            const bool overlapping =
                first && (item.keep_inside ? body_outside_boundary(corners, *item.outline)
                                           : box_distance(body_box, item.box) == 0.0 &&
                                                 polygons_overlap(body_outline, *item.outline));
            if (overlapping || segment_approach(corners, motion, item, swept_box, margin_m).clearance_m < margin_m)
                return item.barrier;
        }
        first = false;
        pose = advance(pose, segment, r);
    }
    return kNoObstacle;
}

PathClearance path_clearance(const Path& path, const BodyShape& body, const Obstacles& obstacles, double margin_m) {
    PathClearance result;
    if (obstacles.empty()) return result;
    const double r = path.turning_radius_m;
    Pose pose = path.start;
    double along_m = 0.0;
    const auto note = [&](Approach approach, double segment_start_m, double length_m) {
        approach.along_m = segment_start_m + approach.along_m * length_m;
        if (approach.clearance_m < margin_m) result.conflicts.push_back(approach);
        if (approach.clearance_m < result.closest.clearance_m) result.closest = approach;
    };
    // A path of no length still places the body once.
    std::vector<Segment> segments = path.segments;
    if (segments.empty()) segments.push_back({Steer::Straight, Gear::Forward, 0.0});
    struct Placed {
        Pose pose;
        std::array<Vec2, 4> corners;
        Motion motion;
        Box body_box, swept_box;
    };
    std::vector<Placed> placed;
    placed.reserve(segments.size());
    for (const Segment& segment : segments) {
        Placed p{pose, body_corners(body, pose), motion_of(pose, segment, r), {}, {}};
        for (Vec2 corner : p.corners) {
            p.body_box.add(corner);
            p.swept_box.add(point_trace_of(corner, p.motion, false).box);
        }
        placed.push_back(p);
        pose = advance(pose, segment, r);
    }
    // An upper bound on the least clearance to any barrier, cheaply: how near
    // a barrier's vertex is to the body where a segment starts, for the
    // barriers whose boxes come nearer than the bound so far. No pair of a
    // segment and a barrier whose boxes stay farther apart than it can hold
    // the least clearance (or a conflict, within the margin), so the search
    // below skips them from the start instead of once it has found a near
    // one; those it keeps, it works as before, so the results are the same.
    // A little above the bound: this distance and the exact ones below are
    // worked differently and may differ in their last bits, and a pair at
    // the bound must still be worked.
    double upper_m = INFINITY;
    for (const Placed& p : placed) {
        for (const Obstacles::Item& item : obstacles.items()) {
            if (item.keep_inside || box_distance(p.body_box, item.box) >= upper_m) continue;
            for (Vec2 v : *item.outline) upper_m = std::min(upper_m, point_rectangle_distance(v, p.corners));
        }
    }
    const double cull_above_m = upper_m * (1.0 + 1e-9) + 1e-9;
    for (std::size_t s = 0; s < segments.size(); ++s) {
        const Segment& segment = segments[s];
        const std::array<Vec2, 4>& corners = placed[s].corners;
        const Motion& motion = placed[s].motion;
        const Box &body_box = placed[s].body_box, &swept_box = placed[s].swept_box;
        const Polygon body_outline = corners_polygon(corners);
        for (const Obstacles::Item& item : obstacles.items()) {
            const double bound = std::max(margin_m, std::min(cull_above_m, result.closest.clearance_m));
            // A barrier whose box stays farther than matters cannot come nearer.
            if (!item.keep_inside && box_distance(swept_box, item.box) >= bound) continue;
            // Overlapping already at the segment's start: the pairs would not see it.
            const bool overlapping =
                item.keep_inside ? body_outside_boundary(corners, *item.outline)
                                 : box_distance(body_box, item.box) == 0.0 && polygons_overlap(body_outline, *item.outline);
            if (overlapping) {
                Approach a;
                a.clearance_m = 0.0;
                a.obstacle = item.barrier;
                a.overlapping = true;
                a.body_point = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
                a.obstacle_point = a.body_point;
                note(a, along_m, 0.0);
                continue;
            }
            Approach a = segment_approach(corners, motion, item, swept_box, bound);
            if (a.clearance_m == 0.0) a = first_contact(placed[s].pose, segment, r, corners, item, a);
            if (a.clearance_m < INFINITY) note(a, along_m, segment.length_m);
        }
        along_m += segment.length_m;
    }
    return result;
}

}  // namespace haulpath
