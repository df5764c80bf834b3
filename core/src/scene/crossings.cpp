#include "haulpath/scene/crossings.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <string>

#include "haulpath/geom/path_crossings.h"
#include "haulpath/scene/parallel_for.h"
#include "side_by_side.h"

namespace haulpath {
// Named, not anonymous: the memo's state (declared in the header) holds these.
namespace crossing_parts {

struct Box {
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    bool meets(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
};

struct Trip {
    const VariantResult* variant = nullptr;
    std::vector<double> offset_m;  // where each section starts along the trip
    std::vector<Box> boxes;
    std::vector<std::vector<PathPiece>> pieces;  // each section's, for path_crossings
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
Trip trip_of(const VariantResult& variant) {
    constexpr double kPadM = 0.1;
    double length_m = 0.0;
    for (const Section& s : variant.sections) length_m += s.path.length_m();
    Trip t;
    t.variant = &variant;
    t.trace = trace_of(variant, std::max(kAlongsideStepM, length_m / kAlongsideMaxTripPoints));
    t.boxes.assign(variant.sections.size(), Box{});
    t.pieces.reserve(variant.sections.size());
    for (const Section& s : variant.sections) t.pieces.push_back(path_pieces(s.path));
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
void shared_points(const Scene& scene, const RouteResult& a, const RouteResult& b, std::vector<Vec2>& points) {
    points.clear();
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
    // Kept by each thread from pair to pair: most pairs have a few runs or none.
    thread_local std::vector<Alongside> runs;
    alongside_runs(t, b.trace, width_m, runs);
    for (const Alongside& run : runs) {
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

// What one pair of routes gives: its crossings and shared stretches, in the
// order they are listed.
struct PairFindings {
    std::vector<RouteCrossing> crossings;
    std::vector<SharedStretch> shared;
    bool empty() const { return crossings.empty() && shared.empty(); }
};

// The numbers every pair's findings depend on besides the two routes.
struct CrossingRules {
    double width_m = 0.0, queue_m = 0.0, min_angle_deg = 0.0;
    bool operator==(const CrossingRules& o) const {
        return width_m == o.width_m && queue_m == o.queue_m && min_angle_deg == o.min_angle_deg;
    }
};

PairFindings pair_findings(const Scene& scene, const Solution& solution, const std::vector<Trip>& trips,
                           std::size_t i, std::size_t j, const CrossingRules& rules) {
    PairFindings out;
    thread_local std::vector<Vec2> shared;
    shared_points(scene, solution.routes[i], solution.routes[j], shared);
    const std::vector<Section>& sa = trips[i].variant->sections;
    const std::vector<Section>& sb = trips[j].variant->sections;
    const double queue_m = rules.queue_m;
    // The pair's meetings and every stretch its paths share, kept or not: a
    // meeting at a shared stretch's end is where the two paths join or leave
    // it, not a crossing.
    // Each thread's own, kept from pair to pair (a site of a thousand routes
    // has half a million pairs).
    thread_local std::vector<RouteCrossing> meetings;
    thread_local std::vector<double> met_along_a_m;  // every meeting, near a shared point or not
    thread_local std::vector<Span> stretches;
    // The findings are put together here and copied out at their size: a
    // site's rows hold millions of them, and a vector grown one at a time
    // holds up to twice the memory (faulted in page by page).
    thread_local std::vector<RouteCrossing> crossings;
    thread_local std::vector<SharedStretch> kept_shared;
    meetings.clear();
    met_along_a_m.clear();
    stretches.clear();
    crossings.clear();
    kept_shared.clear();
    for (std::size_t p = 0; p < sa.size(); ++p) {
        for (std::size_t q = 0; q < sb.size(); ++q) {
            if (!trips[i].boxes[p].meets(trips[j].boxes[q])) continue;
            const PathCrossings found = path_crossings(trips[i].pieces[p], trips[j].pieces[q]);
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
                c.flagged = c.angle_deg < rules.min_angle_deg;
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
                // One lane into or out of a point both pass, driven the same
                // way: the trucks follow one another there.
                if (s.same_direction && (near_any(s.from, shared, queue_m) || near_any(s.to, shared, queue_m)))
                    continue;
                kept_shared.push_back(s);
            }
        }
    }
    // A crossing at the joint of two sections is found from both.
    for (const RouteCrossing& c : meetings) {
        const bool on_stretch = std::any_of(stretches.begin(), stretches.end(), [&](const Span& st) {
            return c.along_a_m >= st.from_a_m - kSameMeetingM && c.along_a_m <= st.to_a_m + kSameMeetingM &&
                   c.along_b_m >= st.lo_b_m - kSameMeetingM && c.along_b_m <= st.hi_b_m + kSameMeetingM;
        });
        const bool again = std::any_of(crossings.begin(), crossings.end(), [&](const RouteCrossing& k) {
            return std::fabs(k.along_a_m - c.along_a_m) <= kSameMeetingM &&
                   std::fabs(k.along_b_m - c.along_b_m) <= kSameMeetingM;
        });
        if (!on_stretch && !again) crossings.push_back(c);
    }
    std::stable_sort(crossings.begin(), crossings.end(),
                     [](const RouteCrossing& x, const RouteCrossing& y) { return x.along_a_m < y.along_a_m; });
    add_side_by_side(trips[i], trips[j], static_cast<int>(i), static_cast<int>(j), rules.width_m, shared, queue_m,
                     met_along_a_m, stretches, kept_shared);
    out.crossings.assign(crossings.begin(), crossings.end());
    out.shared.assign(kept_shared.begin(), kept_shared.end());
    return out;
}

// Whether two routes' trips may meet at all: their boxes, one grown by the
// width that side-by-side runs are looked for within.
bool may_meet(const Trip& a, const Trip& b, double width_m) {
    return a.variant && b.variant && grown(a.box, width_m).meets(b.box);
}

bool same_paths(const std::vector<Section>& a, const std::vector<Section>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const Path& p = a[k].path;
        const Path& q = b[k].path;
        if (a[k].gear != b[k].gear || !(p.start == q.start) || p.turning_radius_m != q.turning_radius_m ||
            p.segments.size() != q.segments.size())
            return false;
        for (std::size_t s = 0; s < p.segments.size(); ++s) {
            const Segment& x = p.segments[s];
            const Segment& y = q.segments[s];
            if (x.steer != y.steer || x.gear != y.gear || x.length_m != y.length_m) return false;
        }
    }
    return true;
}

bool same_point(Vec2 a, Vec2 b) { return a.x_m == b.x_m && a.y_m == b.y_m; }

// A route as its pairs' findings depend on it: its name (which decides the
// points it shares with another route), those points, and its paths.
struct RouteKey {
    bool solved = false;
    std::vector<Section> sections;
    Vec2 entry, exit, dump_at;

    bool operator==(const RouteKey& o) const {
        return solved == o.solved && same_point(entry, o.entry) && same_point(exit, o.exit) &&
               same_point(dump_at, o.dump_at) && same_paths(sections, o.sections);
    }
};

// The key's points, and whether the variant is solved, without its paths.
RouteKey places_of(const Scene& scene, const RouteResult& route, CrossingVariant variant) {
    RouteKey key;
    for (const EntryExitPair& p : scene.pairs)
        if (p.name == route.pair) {
            key.entry = p.entry.position();
            key.exit = p.exit.position();
            break;
        }
    for (const DumpPoint& d : scene.dumps)
        if (d.name == route.dump) {
            key.dump_at = d.pose.position();
            break;
        }
    key.solved = route.variant(variant).solved();
    return key;
}

RouteKey key_of(const Scene& scene, const RouteResult& route, CrossingVariant variant) {
    RouteKey key = places_of(scene, route, variant);
    if (key.solved) key.sections = route.variant(variant).sections;
    return key;
}

// Whether `route` is still what `key` was made from (key_of's, compared
// without copying its paths).
bool still(const RouteKey& key, const Scene& scene, const RouteResult& route, CrossingVariant variant) {
    const RouteKey now = places_of(scene, route, variant);
    return now.solved == key.solved && same_point(now.entry, key.entry) && same_point(now.exit, key.exit) &&
           same_point(now.dump_at, key.dump_at) && (!now.solved || same_paths(key.sections, route.variant(variant).sections));
}

}  // namespace crossing_parts

using namespace crossing_parts;

struct CrossingMemo::State {
    using Row = std::vector<std::pair<std::size_t, PairFindings>>;  // pairs (i, j), j > i, that found anything, by j
    std::optional<CrossingRules> rules;
    // The routes of the last call, in order: their names, keys and trips
    // (whose variants are set again when used), and every pair's findings.
    std::vector<std::pair<std::string, std::string>> names;
    std::vector<RouteKey> keys;
    std::vector<Trip> trips;
    std::vector<Row> rows;
    // Each row's pairs (i, j), by j, not yet looked at: a deadline came first.
    std::vector<std::vector<std::size_t>> pending;
    std::size_t looked_at = 0;
    std::size_t pending_count = 0;
    // Pairs looked at since the lists were last put together: their findings
    // are in the rows, not yet in the lists.
    std::size_t unlisted = 0;
    // The lists of the solution before (recycle): put together again in the
    // same memory, so that a large site's lists do not fault in new pages on
    // every solve of a drag; or handed back whole when nothing they list has
    // changed.
    RouteCrossings spare;
    bool spare_is_last = false;
};

CrossingMemo::CrossingMemo() : state_(std::make_unique<State>()) {}
CrossingMemo::~CrossingMemo() = default;
CrossingMemo::CrossingMemo(CrossingMemo&&) noexcept = default;
CrossingMemo& CrossingMemo::operator=(CrossingMemo&&) noexcept = default;
void CrossingMemo::clear() { *state_ = State{}; }
std::size_t CrossingMemo::last_pairs_looked_at() const { return state_->looked_at; }
std::size_t CrossingMemo::pairs_pending() const { return state_->pending_count; }
void CrossingMemo::recycle(RouteCrossings&& old) {
    state_->spare = std::move(old);
    state_->spare_is_last = true;
}

namespace {

// Each call looks at some pairs whatever the deadline, so that calls one
// after another always finish.
constexpr std::size_t kPairsLookedAtLeast = 32;
// Keys and trips are quick to make: threads only for many of them.
constexpr std::size_t kRoutesPerThread = 64;
// A row of a few routes is a few pairs: a thread for a handful of rows.
constexpr std::size_t kRowsPerThread = 8;

// The rows' findings as the lists (rows in order, and each pair's crossings
// along route a, as pair_findings gives them: by route pair, then along
// route a), with each route's counts.
void list_rows(const std::vector<CrossingMemo::State::Row>& rows, std::size_t n, RouteCrossings& out) {
    out.crossings.clear();
    out.shared.clear();
    out.flagged = out.side_by_side = 0;
    std::size_t crossings = 0, shared = 0;
    for (const CrossingMemo::State::Row& row : rows)
        for (const auto& [j, f] : row) {
            crossings += f.crossings.size();
            shared += f.shared.size();
        }
    out.crossings.reserve(crossings);
    out.shared.reserve(shared);
    for (const CrossingMemo::State::Row& row : rows)
        for (const auto& [j, f] : row) {
            out.crossings.insert(out.crossings.end(), f.crossings.begin(), f.crossings.end());
            out.shared.insert(out.shared.end(), f.shared.begin(), f.shared.end());
        }
    out.per_route.assign(n, 0);
    out.per_route_flagged.assign(n, 0);
    out.per_route_shared.assign(n, 0);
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
}

}  // namespace

RouteCrossings route_crossings(const Scene& scene, const Solution& solution, CrossingVariant variant,
                               CrossingMemo* memo, const Deadline* deadline) {
    // Pairs left for later need a memo to be kept in.
    if (!memo) deadline = nullptr;
    CrossingMemo::State local;
    CrossingMemo::State& was = memo ? memo->state() : local;
    RouteCrossings out;
    const std::size_t n = solution.routes.size();
    // The lists handed back are the last call's, for these routes (a solution
    // that had no routes yet, or did not look for crossings, has none).
    const bool have_last = was.spare_is_last && was.spare.found() && was.spare.per_route.size() == n;
    if (memo) {
        out = std::move(was.spare);
        out.routes_moved.clear();
        was.spare = RouteCrossings{};
        was.spare_is_last = false;
    }
    const auto listed_afresh = [&]() {
        out.not_found.clear();
        out.min_angle_deg = scene.solver.min_crossing_angle_deg;
        out.pairs_pending = 0;
    };
    if (n > kCrossingsMaxRoutes) {
        if (memo) memo->clear();
        out = RouteCrossings{};
        out.min_angle_deg = scene.solver.min_crossing_angle_deg;
        out.not_found = "not looked for: " + std::to_string(n) + " routes, more than the " +
                        std::to_string(kCrossingsMaxRoutes) + " whose crossings are found";
        return out;
    }
    const CrossingRules rules{scene.truck.body_width_m, scene.truck.body_length_m, scene.solver.min_crossing_angle_deg};

    // What the last call found holds for the same routes in the same order
    // and under the same rules; then a route whose key is unchanged keeps
    // its trip, and a pair of two such routes its findings.
    std::vector<std::pair<std::string, std::string>> names(n);
    for (std::size_t i = 0; i < n; ++i) names[i] = {solution.routes[i].pair, solution.routes[i].dump};
    const bool same_order = was.rules && *was.rules == rules && was.names == names;
    std::vector<char> changed(n, 1);
    if (same_order)
        parallel_for(n, [&](std::size_t i) { changed[i] = !still(was.keys[i], scene, solution.routes[i], variant); },
                     kRoutesPerThread);
    std::vector<std::size_t> changed_list;
    for (std::size_t i = 0; i < n; ++i)
        if (changed[i]) changed_list.push_back(i);

    // A pair that may meet is looked at, or past the deadline left pending.
    std::atomic<std::size_t> looked_now{0};
    std::vector<std::size_t> looked(n, 0);
    const auto look = [&](const std::vector<Trip>& trips, std::size_t i, std::size_t j, CrossingMemo::State::Row& row,
                          std::vector<std::size_t>& pend) {
        if (!may_meet(trips[i], trips[j], rules.width_m)) return;
        if (deadline && looked_now.fetch_add(1, std::memory_order_relaxed) >= kPairsLookedAtLeast &&
            deadline->passed()) {
            pend.push_back(j);
            return;
        }
        ++looked[i];
        PairFindings f = pair_findings(scene, solution, trips, i, j, rules);
        if (!f.empty()) row.emplace_back(j, std::move(f));
    };

    if (memo && same_order && changed_list.empty()) {
        // Nothing moved: the memo's rows stand, and only the pairs left
        // pending are looked at, each row's findings merged in order of j.
        was.looked_at = 0;
        if (was.pending_count > 0) {
            // An unsolved route has no trip (and stays unsolved: unchanged).
            for (std::size_t i = 0; i < n; ++i)
                if (solution.routes[i].variant(variant).solved()) was.trips[i].variant = &solution.routes[i].variant(variant);
            std::vector<std::vector<std::size_t>> still_pending(n);
            parallel_for(n, [&](std::size_t i) {
                if (was.pending[i].empty()) return;
                CrossingMemo::State::Row found;
                for (std::size_t j : was.pending[i]) look(was.trips, i, j, found, still_pending[i]);
                if (found.empty()) return;
                CrossingMemo::State::Row& row = was.rows[i];
                const std::size_t kept = row.size();
                for (auto& f : found) row.push_back(std::move(f));
                std::inplace_merge(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(kept), row.end(),
                                   [](const auto& x, const auto& y) { return x.first < y.first; });
            }, kRowsPerThread);
            for (Trip& t : was.trips) t.variant = nullptr;
            was.pending = std::move(still_pending);
            was.pending_count = 0;
            for (const std::vector<std::size_t>& p : was.pending) was.pending_count += p.size();
            for (std::size_t l : looked) {
                was.looked_at += l;
                was.unlisted += l;
            }
        }
        // The lists are put together again only once the last pair is found,
        // or when there are none to hand back; until then they stand as they
        // were, and the pairs found since count as pending.
        if (was.pending_count > 0 && have_last) {
            out.pairs_pending = was.pending_count + was.unlisted;
            return out;
        }
        if (was.unlisted > 0 || !have_last) {
            list_rows(was.rows, n, out);
            was.unlisted = 0;
        }
        listed_afresh();
        out.pairs_pending = was.pending_count;
        return out;
    }

    std::vector<RouteKey> keys(n);
    parallel_for(n, [&](std::size_t i) {
        keys[i] = changed[i] ? key_of(scene, solution.routes[i], variant) : std::move(was.keys[i]);
    }, kRoutesPerThread);
    std::vector<Trip> trips(n);
    parallel_for(n, [&](std::size_t i) {
        const VariantResult& v = solution.routes[i].variant(variant);
        if (!v.solved()) return;
        trips[i] = changed[i] ? trip_of(v) : std::move(was.trips[i]);
        trips[i].variant = &v;
    }, kRoutesPerThread);

    // Row by row: an unchanged route keeps its row's findings with the other
    // unchanged routes and looks again at the changed ones, and at those the
    // last call left pending; a changed route looks at every route after it.
    std::vector<CrossingMemo::State::Row> rows(n);
    std::vector<std::vector<std::size_t>> pending(n);
    parallel_for(n, [&](std::size_t i) {
        if (!trips[i].variant) return;
        CrossingMemo::State::Row& row = rows[i];
        if (changed[i]) {
            for (std::size_t j = i + 1; j < n; ++j) look(trips, i, j, row, pending[i]);
            return;
        }
        // What to look at, by j: the changed routes after i and the unchanged
        // ones left pending (a pending pair has no findings kept).
        std::vector<std::size_t> todo;
        if (was.pending.size() == n)
            for (std::size_t j : was.pending[i])
                if (!changed[j]) todo.push_back(j);
        const std::size_t left_over = todo.size();
        todo.insert(todo.end(), std::upper_bound(changed_list.begin(), changed_list.end(), i), changed_list.end());
        std::inplace_merge(todo.begin(), todo.begin() + static_cast<std::ptrdiff_t>(left_over), todo.end());
        CrossingMemo::State::Row& old = was.rows[i];
        auto next_old = old.begin();
        auto next_todo = todo.begin();
        // The kept pairs and those to look at, merged in order of j.
        while (next_old != old.end() || next_todo != todo.end()) {
            if (next_old != old.end() && changed[next_old->first]) {
                ++next_old;
                continue;
            }
            if (next_todo == todo.end() || (next_old != old.end() && next_old->first < *next_todo)) {
                row.push_back(std::move(*next_old++));
            } else {
                look(trips, i, *next_todo++, row, pending[i]);
            }
        }
    }, kRowsPerThread);
    std::size_t pending_count = 0;
    for (const std::vector<std::size_t>& p : pending) pending_count += p.size();

    // The lists hold every pair's findings but those pending: the changed
    // routes' old ones are gone from them.
    list_rows(rows, n, out);
    listed_afresh();
    out.pairs_pending = pending_count;
    if (memo) {
        for (Trip& t : trips) t.variant = nullptr;
        was.rules = rules;
        was.names = std::move(names);
        was.keys = std::move(keys);
        was.trips = std::move(trips);
        was.rows = std::move(rows);
        was.pending = std::move(pending);
        was.pending_count = pending_count;
        was.unlisted = 0;
        was.looked_at = 0;
        for (std::size_t l : looked) was.looked_at += l;
    }
    return out;
}

}  // namespace haulpath
