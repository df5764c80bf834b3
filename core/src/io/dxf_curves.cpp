#include "dxf_curves.h"

#include <algorithm>
#include <cmath>

#include "haulpath/io/dxf_outlines.h"

namespace haulpath::dxf {

namespace {

// The longest a linear map stretches a vector: its largest singular value,
// from the sum of squares S and the determinant D as
// sqrt((S + sqrt(S^2 - 4 D^2)) / 2).
// Worked on the map scaled to its largest entry, so that no square
// overflows for an arc of a huge radius.
double stretch(Vec2 major, Vec2 minor) {
    const double scale = std::max({std::fabs(major.x_m), std::fabs(major.y_m), std::fabs(minor.x_m), std::fabs(minor.y_m)});
    if (!(scale > 0.0) || !std::isfinite(scale)) return scale;
    const Vec2 a = (1.0 / scale) * major, b = (1.0 / scale) * minor;
    const double s = dot(a, a) + dot(b, b);
    const double d = cross(a, b);
    return scale * std::sqrt(0.5 * (s + std::sqrt(std::max(0.0, s * s - 4.0 * d * d))));
}

// Appends the arc's points, its start first and its end left to the next part.
// An elliptical arc is an affine image of a circle's of the map's largest
// stretch, and no affine map moves a chord further from its arc than that
// stretch times the circle's sagitta: so the circle's chord count holds.
bool append_arc(std::vector<Vec2>& points, const EllipticArc& arc, std::size_t most, std::size_t least_chords) {
    const std::size_t room = most + 1 - std::min(points.size(), most + 1);
    const std::size_t chords = std::max(least_chords, arc_chord_count(stretch(arc.major, arc.minor),
                                                                      std::fabs(arc.sweep_rad), room + 1));
    points.push_back(arc.from);
    for (std::size_t i = 1; i < chords; ++i) {
        points.push_back(arc.at(arc.start_rad + arc.sweep_rad * static_cast<double>(i) / static_cast<double>(chords)));
        if (points.size() > most) return false;
    }
    if (points.size() > most) return false;
    return true;
}

double segment_distance_m(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    const double u = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return norm(p - (a + u * ab));
}

// Appends the spline's points, its start first and its end left to the next
// part. Each knot span is halved until the curve at a quarter, a half and
// three quarters of each piece lies within the sagitta of its chord; a
// polynomial piece between knots bends smoothly, so that this holds between
// them too.
bool append_spline(std::vector<Vec2>& points, const SplineCurve& spline, std::size_t most) {
    constexpr int kLeastDepth = 2;  // every span in four at least
    constexpr int kMostDepth = 20;
    struct Piece {
        double u0, u1;
        Vec2 p0, p1;
        int depth;
    };
    // Each span is drawn in four at the least: a spline of more spans than
    // that leaves room for fails at once, undrawn.
    std::size_t spans = 0;
    for (std::size_t k = static_cast<std::size_t>(spline.degree); k < spline.control.size(); ++k)
        spans += spline.knots[k + 1] > spline.knots[k] ? 1 : 0;
    if (points.size() + 4 * spans > most) return false;
    std::vector<Piece> stack;
    for (std::size_t k = static_cast<std::size_t>(spline.degree); k < spline.control.size(); ++k) {
        const double u0 = spline.knots[k], u1 = spline.knots[k + 1];
        if (!(u1 > u0)) continue;
        stack.push_back({u0, u1, spline.at(u0), spline.at(u1), 0});
        while (!stack.empty()) {
            const Piece piece = stack.back();
            stack.pop_back();
            const double um = 0.5 * (piece.u0 + piece.u1);
            const Vec2 pm = spline.at(um);
            double off_m = segment_distance_m(pm, piece.p0, piece.p1);
            for (const double f : {0.25, 0.75})
                off_m = std::max(off_m, segment_distance_m(spline.at(piece.u0 + f * (piece.u1 - piece.u0)), piece.p0,
                                                           piece.p1));
            if (piece.depth < kMostDepth && (piece.depth < kLeastDepth || off_m > kArcSagittaM) && um > piece.u0 &&
                um < piece.u1) {
                // The second half is pushed first, so that the first is drawn first.
                stack.push_back({um, piece.u1, pm, piece.p1, piece.depth + 1});
                stack.push_back({piece.u0, um, piece.p0, pm, piece.depth + 1});
                continue;
            }
            points.push_back(piece.p0);
            if (points.size() > most) return false;
        }
    }
    return true;
}

}  // namespace

Placement Placement::then(const Placement& outer) const {
    Placement p;
    p.xx = outer.xx * xx + outer.xy * yx;
    p.xy = outer.xx * xy + outer.xy * yy;
    p.yx = outer.yx * xx + outer.yy * yx;
    p.yy = outer.yx * xy + outer.yy * yy;
    p.offset = outer(offset);
    return p;
}

Placement Placement::mirror_x() {
    Placement p;
    p.xx = -1.0;
    return p;
}

Placement Placement::of(double scale_x, double scale_y, double rotation_rad, Vec2 move) {
    const double c = std::cos(rotation_rad), s = std::sin(rotation_rad);
    Placement p;
    p.xx = c * scale_x;
    p.xy = -s * scale_y;
    p.yx = s * scale_x;
    p.yy = c * scale_y;
    p.offset = move;
    return p;
}

Vec2 EllipticArc::at(double t_rad) const { return centre + std::cos(t_rad) * major + std::sin(t_rad) * minor; }

void EllipticArc::set_ends() {
    from = at(start_rad);
    to = at(start_rad + sweep_rad);
}

// De Boor's algorithm, in homogeneous coordinates when the spline is rational
// (Piegl and Tiller, The NURBS Book, algorithm A4.1).
Vec2 SplineCurve::at(double u) const {
    const std::size_t p = static_cast<std::size_t>(degree);
    const std::size_t n = control.size();
    u = std::clamp(u, first_u(), last_u());
    // The span k with knots[k] <= u < knots[k + 1], p <= k < n; the last
    // non-empty one at the end of the domain.
    std::size_t k = static_cast<std::size_t>(std::upper_bound(knots.begin() + static_cast<std::ptrdiff_t>(p),
                                                              knots.begin() + static_cast<std::ptrdiff_t>(n), u) -
                                             knots.begin());
    k = std::clamp<std::size_t>(k == 0 ? 0 : k - 1, p, n - 1);
    while (k > p && !(knots[k + 1] > knots[k])) --k;
    double x[12], y[12], w[12];  // degree 11 at the most
    for (std::size_t j = 0; j <= p; ++j) {
        const std::size_t i = k - p + j;
        const double weight = weights.empty() ? 1.0 : weights[i];
        x[j] = weight * control[i].x_m;
        y[j] = weight * control[i].y_m;
        w[j] = weight;
    }
    for (std::size_t r = 1; r <= p; ++r) {
        for (std::size_t j = p; j >= r; --j) {
            const std::size_t i = k - p + j;
            const double span = knots[i + p - r + 1] - knots[i];
            const double a = span > 0.0 ? (u - knots[i]) / span : 0.0;
            x[j] = (1.0 - a) * x[j - 1] + a * x[j];
            y[j] = (1.0 - a) * y[j - 1] + a * y[j];
            w[j] = (1.0 - a) * w[j - 1] + a * w[j];
        }
    }
    return {x[p] / w[p], y[p] / w[p]};
}

Vec2 Curve::start() const {
    if (parts.empty()) return {};
    return std::visit(
        [](const auto& part) -> Vec2 {
            using T = std::decay_t<decltype(part)>;
            if constexpr (std::is_same_v<T, LinePart>) return part.from;
            else if constexpr (std::is_same_v<T, EllipticArc>) return part.from;
            else return part.at(part.first_u());
        },
        parts.front());
}

Vec2 Curve::end() const {
    if (parts.empty()) return {};
    return std::visit(
        [](const auto& part) -> Vec2 {
            using T = std::decay_t<decltype(part)>;
            if constexpr (std::is_same_v<T, LinePart>) return part.to;
            else if constexpr (std::is_same_v<T, EllipticArc>) return part.to;
            else return part.at(part.last_u());
        },
        parts.back());
}

EllipticArc bulge_arc(Vec2 from, Vec2 to, double bulge) {
    const double chord_m = norm(to - from);
    const double sweep_rad = 4.0 * std::atan(bulge);
    const double abs_bulge = std::fabs(bulge);
    // r = c (1 + b^2) / 4|b| and the centre's offset from the chord's middle,
    // c (1 - b^2) / 4b, written so that no b^2 can overflow.
    const double radius_m = 0.25 * chord_m * (abs_bulge + 1.0 / abs_bulge);
    const double offset_m = 0.25 * chord_m * (1.0 / bulge - bulge);
    const Vec2 along = (1.0 / chord_m) * (to - from);
    EllipticArc arc;
    arc.centre = 0.5 * (from + to) + offset_m * perp(along);
    arc.major = {radius_m, 0.0};
    arc.minor = {0.0, radius_m};
    arc.start_rad = std::atan2(from.y_m - arc.centre.y_m, from.x_m - arc.centre.x_m);
    arc.sweep_rad = sweep_rad;
    arc.from = from;
    arc.to = to;
    return arc;
}

Curve placed(const Curve& curve, const Placement& placement) {
    Curve out;
    out.closed = curve.closed;
    out.parts.reserve(curve.parts.size());
    for (const CurvePart& part : curve.parts) {
        std::visit(
            [&](const auto& p) {
                using T = std::decay_t<decltype(p)>;
                if constexpr (std::is_same_v<T, LinePart>) {
                    out.parts.push_back(LinePart{placement(p.from), placement(p.to)});
                } else if constexpr (std::is_same_v<T, EllipticArc>) {
                    EllipticArc arc = p;
                    arc.centre = placement(p.centre);
                    arc.major = placement.linear(p.major);
                    arc.minor = placement.linear(p.minor);
                    arc.from = placement(p.from);
                    arc.to = placement(p.to);
                    out.parts.push_back(arc);
                } else {
                    // A B-spline's points are affine combinations of its
                    // control points (weights and all), so that placing them
                    // places the curve.
                    SplineCurve spline = p;
                    for (Vec2& c : spline.control) c = placement(c);
                    out.parts.push_back(std::move(spline));
                }
            },
            part);
    }
    return out;
}

std::vector<Vec2> drawn_points(const Curve& curve, std::size_t most) {
    std::vector<Vec2> points;
    // A whole circle or ellipse alone is an outline of three chords at least.
    const std::size_t least_chords = curve.closed && curve.parts.size() == 1 ? 3 : 1;
    for (const CurvePart& part : curve.parts) {
        const bool room = std::visit(
            [&](const auto& p) {
                using T = std::decay_t<decltype(p)>;
                if constexpr (std::is_same_v<T, LinePart>) {
                    points.push_back(p.from);
                    return points.size() <= most;
                } else if constexpr (std::is_same_v<T, EllipticArc>) {
                    return append_arc(points, p, most, least_chords);
                } else {
                    return append_spline(points, p, most);
                }
            },
            part);
        if (!room) return {};
    }
    if (!curve.closed) {
        points.push_back(curve.end());
        if (points.size() > most) return {};
    }
    return points;
}

}  // namespace haulpath::dxf

namespace haulpath {

std::size_t arc_chord_count(double radius_m, double sweep_rad, std::size_t most) {
    most = std::max<std::size_t>(most, 1);
    if (!(radius_m > 0.0) || !(sweep_rad > 0.0) || !std::isfinite(radius_m) || !std::isfinite(sweep_rad)) return 1;
    // A chord spanning an angle a lies r (1 - cos(a/2)) = 2 r sin^2(a/4) from
    // its arc at the most; written with the sine, which keeps its precision
    // when the radius is huge and the angle tiny.
    const double ratio = kArcSagittaM / (2.0 * radius_m);
    if (ratio >= 1.0) return 1;
    const double widest_rad = 4.0 * std::asin(std::sqrt(ratio));
    const double needed = std::ceil(sweep_rad / widest_rad);
    if (!(needed < static_cast<double>(most))) return most;
    std::size_t chords = std::max<std::size_t>(1, static_cast<std::size_t>(needed));
    // The ceiling can land a hair short of the bound in floating point.
    const auto sagitta_m = [&](std::size_t n) {
        const double s = std::sin(sweep_rad / (4.0 * static_cast<double>(n)));
        return 2.0 * radius_m * s * s;
    };
    while (chords < most && sagitta_m(chords) > kArcSagittaM) ++chords;
    return chords;
}

}  // namespace haulpath
