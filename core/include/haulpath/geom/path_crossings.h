#pragma once
// Where the traces of two paths meet, exactly. A path is straights and arcs of
// its turning radius, so its trace is pieces of lines and circles, and where
// two traces meet is where a line meets a line or a circle, or a circle meets
// a circle: in closed form, not by sampling. Each meeting gives where it is
// along both paths and the angle between the two tangents there; pieces that
// lie on the same line or circle give the stretch they share.
#include <cmath>
#include <vector>

#include "haulpath/geom/path.h"

namespace haulpath {

struct PathMeeting {
    Vec2 at;
    double along_a_m = 0.0;   // from the first path's start
    double along_b_m = 0.0;   // from the second's
    double angle_deg = 0.0;   // between the tangents' lines: 0 (along) to 90 (square)
    bool touching = false;    // the traces touch without crossing (tangent there)
};

struct PathOverlap {
    double from_a_m = 0.0, to_a_m = 0.0;  // the shared stretch along the first path
    double from_b_m = 0.0, to_b_m = 0.0;  // and along the second (in its own order)
    double length_m() const { return to_a_m - from_a_m; }
};

struct PathCrossings {
    std::vector<PathMeeting> meetings;  // by distance along the first path
    std::vector<PathOverlap> overlaps;
};

// Points nearer than this (in metres, along either path) are one meeting: a
// crossing at the joint of two pieces is found by both.
constexpr double kSameMeetingM = 1e-6;

// One piece of a path's trace: a line from p0 to p1, or an arc of `radius_m`
// about `centre` from angle phi0 through `sweep_rad` (signed), `length_m`
// long and starting `along_m` from the path's start; with its box.
struct PathPiece {
    bool arc = false;
    Vec2 p0, p1;
    Vec2 centre;
    double radius_m = 0.0, phi0_rad = 0.0, sweep_rad = 0.0;
    double along_m = 0.0, length_m = 0.0;
    double x0_m = 0.0, y0_m = 0.0, x1_m = 0.0, y1_m = 0.0;

    Vec2 at(double s) const {
        if (!arc) return p0 + s * (p1 - p0);
        const double phi = phi0_rad + s * sweep_rad;
        return {centre.x_m + radius_m * std::cos(phi), centre.y_m + radius_m * std::sin(phi)};
    }
    // The direction of the trace at s (either way along it: only its line matters).
    Vec2 tangent(double s) const {
        if (!arc) return p1 - p0;
        const double phi = phi0_rad + s * sweep_rad;
        return {-std::sin(phi), std::cos(phi)};
    }
    // Where angle `phi` falls along the arc, from 0 to 1; negative when off it.
    double param_of_angle(double phi_rad) const;
};

// A path's pieces, worked out once for a path met with many others.
std::vector<PathPiece> path_pieces(const Path& path);

PathCrossings path_crossings(const Path& a, const Path& b);
PathCrossings path_crossings(const std::vector<PathPiece>& a, const std::vector<PathPiece>& b);

}  // namespace haulpath
