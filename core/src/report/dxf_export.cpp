#include "haulpath/report/dxf_export.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>

#include "haulpath/report/crossing_text.h"
#include "haulpath/decision/ground_freed.h"
#include "haulpath/scene/envelopes.h"
#include "haulpath/scene/layout_layers.h"
#include "report_text.h"

namespace haulpath {
namespace {

// DXF is a list of (group code, value) lines.
class DxfWriter {
public:
    void pair(int code, std::string_view value) {
        integer_line(code);
        text_ += value;
        text_ += '\n';
    }
    void number(int code, double value) {
        integer_line(code);
        // Fixed to 1e-6 m: CAD readers differ on exponents. std::to_chars
        // writes what printf's "%.6f" does, without its locale or its cost.
        std::array<char, 400> digits;
        const auto end = std::to_chars(digits.data(), digits.data() + digits.size(),
                                       std::fabs(value) < 5e-7 ? 0.0 : value, std::chars_format::fixed, 6);
        text_.append(digits.data(), static_cast<std::size_t>(end.ptr - digits.data()));
        text_ += '\n';
    }
    void integer(int code, int value) {
        integer_line(code);
        integer_line(value);
    }
    // A position: its x at `code`, its y at code + 10, in the site's grid
    // (the scene holds positions less its origin; lengths and angles are
    // the same in both).
    void position(int code, Vec2 at_m) {
        number(code, at_m.x_m + origin.x_m);
        number(code + 10, at_m.y_m + origin.y_m);
    }
    std::string take() { return std::move(text_); }

    Vec2 origin;

private:
    void integer_line(int value) {
        std::array<char, 16> digits;
        const auto end = std::to_chars(digits.data(), digits.data() + digits.size(), value);
        text_.append(digits.data(), static_cast<std::size_t>(end.ptr - digits.data()));
        text_ += '\n';
    }

    std::string text_;
};

struct Layer {
    std::string name;
    int colour;  // AutoCAD colour index
};

// The paper's route colours (red, green, yellow, purple), then more; the
// reversing variant takes the next index so the two read apart in CAD.
constexpr int kRouteColours[] = {1, 3, 2, 6, 4, 5, 30, 140};
// Where the routes cross, both variants: each text says which.
constexpr const char* kCrossingsLayer = kLayoutCrossingsLayer;

void header(DxfWriter& w) {
    w.pair(0, "SECTION");
    w.pair(2, "HEADER");
    w.pair(9, "$ACADVER");
    w.pair(1, "AC1009");
    w.pair(9, "$INSUNITS");
    w.integer(70, 6);  // metres
    w.pair(0, "ENDSEC");
}

void layer_table(DxfWriter& w, const std::vector<Layer>& layers) {
    w.pair(0, "SECTION");
    w.pair(2, "TABLES");
    w.pair(0, "TABLE");
    w.pair(2, "LAYER");
    w.integer(70, static_cast<int>(layers.size()));
    for (const Layer& l : layers) {
        w.pair(0, "LAYER");
        w.pair(2, l.name);
        w.integer(70, 0);
        w.integer(62, l.colour);
        w.pair(6, "CONTINUOUS");
    }
    w.pair(0, "ENDTAB");
    w.pair(0, "ENDSEC");
}

void line(DxfWriter& w, const std::string& layer, Vec2 a, Vec2 b) {
    w.pair(0, "LINE");
    w.pair(8, layer);
    w.position(10, a);
    w.number(30, 0.0);
    w.position(11, b);
    w.number(31, 0.0);
}

void arc(DxfWriter& w, const std::string& layer, Vec2 centre, double radius_m, double from_deg, double to_deg) {
    w.pair(0, "ARC");
    w.pair(8, layer);
    w.position(10, centre);
    w.number(30, 0.0);
    w.number(40, radius_m);
    w.number(50, from_deg);
    w.number(51, to_deg);
}

void circle(DxfWriter& w, const std::string& layer, Vec2 centre, double radius_m) {
    w.pair(0, "CIRCLE");
    w.pair(8, layer);
    w.position(10, centre);
    w.number(30, 0.0);
    w.number(40, radius_m);
}

void label(DxfWriter& w, const std::string& layer, Vec2 at, double height_m, const std::string& text) {
    w.pair(0, "TEXT");
    w.pair(8, layer);
    w.position(10, at);
    w.number(30, 0.0);
    w.number(40, height_m);
    w.pair(1, text);
}

// Counter-clockwise from +x in [0, 360), as DXF measures arc angles.
double angle_deg(Vec2 v) { return deg_from_rad(wrap_two_pi(std::atan2(v.y_m, v.x_m))); }

// One path's segments. DXF arcs run counter-clockwise from their start angle,
// so arcs the truck traces clockwise are written from their far end.
void path_entities(DxfWriter& w, const std::string& layer, const Path& path) {
    Pose at = path.start;
    for (const Segment& seg : path.segments) {
        const Pose next = advance(at, seg, path.turning_radius_m);
        if (seg.steer == Steer::Straight) {
            line(w, layer, at.position(), next.position());
        } else {
            const double side = seg.steer == Steer::Left ? 1.0 : -1.0;
            const Vec2 centre = at.position() + (side * path.turning_radius_m) * perp(direction(at.heading_rad));
            const bool ccw = (seg.steer == Steer::Left) == (seg.gear == Gear::Forward);
            const double a = angle_deg(at.position() - centre), b = angle_deg(next.position() - centre);
            // A full circle would collapse to a zero-length arc: split it.
            if (seg.length_m > 0.999 * kTwoPi * path.turning_radius_m) {
                const double mid = std::fmod((ccw ? a : b) + 180.0, 360.0);
                arc(w, layer, centre, path.turning_radius_m, ccw ? a : b, mid);
                arc(w, layer, centre, path.turning_radius_m, mid, ccw ? b : a);
            } else {
                arc(w, layer, centre, path.turning_radius_m, ccw ? a : b, ccw ? b : a);
            }
        }
        at = next;
    }
}

// R12's POLYLINE through `points` (flag 1 when closed) with a VERTEX each and a SEQEND.
void polyline(DxfWriter& w, const std::string& layer, const std::vector<Vec2>& points, bool closed) {
    w.pair(0, "POLYLINE");
    w.pair(8, layer);
    w.integer(66, 1);  // vertices follow
    w.number(10, 0.0);
    w.number(20, 0.0);
    w.number(30, 0.0);
    w.integer(70, closed ? 1 : 0);
    for (const Vec2 v : points) {
        w.pair(0, "VERTEX");
        w.pair(8, layer);
        w.position(10, v);
        w.number(30, 0.0);
    }
    w.pair(0, "SEQEND");
    w.pair(8, layer);
}

void closed_polyline(DxfWriter& w, const std::string& layer, const Polygon& outline) { polyline(w, layer, outline, true); }

// Route a's trip from `from_m` to `to_m` along it, as points a metre apart.
std::vector<Vec2> trip_stretch(const VariantResult& v, double from_m, double to_m) {
    constexpr double kStepM = 1.0;
    std::vector<Vec2> points;
    const int steps = std::max(1, static_cast<int>(std::ceil((to_m - from_m) / kStepM)));
    for (int k = 0; k <= steps; ++k) points.push_back(v.pose_at(from_m + (to_m - from_m) * k / steps).position());
    return points;
}

// Each crossing a ring with its angle and variant; each shared stretch drawn
// along route a's path, with what it is.
void crossing_entities(DxfWriter& w, const Solution& solution) {
    constexpr double kRingM = 2.0, kTextM = 2.0;
    for (const CrossingVariant variant : {CrossingVariant::Turntable, CrossingVariant::Reverse}) {
        const char* name = variant == CrossingVariant::Turntable ? "turntable" : "reverse";
        const RouteCrossings& c = solution.crossings(variant);
        const std::size_t crossings = listed_of(c.crossings.size(), kCrossingsListed);
        const std::size_t shared = listed_of(c.shared.size(), kCrossingsListed);
        const std::string unlisted = unlisted_words(c, kCrossingsListed);
        if (!unlisted.empty())
            label(w, kCrossingsLayer, c.crossings.empty() ? c.shared.front().from : c.crossings.front().at, 2.0 * kTextM,
                  std::string(name) + ": " + unlisted);
        for (std::size_t k = 0; k < crossings; ++k) {
            const RouteCrossing& x = c.crossings[k];
            circle(w, kCrossingsLayer, x.at, kRingM);
            const std::string angle = x.touching ? std::string("touching") : report_text::fixed(x.angle_deg, 1) + " deg";
            label(w, kCrossingsLayer, x.at + Vec2{kRingM * 1.2, -kRingM * 0.5}, kTextM,
                  angle + (x.flagged ? " (below rule) " : " ") + name);
        }
        for (std::size_t k = 0; k < shared; ++k) {
            const SharedStretch& st = c.shared[k];
            const RouteResult& r = solution.routes[st.route_a];
            const VariantResult& v = r.variant(variant);
            const std::vector<Vec2> points = trip_stretch(v, st.from_a_m, st.to_a_m);
            polyline(w, kCrossingsLayer, points, false);
            label(w, kCrossingsLayer, points[points.size() / 2], kTextM,
                  std::string(st.side_by_side ? "side by side " : "shared ") + name);
        }
    }
}

// A directed point: a small circle, a tick in its bearing, and its name.
void marker(DxfWriter& w, const std::string& layer, const Pose& p, const std::string& name) {
    const double size_m = 3.0;
    circle(w, layer, p.position(), size_m);
    line(w, layer, p.position(), p.position() + (2.5 * size_m) * direction(p.heading_rad));
    label(w, layer, p.position() + Vec2{size_m * 1.3, size_m * 1.3}, 2.5, name);
}

}  // namespace

std::string dxf_layer_name(const std::string& pair, const std::string& dump, const std::string& variant) {
    return layout_route_layer(pair, dump, variant);
}

std::string dxf_envelope_layer_name(const std::string& pair, const std::string& dump, const std::string& variant) {
    return layout_envelope_layer(pair, dump, variant);
}

std::string export_dxf(const Scene& scene, const Solution& solution, const std::vector<RouteEnvelopes>* given) {
    std::vector<Layer> layers{{kLayoutPointsLayer, 7}};
    if (!scene.barriers.empty()) layers.push_back({kLayoutBarriersLayer, 8});
    if (scene.site.boundary) layers.push_back({kLayoutBoundaryLayer, 9});
    for (size_t i = 0; i < solution.routes.size(); ++i) {
        const RouteResult& r = solution.routes[i];
        const int colour = kRouteColours[i % (sizeof kRouteColours / sizeof kRouteColours[0])];
        layers.push_back({dxf_layer_name(r.pair, r.dump, "turntable"), colour});
        layers.push_back({dxf_layer_name(r.pair, r.dump, "reverse"), colour + 10});
        layers.push_back({dxf_envelope_layer_name(r.pair, r.dump, "turntable"), colour});
        layers.push_back({dxf_envelope_layer_name(r.pair, r.dump, "reverse"), colour + 10});
    }
    const bool with_crossings = solution.shows_crossings();
    if (with_crossings) layers.push_back({kCrossingsLayer, 1});
    std::vector<RouteEnvelopes> worked;
    if (!given) worked = route_envelopes(scene, solution);
    const std::vector<RouteEnvelopes>& envelopes = given ? *given : worked;
    const GroundFreed ground = ground_freed(scene, solution, envelopes);
    if (ground.dumps_measured > 0) {
        layers.push_back({kLayoutGroundTurntableLayer, 5});
        layers.push_back({kLayoutGroundReverseLayer, 6});
    }

    DxfWriter w;
    w.origin = scene.site.origin;
    header(w);
    layer_table(w, layers);
    w.pair(0, "SECTION");
    w.pair(2, "ENTITIES");
    for (const Barrier& b : scene.barriers) closed_polyline(w, kLayoutBarriersLayer, b.vertices);
    if (scene.site.boundary) closed_polyline(w, kLayoutBoundaryLayer, *scene.site.boundary);
    for (std::size_t i = 0; i < solution.routes.size(); ++i) {
        const RouteResult& r = solution.routes[i];
        for (const auto& [variant, result] : {std::pair{"turntable", &r.turntable}, std::pair{"reverse", &r.reverse}}) {
            const std::string layer = dxf_layer_name(r.pair, r.dump, variant);
            for (const Section& s : result->sections) path_entities(w, layer, s.path);
        }
        // Outer outlines and holes alike, each a closed polyline on the layer.
        for (const auto& [variant, envelope] :
             {std::pair{"turntable", &envelopes[i].turntable}, std::pair{"reverse", &envelopes[i].reverse}}) {
            const std::string layer = dxf_envelope_layer_name(r.pair, r.dump, variant);
            for (const Polygon& outline : envelope->outlines) closed_polyline(w, layer, outline);
        }
        if (r.reverse.solved()) marker(w, kLayoutPointsLayer, r.reverse.reverse_point, r.pair + " > " + r.dump + " reverse point");
    }
    if (with_crossings) crossing_entities(w, solution);
    // Each variant's ground about each dump, outer outlines and holes, with
    // the circle it was measured within.
    for (const DumpGround& d : ground.dumps) {
        if (!d.measured()) continue;
        for (const auto& [layer, g] : {std::pair{kLayoutGroundTurntableLayer, &d.turntable},
                                        std::pair{kLayoutGroundReverseLayer, &d.reverse}}) {
            for (const Polygon& outline : g->outlines) closed_polyline(w, layer, outline);
            circle(w, layer, d.within.centre, d.within.radius_m);
        }
    }
    for (const EntryExitPair& p : scene.pairs) {
        marker(w, kLayoutPointsLayer, p.entry, p.name + " entry");
        marker(w, kLayoutPointsLayer, p.exit, p.name + " exit");
    }
    for (const DumpPoint& d : scene.dumps) {
        marker(w, kLayoutPointsLayer, d.pose, d.name + " dump");
        circle(w, kLayoutPointsLayer, d.pose.position(), 0.5 * scene.turntable.diameter_m);
    }
    for (const RouteSettings& rs : scene.routes) {
        int n = 1;
        for (const std::vector<Pose>* list :
             {&rs.waypoints.inbound_turntable, &rs.waypoints.inbound_reverse, &rs.waypoints.outbound})
            for (const Pose& wp : *list) marker(w, kLayoutPointsLayer, wp, rs.pair + " > " + rs.dump + " waypoint " + std::to_string(n++));
    }
    w.pair(0, "ENDSEC");
    w.pair(0, "EOF");
    return w.take();
}

}  // namespace haulpath
