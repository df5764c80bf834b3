#include "side_by_side.h"

#include <algorithm>

namespace haulpath {
namespace {

struct Nearest {
    double distance_m = INFINITY;
    Vec2 travel;  // trace b's direction driven at its nearest point
    int section = 0;
};

Vec2 unit(Vec2 v) {
    const double n = norm(v);
    return n > 0.0 ? (1.0 / n) * v : Vec2{};
}

// Exact distance from a point to a straight or an arc, kept in `best` when
// nearer than what it holds.
void measure(const TracePiece& piece, Vec2 p, Nearest& best) {
    double d_m;
    Vec2 travel;
    if (!piece.arc) {
        const Vec2 ab = piece.to - piece.from;
        const double len2 = dot(ab, ab);
        const double u = len2 > 0.0 ? std::clamp(dot(p - piece.from, ab) / len2, 0.0, 1.0) : 0.0;
        d_m = norm(p - (piece.from + u * ab));
        if (!(d_m < best.distance_m)) return;
        travel = unit(ab);
    } else {
        const Vec2 r = p - piece.centre;
        // No point of the arc is nearer than its whole circle.
        if (!(std::fabs(norm(r) - piece.radius_m) < best.distance_m)) return;
        const double phi = std::atan2(r.y_m, r.x_m);
        const double rel = piece.sweep_rad >= 0.0 ? wrap_two_pi(phi - piece.start_rad) : wrap_two_pi(piece.start_rad - phi);
        const double sign = piece.sweep_rad >= 0.0 ? 1.0 : -1.0;
        if (rel <= std::fabs(piece.sweep_rad)) {
            d_m = std::fabs(norm(r) - piece.radius_m);
            travel = sign * perp(unit(r));
        } else {
            const double d0 = norm(p - piece.from), d1 = norm(p - piece.to);
            const Vec2 end = d0 <= d1 ? piece.from : piece.to;
            d_m = std::min(d0, d1);
            travel = sign * perp(unit(end - piece.centre));
        }
    }
    if (d_m < best.distance_m) best = {d_m, travel, piece.section};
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
    if (a.empty() || b.empty() || !(width_m > 0.0)) return runs;
    const std::size_t n = a.at.size();
    std::vector<Nearest> near(n);
    // Only points within the width of b's extent can be near it: a piece of
    // a's that is not is passed over whole.
    // Of b's pieces, only those within the width of the piece's own extent
    // can be near its points.
    std::size_t measured = 0;  // the points before this one are done
    std::vector<const TracePiece*> nearby;
    nearby.reserve(b.pieces.size());
    for (const TracePiece& own : a.pieces) {
        if (!own.extent.meets(b.extent, width_m)) continue;
        nearby.clear();
        for (const TracePiece& piece : b.pieces)
            if (piece.extent.meets(own.extent, width_m)) nearby.push_back(&piece);
        const std::size_t from = std::max(measured, static_cast<std::size_t>(own.first_point));
        measured = static_cast<std::size_t>(own.last_point) + 1;
        if (nearby.empty()) continue;
        for (std::size_t k = from; k < measured; ++k) {
            const Vec2 p = a.at[k];
            for (const TracePiece* piece : nearby)
                if (piece->extent.holds(p, width_m)) measure(*piece, p, near[k]);
        }
    }
    const auto inside = [&](std::size_t k) { return near[k].distance_m < width_m; };
    // Along the chord from point `out` (outside the width) to point `in`
    // (inside), where the distance is the width, taken as linear between.
    const auto at_width = [&](std::size_t out, std::size_t in, double& along_m, Vec2& at) {
        const double d0 = near[out].distance_m, d1 = near[in].distance_m;
        const double u = std::isfinite(d0) && d0 > d1 ? std::clamp((d0 - width_m) / (d0 - d1), 0.0, 1.0) : 1.0;
        along_m = a.along_m[out] + u * (a.along_m[in] - a.along_m[out]);
        at = a.at[out] + u * (a.at[in] - a.at[out]);
    };
    std::size_t k = 0;
    while (k < n) {
        if (!inside(k)) {
            ++k;
            continue;
        }
        Alongside run;
        run.first = static_cast<int>(k);
        run.gap_m = near[k].distance_m;
        run.section_b = near[k].section;
        double dot_sum = 0.0;
        for (; k < n && inside(k); ++k) {
            run.last = static_cast<int>(k);
            run.gap_m = std::min(run.gap_m, near[k].distance_m);
            dot_sum += dot(a.travel[k], near[k].travel);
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
    return runs;
}

}  // namespace haulpath
