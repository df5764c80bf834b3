#pragma once
// Where the forward path to the cusp loses its straight. Reversing on hand k,
// the forward path is often L S R (k left) or R S L (k right): a first arc on
// the truck's k circle, a straight, and a last arc on the other hand. As the
// cusp moves, the straight shrinks to nothing where the two arc circles touch;
// beyond, that word no longer exists and the forward path jumps to a longer
// one. The time a reverse point costs falls towards this edge, so its minimum
// often lies on it, in a basin too thin for a grid to see: the search walks it.
#include <cmath>

#include "haulpath/geom/geometry.h"
#include "haulpath/geom/path.h"

namespace haulpath {

class ArcArcEdge {
public:
    ArcArcEdge(const Pose& from, const Pose& dump, double turning_radius_m, Steer side);

    // The straight into the dump that puts the cusp of a reverse arc turning
    // `arc_rad` (whose cosine and sine are given) on the edge: branch +1 the
    // farther of the two, -1 the nearer. NaN where the circles cannot touch.
    // The circles are kept a hair apart, on the side where the straight exists,
    // so the shortest forward path there is the two-arc one.
    double straight_m(double cos_a, double sin_a, int branch) const;
    // Below zero where the circles cannot touch (m^2): the two branches meet
    // where it is zero.
    double room_m2(double cos_a) const;

    // The two-arc forward path to the cusp of that reverse shape: its arcs'
    // turns, each in [0, 2*pi). Where one passes a full turn the edge's
    // objective jumps.
    struct TwoArcs {
        double first_rad = 0.0;
        double last_rad = 0.0;
    };
    TwoArcs forward(double cos_a, double sin_a, double straight_m) const;
    double forward_m(const TwoArcs& arcs) const { return r_ * (arcs.first_rad + arcs.last_rad); }

private:
    // The last arc's circle, for the reverse shape (side, a, straight).
    Vec2 last_centre(double cos_a, double sin_a, double straight_m) const;

    double r_;
    double k_;        // +1 reversing on a left arc, -1 on a right one
    Vec2 dump_;
    Vec2 exit_;       // the dump's exit direction
    Vec2 normal_;     // its left normal
    Vec2 start_dir_;  // the truck's heading at the start
    Vec2 first_centre_;
    // The dump relative to the first circle, along the exit and its normal.
    double offset_along_m_;
    double offset_across_m_;
    double touch_m_;  // the centre distance kept: twice the radius, and a hair
};

}  // namespace haulpath
