#pragma once
// Where two routes' trucks would pass side by side: their traces apart, but
// nearer than the truck's width, so that the two bodies overlap. Found from
// points along one trip, at most a step apart, each measured exactly against
// the other trip's straights and arcs.
#include <cmath>
#include <vector>

#include "haulpath/scene/solution.h"

namespace haulpath {

// A trip sampled this finely keeps a run's ends, interpolated between the
// points either side, within centimetres.
constexpr double kAlongsideStepM = 1.0;
// A trip's trace has at most this many points: the step grows on trips of
// kilometres, so that the work stays bounded. Each trip's step is its own, so
// that what two routes share does not depend on the other routes.
constexpr double kAlongsideMaxTripPoints = 2000.0;

struct Extent {
    double x0_m = INFINITY, y0_m = INFINITY, x1_m = -INFINITY, y1_m = -INFINITY;
    void add(Vec2 p);
    bool meets(const Extent& o, double within_m) const {
        return x0_m - within_m <= o.x1_m && o.x0_m <= x1_m + within_m && y0_m - within_m <= o.y1_m &&
               o.y0_m <= y1_m + within_m;
    }
    bool holds(Vec2 p, double within_m) const {
        return p.x_m >= x0_m - within_m && p.x_m <= x1_m + within_m && p.y_m >= y0_m - within_m &&
               p.y_m <= y1_m + within_m;
    }
};

// A straight or an arc of a trip, as the point the truck's path follows
// traces it, in the order driven.
struct TracePiece {
    bool arc = false;
    Vec2 from, to;
    Vec2 centre;
    double radius_m = 0.0, start_rad = 0.0, sweep_rad = 0.0;  // the arc's, signed as driven
    int section = 0;
    Extent extent;
    int first_point = 0, last_point = 0;  // of the trace's points, inclusive
};

// A trip as points a step apart (for runs along it) and as its pieces (to
// measure against).
struct Trace {
    std::vector<Vec2> at;
    std::vector<Vec2> travel;     // the unit direction driven there
    std::vector<double> along_m;  // from the start of the trip
    std::vector<int> section;
    std::vector<TracePiece> pieces;
    Extent extent;
    double step_m = 0.0;  // no two points one after the other are further apart

    bool empty() const { return at.size() < 2 || pieces.empty(); }
};

Trace trace_of(const VariantResult& variant, double step_m);

struct Alongside {
    int first = 0, last = 0;  // points of trace a, inclusive
    // Where the distance crosses the width, between the points either side
    // of the run (linearly), or at its end points where the trace ends.
    double from_m = 0.0, to_m = 0.0;
    Vec2 from, to;
    double gap_m = 0.0;  // the least distance to trace b over the run's points
    int section_b = 0;   // of trace b, nearest the run's first point
    bool same_direction = false;
};

// The runs of trace a's points nearer than `width_m` to trace b, one or more
// steps long, with whether the trucks drive them the same way.
// Into `runs` (cleared first), whose memory a caller keeps from pair to pair.
void alongside_runs(const Trace& a, const Trace& b, double width_m, std::vector<Alongside>& runs);
std::vector<Alongside> alongside_runs(const Trace& a, const Trace& b, double width_m);

}  // namespace haulpath
