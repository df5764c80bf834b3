#pragma once
// The lines and curves a DXF entity draws (straights, arcs and elliptical
// arcs, B-splines), placed in the drawing by a block reference's affine
// placement and drawn as points no chord of which lies further than
// kArcSagittaM from the curve.
#include <cstddef>
#include <variant>
#include <vector>

#include "haulpath/geom/geometry.h"

namespace haulpath::dxf {

// p -> L p + offset: a block reference's scale, rotation and insertion, or a
// mirror for an entity seen from below.
struct Placement {
    double xx = 1.0, xy = 0.0, yx = 0.0, yy = 1.0;  // L, by rows
    Vec2 offset;

    Vec2 operator()(Vec2 p) const { return {xx * p.x_m + xy * p.y_m + offset.x_m, yx * p.x_m + yy * p.y_m + offset.y_m}; }
    Vec2 linear(Vec2 v) const { return {xx * v.x_m + xy * v.y_m, yx * v.x_m + yy * v.y_m}; }
    // This placement, then `outer`.
    Placement then(const Placement& outer) const;

    static Placement mirror_x();
    // Scale about the origin, then rotation, then a move.
    static Placement of(double scale_x, double scale_y, double rotation_rad, Vec2 move);
};

struct LinePart {
    Vec2 from, to;
};

// The points centre + cos(t) major + sin(t) minor for t from start_rad over
// sweep_rad: a circle's arc when major and minor are square and of one length,
// an ellipse's otherwise, and any of them under an affine placement.
// Its end points are kept as given (a polyline's vertices exactly, where the
// parametric form would round them, or lose them for an arc of a huge radius).
struct EllipticArc {
    Vec2 centre, major, minor;
    double start_rad = 0.0, sweep_rad = 0.0;
    Vec2 from, to;

    Vec2 at(double t_rad) const;
    // The ends from the parametric form.
    void set_ends();
};

// A B-spline of `degree`, rational when it has weights (one per control
// point), over its knots from knots[degree] to knots[control.size()].
struct SplineCurve {
    int degree = 3;
    std::vector<double> knots;
    std::vector<Vec2> control;
    std::vector<double> weights;  // empty: all 1

    Vec2 at(double u) const;
    double first_u() const { return knots[static_cast<std::size_t>(degree)]; }
    double last_u() const { return knots[control.size()]; }
};

using CurvePart = std::variant<LinePart, EllipticArc, SplineCurve>;

// One entity's line: its parts end to end.
struct Curve {
    std::vector<CurvePart> parts;
    bool closed = false;  // drawn as an outline (its last part ends where its first begins)

    Vec2 start() const;
    Vec2 end() const;
};

// The arc of a circle from `from` to `to` whose bulge (a polyline vertex's
// group 42) is the tangent of a quarter of its signed turn.
EllipticArc bulge_arc(Vec2 from, Vec2 to, double bulge);

Curve placed(const Curve& curve, const Placement& placement);

// The curve as points within kArcSagittaM of it, in order; a closed curve's
// last point (its first) is left out. Empty when it would take more than
// `most` points.
std::vector<Vec2> drawn_points(const Curve& curve, std::size_t most);

}  // namespace haulpath::dxf
