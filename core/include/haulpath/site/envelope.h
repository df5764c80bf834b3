#pragma once
// The swept envelope: the region the truck's body covers along a path, forward
// and in reverse, as outlines, for drawing and for CAD. It is never smaller
// than the true region and reaches at most a tolerance beyond it. The
// clearance (clearance.h) is worked exactly and does not use it.
//
// On a straight the body translates, and the region is exactly the convex hull
// of the body at the two ends. On an arc the body turns about the arc's
// centre; a point the body covers there is in the body at the arc's start or
// is first reached through the outline's leading part (where the outline's
// outward normal faces the way it moves), so the region is the body at the
// start together with the sweep of that part. It is cut where its distance
// from the centre stops rising or falling; each such chain sweeps a region
// bounded by the chain at both ends and by two circles, drawn outside the
// outer circle (its tangents) and inside the inner one (its chords). The
// pieces are unioned with Clipper (Angus Johnson's, libpolyclipping) in
// integer coordinates.
#include <vector>

#include "haulpath/geom/path.h"
#include "haulpath/geom/polygon.h"
#include "haulpath/site/body.h"

namespace haulpath {

// 5 cm: well below what a screen or a CAD drawing of a haul road shows.
constexpr double kEnvelopeToleranceM = 0.05;
// A tighter tolerance is raised to this: the integer grid's own share
// (0.37 mm: growing the pieces and rounding them) must stay under half of it.
constexpr double kMinEnvelopeToleranceM = 0.002;
// The arc steps one envelope may take, over all its paths. Table 1's truck at
// 0.05 m steps 6.2 deg, so this covers 2,100 rad of turning, 60 km of arcs
// of 28.4 m; beyond it the steps grow and `excess_m` says by how much.
constexpr int kMaxEnvelopeArcSteps = 20000;

struct Envelope {
    // Closed outlines, even-odd (or non-zero) filled: outer outlines
    // counter-clockwise, holes clockwise. No two cross; they may touch at a vertex.
    std::vector<Polygon> outlines;
    // How far beyond the swept region the outlines may reach: at most the
    // tolerance, unless the arc steps were capped (kMaxEnvelopeArcSteps).
    double excess_m = 0.0;
    // False when the paths could not be enveloped (coordinates not finite, or
    // too far apart for the integer grid): `outlines` is then empty.
    bool ok = true;

    static bool is_hole(const Polygon& outline) { return twice_signed_area(outline) < 0.0; }
    // Outer outlines' area less the holes'.
    double area_m2() const;
    // Inside an odd number of outlines, or on one.
    bool contains(Vec2 point) const;
};

// The region `body` sweeps along `path`.
Envelope swept_envelope(const Path& path, const BodyShape& body, double tolerance_m = kEnvelopeToleranceM);
// The union of the regions swept along `paths` (a route variant's sections).
Envelope swept_envelope(const std::vector<const Path*>& paths, const BodyShape& body,
                        double tolerance_m = kEnvelopeToleranceM);

}  // namespace haulpath
