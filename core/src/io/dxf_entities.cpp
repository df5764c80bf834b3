#include "dxf_entities.h"

#include <algorithm>
#include <cmath>

#include "dxf_groups.h"
#include "haulpath/scene/limits.h"

namespace haulpath::dxf {

namespace {

constexpr std::size_t kMostVertices = limits::kMaxOutlineVertices;
// The highest degree a spline is read at: CAD programs draw cubics, and
// rarely up to degree 11.
constexpr long kMostSplineDegree = 11;

std::optional<double> first(const Entity& entity, int code) {
    for (const auto& [c, v] : entity.values)
        if (c == code) return v;
    return std::nullopt;
}

std::vector<double> every(const Entity& entity, int code) {
    std::vector<double> out;
    for (const auto& [c, v] : entity.values)
        if (c == code) out.push_back(v);
    return out;
}

Drawn problem(const Entity& entity, std::string why) {
    Drawn d;
    d.kind = Drawn::Kind::Problem;
    d.source = entity.source;
    d.problem = std::move(why);
    return d;
}

Drawn curve(const CadSource& source, Curve c) {
    Drawn d;
    d.kind = Drawn::Kind::Curve;
    d.source = source;
    d.curve = std::move(c);
    return d;
}

void normal_of(const Entity& entity, double normal[3]) {
    normal[0] = first(entity, 210).value_or(0.0);
    normal[1] = first(entity, 220).value_or(0.0);
    normal[2] = first(entity, 230).value_or(1.0);
}

// An angle's turn from `start` to `end`, counter-clockwise, in (0, period];
// none when they are the same.
std::optional<double> turn_between(double start, double end, double period) {
    double d = std::fmod(end - start, period);
    if (d < 0.0) d += period;
    if (d == 0.0) return end == start ? std::nullopt : std::optional<double>(period);
    return d;
}

Drawn line_drawn(const Entity& entity, double unit) {
    const auto x0 = first(entity, 10), y0 = first(entity, 20), x1 = first(entity, 11), y1 = first(entity, 21);
    if (!x0 || !y0 || !x1 || !y1) return problem(entity, "a line without its start or end point");
    Curve c;
    c.parts.push_back(LinePart{{*x0 * unit, *y0 * unit}, {*x1 * unit, *y1 * unit}});
    return curve(entity.source, std::move(c));
}

Drawn arc_drawn(const Entity& entity, double unit) {
    const auto x = first(entity, 10), y = first(entity, 20), r = first(entity, 40), a0 = first(entity, 50),
               a1 = first(entity, 51);
    if (!x || !y || !r || !a0 || !a1) return problem(entity, "an arc without its centre, radius or end angles");
    const double radius_m = *r * unit;
    if (!(radius_m > 0.0)) return problem(entity, "an arc of radius " + metres(radius_m));
    double normal[3];
    normal_of(entity, normal);
    if (!in_plan(normal)) return problem(entity, not_in_plan(normal));
    const std::optional<double> sweep_deg = turn_between(*a0, *a1, 360.0);
    if (!sweep_deg) return problem(entity, "an arc that starts where it ends, of no length");
    EllipticArc arc;
    arc.centre = {*x * unit, *y * unit};
    arc.major = {radius_m, 0.0};
    arc.minor = {0.0, radius_m};
    arc.start_rad = std::fmod(*a0, 360.0) * kPi / 180.0;
    arc.sweep_rad = *sweep_deg * kPi / 180.0;
    arc.set_ends();
    Curve c;
    c.parts.push_back(arc);
    // Its angles are counter-clockwise in its own plane: seen from below,
    // clockwise in plan.
    if (normal[2] < 0.0) c = placed(c, Placement::mirror_x());
    return curve(entity.source, std::move(c));
}

Drawn ellipse_drawn(const Entity& entity, double unit) {
    const auto x = first(entity, 10), y = first(entity, 20), mx = first(entity, 11), my = first(entity, 21),
               ratio = first(entity, 40);
    if (!x || !y || !mx || !my || !ratio) return problem(entity, "an ellipse without its centre, axis or axis ratio");
    if (!(*ratio > 0.0 && *ratio <= 1.0))
        return problem(entity, "an ellipse whose minor axis is " + number_text(*ratio) +
                                   " of its major (group 40): it must be greater than 0 and at most 1");
    const Vec2 major{*mx * unit, *my * unit};
    if (!(norm(major) > 0.0)) return problem(entity, "an ellipse whose major axis has no length");
    double normal[3];
    normal_of(entity, normal);
    if (!in_plan(normal)) return problem(entity, not_in_plan(normal));
    const double t0 = first(entity, 41).value_or(0.0), t1 = first(entity, 42).value_or(2.0 * kPi);
    const std::optional<double> sweep = turn_between(t0, t1, 2.0 * kPi);
    if (!sweep) return problem(entity, "an elliptical arc that starts where it ends, of no length");
    EllipticArc arc;
    arc.centre = {*x * unit, *y * unit};
    arc.major = major;
    // The minor axis is the major turned a quarter about the extrusion.
    arc.minor = (*ratio * (normal[2] < 0.0 ? -1.0 : 1.0)) * perp(major);
    arc.start_rad = std::fmod(t0, 2.0 * kPi);
    arc.sweep_rad = *sweep;
    arc.set_ends();
    Curve c;
    c.closed = *sweep >= 2.0 * kPi - 1e-12;
    c.parts.push_back(arc);
    return curve(entity.source, std::move(c));
}

Drawn spline_drawn(const Entity& entity, double unit) {
    if (entity.overflow) return problem(entity, "more control points than the " + std::to_string(kMostVertices) + " a spline may have");
    const std::vector<double> xs = every(entity, 10), ys = every(entity, 20);
    if (xs.empty() && !every(entity, 11).empty())
        return problem(entity, "a spline drawn through fit points alone, with no control points, is not read; "
                               "convert it to a polyline in CAD");
    if (xs.size() != ys.size()) return problem(entity, "a control point lacks its x or y coordinate");
    const std::optional<double> degree_value = first(entity, 71);
    if (!degree_value) return problem(entity, "a spline without its degree (group 71)");
    const bool whole_degree = *degree_value >= 1.0 && *degree_value <= static_cast<double>(kMostSplineDegree) &&
                              *degree_value == std::floor(*degree_value);
    const long degree = whole_degree ? static_cast<long>(*degree_value) : 0;
    if (!whole_degree)
        return problem(entity, "a spline of degree " + number_text(*degree_value) + " (group 71): it must be from 1 to " +
                                   std::to_string(kMostSplineDegree));
    if (xs.size() > kMostVertices)
        return problem(entity, "more control points than the " + std::to_string(kMostVertices) + " a spline may have");
    if (xs.size() < static_cast<std::size_t>(degree) + 1)
        return problem(entity, "a spline of degree " + std::to_string(degree) + " needs " + std::to_string(degree + 1) +
                                   " control points at least, and has " + std::to_string(xs.size()));
    SplineCurve spline;
    spline.degree = static_cast<int>(degree);
    spline.knots = every(entity, 40);
    const std::size_t knots_needed = xs.size() + static_cast<std::size_t>(degree) + 1;
    if (spline.knots.size() != knots_needed)
        return problem(entity, "a spline of degree " + std::to_string(degree) + " with " + std::to_string(xs.size()) +
                                   " control points needs " + std::to_string(knots_needed) + " knots, and has " +
                                   std::to_string(spline.knots.size()));
    if (!std::is_sorted(spline.knots.begin(), spline.knots.end()))
        return problem(entity, "its knots (group 40) do not rise from one to the next");
    if (!(spline.knots[xs.size()] > spline.knots[static_cast<std::size_t>(degree)]))
        return problem(entity, "a spline whose knots span nothing");
    spline.weights = every(entity, 41);
    if (!spline.weights.empty()) {
        if (spline.weights.size() != xs.size())
            return problem(entity, std::to_string(spline.weights.size()) + " weights (group 41) for " +
                                       std::to_string(xs.size()) + " control points");
        if (!std::all_of(spline.weights.begin(), spline.weights.end(), [](double w) { return w > 0.0; }))
            return problem(entity, "a weight (group 41) that is not greater than 0");
    }
    for (std::size_t i = 0; i < xs.size(); ++i) spline.control.push_back({xs[i] * unit, ys[i] * unit});
    // Drawn in the world's plane: a spline's z, and a 3D one's heights, are
    // left out, as a 3D polyline's are.
    Curve c;
    c.parts.push_back(std::move(spline));
    return curve(entity.source, std::move(c));
}

Drawn insert_drawn(const Entity& entity, double unit) {
    if (entity.name.empty()) return problem(entity, "a block reference that names no block (group 2)");
    const auto x = first(entity, 10), y = first(entity, 20);
    if (!x || !y) return problem(entity, "a block reference without its insertion point");
    double normal[3];
    normal_of(entity, normal);
    if (!in_plan(normal)) return problem(entity, not_in_plan(normal));
    InsertRef ref;
    ref.block = entity.name;
    ref.at = {*x * unit, *y * unit};
    ref.scale_x = first(entity, 41).value_or(1.0);
    ref.scale_y = first(entity, 42).value_or(1.0);
    if (ref.scale_x == 0.0 || ref.scale_y == 0.0)
        return problem(entity, "a block reference scaled by 0 (group " + std::string(ref.scale_x == 0.0 ? "41" : "42") +
                                   "), which draws nothing");
    ref.rotation_rad = std::fmod(first(entity, 50).value_or(0.0), 360.0) * kPi / 180.0;
    const double columns = first(entity, 70).value_or(1.0), rows = first(entity, 71).value_or(1.0);
    if (columns < 1.0 || rows < 1.0 || columns != std::floor(columns) || rows != std::floor(rows) || columns > 1e6 ||
        rows > 1e6)
        return problem(entity, "a block reference copied in " + number_text(columns) + " columns and " +
                                   number_text(rows) + " rows (groups 70, 71): each must be a whole number from 1");
    ref.columns = static_cast<long>(columns);
    ref.rows = static_cast<long>(rows);
    ref.column_step_m = first(entity, 44).value_or(0.0) * unit;
    ref.row_step_m = first(entity, 45).value_or(0.0) * unit;
    ref.mirrored = normal[2] < 0.0;
    Drawn d;
    d.kind = Drawn::Kind::Insert;
    d.source = entity.source;
    d.insert = std::move(ref);
    return d;
}

}  // namespace

bool read_from_values(const std::string& type) {
    return type == "LINE" || type == "ARC" || type == "ELLIPSE" || type == "SPLINE" || type == "INSERT";
}

Drawn drawn_from_values(const Entity& entity, double metres_per_unit) {
    if (!entity.problem.empty()) return problem(entity, entity.problem);
    Drawn d;
    if (entity.type == "LINE") d = line_drawn(entity, metres_per_unit);
    else if (entity.type == "ARC") d = arc_drawn(entity, metres_per_unit);
    else if (entity.type == "ELLIPSE") d = ellipse_drawn(entity, metres_per_unit);
    else if (entity.type == "SPLINE") d = spline_drawn(entity, metres_per_unit);
    else d = insert_drawn(entity, metres_per_unit);
    // A length too large once in metres (a drawing in miles) is refused, not
    // left to overflow.
    if (d.kind == Drawn::Kind::Curve || d.kind == Drawn::Kind::Insert) {
        for (const auto& [code, value] : entity.values) {
            const bool length = code == 10 || code == 20 || code == 11 || code == 21 || code == 44 || code == 45 ||
                                (code == 40 && entity.type == "ARC");
            if (length && !std::isfinite(value * metres_per_unit))
                return problem(entity, "a coordinate too large in metres (group " + std::to_string(code) + ")");
        }
    }
    return d;
}

Drawn polyline_drawn(const CadSource& source, std::vector<PolylineVertex> raw, bool closed_flag) {
    Drawn d;
    d.source = source;
    // A vertex repeated at once draws nothing; its bulge was on a chord of no length.
    std::vector<PolylineVertex> vertices;
    for (const PolylineVertex& v : raw) {
        if (!vertices.empty() && vertices.back().p == v.p) {
            vertices.back().bulge = v.bulge;
        } else {
            vertices.push_back(v);
        }
    }
    // Ending where it began closes it, as a CAD user draws a shape by hand.
    bool closed = closed_flag;
    if (vertices.size() >= 2 && vertices.front().p == vertices.back().p) {
        vertices.pop_back();
        closed = true;
    }
    if (vertices.size() < 2) {
        d.problem = closed ? "fewer than 3 vertices" : "not closed";
        return d;
    }
    Curve c;
    c.closed = closed;
    const std::size_t segments = closed ? vertices.size() : vertices.size() - 1;
    for (std::size_t i = 0; i < segments; ++i) {
        const PolylineVertex& v = vertices[i];
        const Vec2 to = vertices[(i + 1) % vertices.size()].p;
        if (v.bulge == 0.0) c.parts.push_back(LinePart{v.p, to});
        else c.parts.push_back(bulge_arc(v.p, to, v.bulge));
    }
    d.kind = Drawn::Kind::Curve;
    d.curve = std::move(c);
    return d;
}

Drawn circle_drawn(const CadSource& source, Vec2 centre, double radius_m) {
    Drawn d;
    d.source = source;
    if (!(radius_m > 0.0)) {
        d.problem = "a circle of radius " + metres(radius_m);
        return d;
    }
    EllipticArc arc;
    arc.centre = centre;
    arc.major = {radius_m, 0.0};
    arc.minor = {0.0, radius_m};
    arc.sweep_rad = 2.0 * kPi;
    arc.set_ends();
    d.kind = Drawn::Kind::Curve;
    d.curve.closed = true;
    d.curve.parts.push_back(arc);
    return d;
}

bool in_plan(const double normal[3]) {
    return std::fabs(normal[0]) < 1e-9 && std::fabs(normal[1]) < 1e-9 && std::fabs(normal[2]) > 0.5;
}

std::string not_in_plan(const double normal[3]) {
    return "not drawn in plan (extrusion " + number_text(normal[0]) + ", " + number_text(normal[1]) + ", " +
           number_text(normal[2]) + ")";
}

}  // namespace haulpath::dxf
