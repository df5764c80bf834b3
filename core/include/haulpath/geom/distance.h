#pragma once
// Exact distances between the pieces the clearance of a moving body reduces
// to: points, segments and circular arcs. Each gives the distance, where it is
// reached along the first curve (a parameter in [0, 1]), and the two closest
// points. An arc is the trace of a point turning about a centre.
#include "haulpath/geom/geometry.h"

namespace haulpath {

struct Arc {
    Vec2 centre;
    double radius_m = 0.0;
    double start_rad = 0.0;  // the angle of the arc's first point about the centre
    double sweep_rad = 0.0;  // signed: counter-clockwise when positive

    Vec2 at(double t) const;
};

// The arc a point traces when it turns by `sweep_rad` about `centre`.
Arc arc_of_point(Vec2 point, Vec2 centre, double sweep_rad);

struct Closest {
    double distance_m = 0.0;
    double t = 0.0;     // where along the first piece, from 0 at its start to 1 at its end
    Vec2 on_first;
    Vec2 on_second;
};

Closest point_segment(Vec2 p, Vec2 a, Vec2 b);
// The first piece is the segment a0-a1.
Closest segment_segment(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);
// The first piece is the arc.
Closest arc_segment(const Arc& arc, Vec2 b0, Vec2 b1);

// Whether the segments share a point (touching counts).
bool segments_meet(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);

}  // namespace haulpath
