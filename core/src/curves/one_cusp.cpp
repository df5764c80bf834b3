#include "haulpath/curves/one_cusp.h"

#include <cmath>

namespace haulpath {
namespace {

constexpr double kTangentEps = 1e-12;  // squared, in turning radii

struct Arc {
    Steer steer;
    double turn_rad;
};

// The shape of a one-cusp approach, in turning radii: forward arcs and straight
// to the cusp, then the reverse arc into the dump.
struct Shape {
    Arc first;
    double straight = 0.0;  // CSC|C forms only
    Arc second;             // a quarter turn for CSC|C forms
    Arc reverse;
};

Path forward_path(const Pose& from, const Shape& s, double r, bool has_straight) {
    Path path;
    path.start = from;
    path.turning_radius_m = r;
    path.push(s.first.steer, Gear::Forward, s.first.turn_rad * r);
    if (has_straight) path.push(Steer::Straight, Gear::Forward, s.straight * r);
    path.push(s.second.steer, Gear::Forward, s.second.turn_rad * r);
    return path;
}

ReverseApproach assemble(const Pose& from, const Shape& s, double r, bool has_straight) {
    ReverseApproach out;
    out.forward = forward_path(from, s, r, has_straight);
    out.reverse_point = out.forward.end_pose();
    out.reverse.start = out.reverse_point;
    out.reverse.turning_radius_m = r;
    out.reverse.push(s.reverse.steer, Gear::Reverse, s.reverse.turn_rad * r);
    return out;
}

// X S Y(90) | Z. The reverse arc Z runs on the dump's turning circle on side Z;
// the quarter turn Y is the other hand. Seen from the dump's circle, the straight
// is one of its tangents: it stops two radii short of the tangent point, and the
// quarter turn then brings the truck onto the circle at the cusp. So the straight
// is the common tangent of the start's X circle and the dump's circle (taken with
// hand Y), shortened by two radii.
std::optional<Shape> csc_cusp(const Pose& from, const Pose& dump, double r, Steer x, Steer z) {
    const Steer y = z == Steer::Right ? Steer::Left : Steer::Right;
    const double kx = x == Steer::Left ? 1.0 : -1.0;
    const double kz = z == Steer::Left ? 1.0 : -1.0;
    const Vec2 h0 = direction(from.heading_rad);
    const Vec2 hd = direction(dump.heading_rad);
    const Vec2 start_centre = (1.0 / r) * from.position() + kx * perp(h0);
    const Vec2 dump_centre = (1.0 / r) * dump.position() + kz * perp(hd);
    const Vec2 v = dump_centre - start_centre;
    const double d2 = dot(v, v);

    Vec2 u;        // direction of the straight
    double tangent;  // length of the full common tangent
    if (x == y) {
        tangent = std::sqrt(d2);
        if (tangent < 1e-12) return std::nullopt;
        u = (1.0 / tangent) * v;
    } else {
        double p2 = d2 - 4.0;
        if (p2 < 0.0) {
            if (p2 < -kTangentEps) return std::nullopt;
            p2 = 0.0;
        }
        tangent = std::sqrt(p2);
        // v = p*u + 2*ky*perp(u) for a start circle of hand x = -y.
        const double ky = y == Steer::Left ? 1.0 : -1.0;
        u = {(tangent * v.x_m + 2.0 * ky * v.y_m) / d2, (-2.0 * ky * v.x_m + tangent * v.y_m) / d2};
    }
    const double straight = tangent - 2.0;
    if (straight < -1e-12) return std::nullopt;

    // After the quarter turn the truck faces along the dump circle's tangent at
    // the cusp; reversing with hand z then turns it to the dump heading.
    const Vec2 facing = z == Steer::Right ? perp(u) : -1.0 * perp(u);
    Shape s;
    s.first = {x, x == Steer::Left ? ccw_angle_rad(h0, u) : ccw_angle_rad(u, h0)};
    s.straight = std::fmax(0.0, straight);
    s.second = {y, kHalfPi};
    // Reversing on a right arc turns the truck counter-clockwise, on a left arc clockwise.
    s.reverse = {z, z == Steer::Right ? ccw_angle_rad(facing, hd) : ccw_angle_rad(hd, facing)};
    return s;
}

// X Y | X (the paper's LR|L and RL|R): two forward arcs of opposite hands, the
// cusp, then reversing on the dump's circle of hand X. The middle circle touches
// both the start's X circle and that circle, so its centre is two radii from each.
std::optional<Shape> cc_cusp(const Pose& from, const Pose& dump, double r, Steer x) {
    const double k = x == Steer::Left ? 1.0 : -1.0;
    const Steer y = x == Steer::Left ? Steer::Right : Steer::Left;
    const Vec2 h0 = direction(from.heading_rad);
    const Vec2 hd = direction(dump.heading_rad);
    const Vec2 start_centre = (1.0 / r) * from.position() + k * perp(h0);
    const Vec2 dump_centre = (1.0 / r) * dump.position() + k * perp(hd);
    const Vec2 v = dump_centre - start_centre;
    const double d2 = dot(v, v);
    if (d2 > 16.0) return std::nullopt;
    const double d = std::sqrt(d2);
    const Vec2 along = d > 1e-12 ? (1.0 / d) * v : h0;
    const double h = std::sqrt(std::fmax(0.0, 4.0 - d2 / 4.0));
    const Vec2 start_radial = (1.0 / r) * from.position() - start_centre;
    const Vec2 dump_radial = (1.0 / r) * dump.position() - dump_centre;

    std::optional<Shape> best;
    double best_total = INFINITY;
    for (double side : {1.0, -1.0}) {
        const Vec2 mid = start_centre + 0.5 * v + (side * h) * perp(along);
        const Vec2 touch = 0.5 * (start_centre + mid);  // first to second arc
        const Vec2 cusp = 0.5 * (mid + dump_centre);    // second arc to reverse arc
        Shape s;
        // Forward: left arcs run counter-clockwise about their centre. Reversing
        // runs the other way about the dump's circle.
        if (x == Steer::Left) {
            s.first = {x, ccw_angle_rad(start_radial, touch - start_centre)};
            s.second = {y, ccw_angle_rad(cusp - mid, touch - mid)};
            s.reverse = {x, ccw_angle_rad(dump_radial, cusp - dump_centre)};
        } else {
            s.first = {x, ccw_angle_rad(touch - start_centre, start_radial)};
            s.second = {y, ccw_angle_rad(touch - mid, cusp - mid)};
            s.reverse = {x, ccw_angle_rad(cusp - dump_centre, dump_radial)};
        }
        const double total = s.first.turn_rad + s.second.turn_rad + s.reverse.turn_rad;
        if (total < best_total) {
            best_total = total;
            best = s;
        }
    }
    return best;
}

std::optional<Shape> shape_of(const Pose& from, const Pose& dump, double r, ReverseForm form) {
    switch (form) {
        case ReverseForm::LSL_R: return csc_cusp(from, dump, r, Steer::Left, Steer::Right);
        case ReverseForm::LSR_L: return csc_cusp(from, dump, r, Steer::Left, Steer::Left);
        case ReverseForm::RSL_R: return csc_cusp(from, dump, r, Steer::Right, Steer::Right);
        case ReverseForm::RSR_L: return csc_cusp(from, dump, r, Steer::Right, Steer::Left);
        case ReverseForm::LR_L: return cc_cusp(from, dump, r, Steer::Left);
        case ReverseForm::RL_R: return cc_cusp(from, dump, r, Steer::Right);
    }
    return std::nullopt;
}

double shape_length(const Shape& s) {
    return s.first.turn_rad + s.straight + s.second.turn_rad + s.reverse.turn_rad;
}

bool has_straight(ReverseForm form) { return form != ReverseForm::LR_L && form != ReverseForm::RL_R; }

// Shortest among `forms`; false when none exists.
bool shortest_of(const Pose& from, const Pose& dump, double r, std::initializer_list<ReverseForm> forms,
                 ReverseApproach& out) {
    std::optional<Shape> best;
    ReverseForm best_form = ReverseForm::LSL_R;
    for (ReverseForm form : forms) {
        const std::optional<Shape> s = shape_of(from, dump, r, form);
        if (s && (!best || shape_length(*s) < shape_length(*best))) {
            best = s;
            best_form = form;
        }
    }
    if (!best) return false;
    out = assemble(from, *best, r, has_straight(best_form));
    return true;
}

}  // namespace

const char* reverse_form_name(ReverseForm form) {
    switch (form) {
        case ReverseForm::LSL_R: return "LSL|R";
        case ReverseForm::LSR_L: return "LSR|L";
        case ReverseForm::RSL_R: return "RSL|R";
        case ReverseForm::RSR_L: return "RSR|L";
        case ReverseForm::LR_L: return "LR|L";
        case ReverseForm::RL_R: return "RL|R";
    }
    return "?";
}

std::optional<ReverseApproach> reverse_form(const Pose& from, const Pose& dump, double turning_radius_m,
                                            ReverseForm form) {
    const std::optional<Shape> s = shape_of(from, dump, turning_radius_m, form);
    if (!s) return std::nullopt;
    return assemble(from, *s, turning_radius_m, has_straight(form));
}

ReverseApproach reverse_approach_paper(const Pose& from, const Pose& dump, double turning_radius_m,
                                       WordSet words) {
    const double r = turning_radius_m;
    ReverseApproach out;
    if (words == WordSet::All) {
        if (shortest_of(from, dump, r,
                        {ReverseForm::LSL_R, ReverseForm::LSR_L, ReverseForm::RSL_R, ReverseForm::RSR_L,
                         ReverseForm::LR_L, ReverseForm::RL_R},
                        out))
            return out;
    } else if (shortest_of(from, dump, r,
                           {ReverseForm::LSL_R, ReverseForm::LSR_L, ReverseForm::RSL_R, ReverseForm::RSR_L},
                           out)) {
        return out;
    }
    // When LSL|R fails its start and dump circles are under two radii apart, so
    // RL|R's are under four and it exists (and likewise RSR|L and LR|L).
    shortest_of(from, dump, r, {ReverseForm::LR_L, ReverseForm::RL_R}, out);
    return out;
}

ReverseApproach reverse_approach_pinned(const Pose& from, const Pose& reverse_point, const Pose& dump,
                                        double turning_radius_m, WordSet words) {
    ReverseApproach out;
    out.reverse_point = reverse_point;
    out.forward = dubins_shortest_path(from, reverse_point, turning_radius_m, words);
    // Driving a path backwards keeps each segment's side relative to the facing
    // direction, so the shortest reverse path from the reverse point to the dump
    // is the shortest forward path from the dump to the reverse point, run back.
    const Path back = dubins_shortest_path(dump, reverse_point, turning_radius_m, words);
    out.reverse.start = reverse_point;
    out.reverse.turning_radius_m = turning_radius_m;
    for (auto it = back.segments.rbegin(); it != back.segments.rend(); ++it)
        out.reverse.push(it->steer, Gear::Reverse, it->length_m);
    return out;
}

}  // namespace haulpath
