#include "haulpath/scene/crossings.h"

#include <algorithm>
#include <cmath>

#include "haulpath/geom/path_crossings.h"
#include "side_by_side.h"

namespace haulpath {
namespace {

struct Box {
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    bool meets(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
};

struct Trip {
    const VariantResult* variant = nullptr;
    std::vector<double> offset_m;  // where each section starts along the trip
    std::vector<Box> boxes;
    Box box;
    Trace trace;
};

Box box_of(const Extent& e) { return {e.x0_m, e.y0_m, e.x1_m, e.y1_m}; }

void add(Box& to, const Box& b) {
    to.x0 = std::min(to.x0, b.x0);
    to.y0 = std::min(to.y0, b.y0);
    to.x1 = std::max(to.x1, b.x1);
    to.y1 = std::max(to.y1, b.y1);
}

Box grown(Box b, double by_m) { return {b.x0 - by_m, b.y0 - by_m, b.x1 + by_m, b.y1 + by_m}; }

// A section's box is the exact extent of its straights and arcs (the trace
// has it: their ends and the circles' extremes they pass), padded so that
// paths that only touch still have boxes that meet.
Trip trip_of(const VariantResult& variant, double step_m) {
    constexpr double kPadM = 0.1;
    Trip t;
    t.variant = &variant;
    t.trace = trace_of(variant, step_m);
    t.boxes.assign(variant.sections.size(), Box{});
    for (const TracePiece& piece : t.trace.pieces) add(t.boxes[static_cast<std::size_t>(piece.section)], box_of(piece.extent));
    double along_m = 0.0;
    t.offset_m.reserve(variant.sections.size());
    for (std::size_t s = 0; s < variant.sections.size(); ++s) {
        t.offset_m.push_back(along_m);
        if (t.boxes[s].x0 <= t.boxes[s].x1) t.boxes[s] = grown(t.boxes[s], kPadM);
        add(t.box, t.boxes[s]);
        along_m += variant.sections[s].path.length_m();
    }
    return t;
}

// The points both routes pass: a shared pair's entry and exit, a shared dump.
std::vector<Vec2> shared_points(const Scene& scene, const RouteResult& a, const RouteResult& b) {
    std::vector<Vec2> points;
    if (a.pair == b.pair) {
        for (const EntryExitPair& p : scene.pairs) {
            if (p.name != a.pair) continue;
            points.push_back(p.entry.position());
            points.push_back(p.exit.position());
        }
    }
    if (a.dump == b.dump) {
        for (const DumpPoint& d : scene.dumps)
            if (d.name == a.dump) points.push_back(d.pose.position());
    }
    return points;
}

bool near_any(Vec2 at, const std::vector<Vec2>& points, double within_m) {
    return std::any_of(points.begin(), points.end(), [&](Vec2 p) { return norm(at - p) <= within_m; });
}

struct Span {
    double from_a_m, to_a_m, lo_b_m, hi_b_m;  // along each route's trip
};

// The side-by-side stretches of routes i and j: runs of i's trace nearer j's
// than the truck's width, less those that hold a meeting of the two (that is
// a crossing, or a join, counted as such) or a stretch on one trace, each cut
// where it comes within a truck length of a point both pass; a piece driven
// the same way next to such a point is one lane into it.
void add_side_by_side(const Trip& a, const Trip& b, int i, int j, double width_m, const std::vector<Vec2>& shared,
                      double queue_m, const std::vector<double>& met_along_a_m, const std::vector<Span>& stretches,
                      std::vector<SharedStretch>& out) {
    if (a.trace.empty() || b.trace.empty() || !grown(a.box, width_m).meets(b.box)) return;
    const Trace& t = a.trace;
    for (const Alongside& run : alongside_runs(t, b.trace, width_m)) {
        const double from_m = run.from_m, to_m = run.to_m;
        const double slack_m = kAlongsideStepM;
        const bool holds_meeting = std::any_of(met_along_a_m.begin(), met_along_a_m.end(), [&](double m) {
            return m >= from_m - slack_m && m <= to_m + slack_m;
        });
        const bool holds_stretch = std::any_of(stretches.begin(), stretches.end(), [&](const Span& s) {
            return s.from_a_m <= to_m + slack_m && s.to_a_m >= from_m - slack_m;
        });
        if (holds_meeting || holds_stretch) continue;
        int k = run.first;
        while (k <= run.last) {
            if (near_any(t.at[k], shared, queue_m)) {
                ++k;
                continue;
            }
            const int first = k;
            while (k + 1 <= run.last && !near_any(t.at[k + 1], shared, queue_m)) ++k;
            const int last = k++;
            const bool by_queue = (first > run.first) || (last < run.last);
            if (last == first || (run.same_direction && by_queue)) continue;
            SharedStretch s;
            s.route_a = i;
            s.route_b = j;
            s.section_a = t.section[first];
            s.section_b = run.section_b;
            // A piece's ends are the run's where it was not cut.
            s.from_a_m = first == run.first ? run.from_m : t.along_m[first];
            s.to_a_m = last == run.last ? run.to_m : t.along_m[last];
            s.from = first == run.first ? run.from : t.at[first];
            s.to = last == run.last ? run.to : t.at[last];
            s.same_direction = run.same_direction;
            s.side_by_side = true;
            s.gap_m = run.gap_m;
            out.push_back(s);
        }
    }
}

}  // namespace

RouteCrossings route_crossings(const Scene& scene, const Solution& solution, CrossingVariant variant) {
    RouteCrossings out;
    const std::size_t n = solution.routes.size();
    out.min_angle_deg = scene.solver.min_crossing_angle_deg;
    if (n > kCrossingsMaxRoutes) {
        out.not_found = "not looked for: " + std::to_string(n) + " routes, more than the " +
                        std::to_string(kCrossingsMaxRoutes) + " whose crossings are found on every solve";
        return out;
    }
    out.per_route.assign(n, 0);
    out.per_route_flagged.assign(n, 0);
    out.per_route_shared.assign(n, 0);
    double total_m = 0.0;
    for (const RouteResult& r : solution.routes) {
        const VariantResult& v = r.variant(variant);
        if (!v.solved()) continue;
        for (const Section& s : v.sections) total_m += s.path.length_m();
    }
    const double width_m = scene.truck.body_width_m;
    const double step_m = std::max(kAlongsideStepM, total_m / kAlongsideMaxPoints);
    std::vector<Trip> trips(n);
    for (std::size_t i = 0; i < n; ++i) {
        const VariantResult& v = solution.routes[i].variant(variant);
        if (v.solved()) trips[i] = trip_of(v, step_m);
    }
    const double queue_m = scene.truck.body_length_m;
    const double min_angle_deg = scene.solver.min_crossing_angle_deg;
    for (std::size_t i = 0; i < n; ++i) {
        if (!trips[i].variant) continue;
        for (std::size_t j = i + 1; j < n; ++j) {
            if (!trips[j].variant) continue;
            const std::vector<Vec2> shared = shared_points(scene, solution.routes[i], solution.routes[j]);
            const std::vector<Section>& sa = trips[i].variant->sections;
            const std::vector<Section>& sb = trips[j].variant->sections;
            // The pair's meetings and every stretch its paths share, kept or
            // not: a meeting at a shared stretch's end is where the two paths
            // join or leave it, not a crossing.
            std::vector<RouteCrossing> meetings;
            std::vector<double> met_along_a_m;  // every meeting, near a shared point or not
            std::vector<Span> stretches;
            for (std::size_t p = 0; p < sa.size(); ++p) {
                for (std::size_t q = 0; q < sb.size(); ++q) {
                    if (!trips[i].boxes[p].meets(trips[j].boxes[q])) continue;
                    const PathCrossings found = path_crossings(sa[p].path, sb[q].path);
                    for (const PathMeeting& m : found.meetings) {
                        met_along_a_m.push_back(trips[i].offset_m[p] + m.along_a_m);
                        if (near_any(m.at, shared, queue_m)) continue;
                        RouteCrossing c;
                        c.route_a = static_cast<int>(i);
                        c.route_b = static_cast<int>(j);
                        c.section_a = static_cast<int>(p);
                        c.section_b = static_cast<int>(q);
                        c.at = m.at;
                        c.along_a_m = trips[i].offset_m[p] + m.along_a_m;
                        c.along_b_m = trips[j].offset_m[q] + m.along_b_m;
                        c.angle_deg = m.angle_deg;
                        c.touching = m.touching;
                        c.reversing_a = sa[p].gear == Gear::Reverse;
                        c.reversing_b = sb[q].gear == Gear::Reverse;
                        c.flagged = c.angle_deg < min_angle_deg;
                        meetings.push_back(c);
                    }
                    for (const PathOverlap& o : found.overlaps) {
                        SharedStretch s;
                        s.route_a = static_cast<int>(i);
                        s.route_b = static_cast<int>(j);
                        s.section_a = static_cast<int>(p);
                        s.section_b = static_cast<int>(q);
                        s.from_a_m = trips[i].offset_m[p] + o.from_a_m;
                        s.to_a_m = trips[i].offset_m[p] + o.to_a_m;
                        s.from = sa[p].path.pose_at(o.from_a_m).position();
                        s.to = sa[p].path.pose_at(o.to_a_m).position();
                        s.same_direction = o.to_b_m > o.from_b_m;
                        const double b0_m = trips[j].offset_m[q] + o.from_b_m, b1_m = trips[j].offset_m[q] + o.to_b_m;
                        stretches.push_back({s.from_a_m, s.to_a_m, std::min(b0_m, b1_m), std::max(b0_m, b1_m)});
                        // One lane into or out of a point both pass, driven the
                        // same way: the trucks follow one another there.
                        if (s.same_direction && (near_any(s.from, shared, queue_m) || near_any(s.to, shared, queue_m)))
                            continue;
                        out.shared.push_back(s);
                    }
                }
            }
            // A crossing at the joint of two sections is found from both.
            std::vector<RouteCrossing> kept;
            for (const RouteCrossing& c : meetings) {
                const bool on_stretch = std::any_of(stretches.begin(), stretches.end(), [&](const Span& st) {
                    return c.along_a_m >= st.from_a_m - kSameMeetingM && c.along_a_m <= st.to_a_m + kSameMeetingM &&
                           c.along_b_m >= st.lo_b_m - kSameMeetingM && c.along_b_m <= st.hi_b_m + kSameMeetingM;
                });
                const bool again = std::any_of(kept.begin(), kept.end(), [&](const RouteCrossing& k) {
                    return std::fabs(k.along_a_m - c.along_a_m) <= kSameMeetingM &&
                           std::fabs(k.along_b_m - c.along_b_m) <= kSameMeetingM;
                });
                if (!on_stretch && !again) kept.push_back(c);
            }
            out.crossings.insert(out.crossings.end(), kept.begin(), kept.end());
            add_side_by_side(trips[i], trips[j], static_cast<int>(i), static_cast<int>(j), width_m, shared, queue_m,
                             met_along_a_m, stretches, out.shared);
        }
    }
    std::stable_sort(out.crossings.begin(), out.crossings.end(), [](const RouteCrossing& x, const RouteCrossing& y) {
        if (x.route_a != y.route_a) return x.route_a < y.route_a;
        if (x.route_b != y.route_b) return x.route_b < y.route_b;
        return x.along_a_m < y.along_a_m;
    });
    for (const RouteCrossing& c : out.crossings) {
        ++out.per_route[c.route_a];
        ++out.per_route[c.route_b];
        if (!c.flagged) continue;
        ++out.flagged;
        ++out.per_route_flagged[c.route_a];
        ++out.per_route_flagged[c.route_b];
    }
    for (const SharedStretch& s : out.shared) {
        ++out.per_route_shared[s.route_a];
        ++out.per_route_shared[s.route_b];
        if (s.side_by_side) ++out.side_by_side;
    }
    return out;
}

}  // namespace haulpath
