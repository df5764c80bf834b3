#include "haulpath/report/geojson_export.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "haulpath/geom/path.h"
#include "haulpath/decision/ground_freed.h"
#include "haulpath/scene/envelopes.h"

namespace haulpath {

namespace {

// A GeoJSON value, its keys in the order written ("type" first); the name
// is its own, for the unity batches.
using GeoValue = nlohmann::ordered_json;

// A position in the site's grid, to the micrometre: finer than any survey,
// and what a barrier imported back is matched to its own by (1e-6 m).
GeoValue position(Vec2 held, Vec2 origin) {
    const auto round = [](double v) { return std::round(v * 1e6) / 1e6; };
    return GeoValue::array({round(held.x_m + origin.x_m), round(held.y_m + origin.y_m)});
}

GeoValue ring(const Polygon& outline, Vec2 origin) {
    GeoValue points = GeoValue::array();
    for (const Vec2 p : outline) points.push_back(position(p, origin));
    if (!outline.empty()) points.push_back(position(outline.front(), origin));  // GeoJSON closes its rings
    return points;
}

GeoValue feature(GeoValue geometry, GeoValue properties) {
    return GeoValue{{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}

GeoValue point(const Pose& pose, Vec2 origin) { return GeoValue{{"type", "Point"}, {"coordinates", position(pose.position(), origin)}}; }

// A section's path as points, its arcs as chords within kGeoJsonChordM and
// at most a degree apart.
GeoValue line_of(const Path& path, Vec2 origin) {
    GeoValue points = GeoValue::array({position(path.start.position(), origin)});
    Pose at = path.start;
    const double r = path.turning_radius_m;
    for (const Segment& seg : path.segments) {
        if (!(seg.length_m > 0.0)) continue;
        int pieces = 1;
        if (seg.steer != Steer::Straight && r > 0.0) {
            const double turn_rad = seg.length_m / r;
            const double step_rad =
                std::max(kGeoJsonChordM < r ? 2.0 * std::acos(1.0 - kGeoJsonChordM / r) : kPi, kPi / 180.0);
            pieces = std::max(1, static_cast<int>(std::ceil(turn_rad / std::max(step_rad, turn_rad / 4096.0))));
        }
        for (int i = 1; i <= pieces; ++i) {
            Segment part = seg;
            part.length_m = seg.length_m * i / pieces;
            points.push_back(position(advance(at, part, r).position(), origin));
        }
        at = advance(at, seg, r);
    }
    return GeoValue{{"type", "LineString"}, {"coordinates", std::move(points)}};
}

// The time the truck drives each section: its phases in order, each moving
// one in the section its distance falls in.
std::vector<double> section_drive_times_s(const VariantResult& v) {
    std::vector<double> times(v.sections.size(), 0.0);
    double along_m = 0.0;
    for (const Phase& phase : v.phases) {
        if (!(phase.distance_m > 0.0)) continue;
        const TripPlace place = v.place_at(along_m + 0.5 * phase.distance_m);
        if (place.section >= 0 && static_cast<std::size_t>(place.section) < times.size())
            times[static_cast<std::size_t>(place.section)] += phase.duration_s;
        along_m += phase.distance_m;
    }
    return times;
}

// An envelope's outlines as polygons: each hole with the smallest outer
// outline it lies in.
GeoValue multipolygon(const Envelope& envelope, Vec2 origin) {
    std::vector<const Polygon*> outers, holes;
    for (const Polygon& outline : envelope.outlines) (Envelope::is_hole(outline) ? holes : outers).push_back(&outline);
    std::vector<GeoValue> polygons;
    for (const Polygon* outer : outers) polygons.push_back(GeoValue::array({ring(*outer, origin)}));
    for (const Polygon* hole : holes) {
        std::size_t best = outers.size();
        double best_area = INFINITY;
        for (std::size_t k = 0; k < outers.size(); ++k) {
            const double area = std::fabs(twice_signed_area(*outers[k]));
            if (!hole->empty() && point_in_polygon(hole->front(), *outers[k]) && area < best_area) {
                best = k;
                best_area = area;
            }
        }
        if (best < outers.size()) polygons[best].push_back(ring(*hole, origin));
    }
    GeoValue coordinates = GeoValue::array();
    for (GeoValue& p : polygons) coordinates.push_back(std::move(p));
    return GeoValue{{"type", "MultiPolygon"}, {"coordinates", std::move(coordinates)}};
}

GeoValue number_or_null(double v) { return std::isfinite(v) ? GeoValue(v) : GeoValue(nullptr); }

}  // namespace

std::string export_geojson(const Scene& scene, const Solution& solution, const std::string& crs) {
    const Vec2 origin = scene.site.origin;
    GeoValue features = GeoValue::array();
    for (const EntryExitPair& p : scene.pairs) {
        for (const auto& [kind, pose] : {std::pair{"entry", &p.entry}, std::pair{"exit", &p.exit}})
            features.push_back(feature(point(*pose, origin), {{"kind", kind},
                                                               {"name", p.name},
                                                               {"bearing_deg", bearing_deg_from_heading(pose->heading_rad)}}));
    }
    for (const DumpPoint& d : scene.dumps)
        features.push_back(feature(point(d.pose, origin),
                                   {{"kind", "dump"}, {"name", d.name}, {"bearing_deg", bearing_deg_from_heading(d.pose.heading_rad)}}));
    for (const Barrier& b : scene.barriers)
        features.push_back(feature(GeoValue{{"type", "Polygon"}, {"coordinates", GeoValue::array({ring(b.vertices, origin)})}},
                                   {{"kind", "barrier"}, {"name", b.name}, {"barrier_kind", barrier_kind_name(b.kind)}}));
    if (scene.site.boundary)
        features.push_back(feature(GeoValue{{"type", "Polygon"}, {"coordinates", GeoValue::array({ring(*scene.site.boundary, origin)})}},
                                   {{"kind", "boundary"}}));
    const std::vector<RouteEnvelopes> envelopes = route_envelopes(scene, solution);
    for (std::size_t i = 0; i < solution.routes.size(); ++i) {
        const RouteResult& r = solution.routes[i];
        const std::string route = r.pair + " -> " + r.dump;
        for (const auto& [variant, result, envelope] :
             {std::tuple{"turntable", &r.turntable, &envelopes[i].turntable},
              std::tuple{"reverse", &r.reverse, &envelopes[i].reverse}}) {
            if (!result->solved()) continue;
            const std::vector<double> drive_s = section_drive_times_s(*result);
            const VariantClearance& c = result->clearance;
            for (std::size_t s = 0; s < result->sections.size(); ++s) {
                const Section& section = result->sections[s];
                GeoValue properties = {{"kind", "path"},
                                   {"route", route},
                                   {"pair", r.pair},
                                   {"dump", r.dump},
                                   {"variant", variant},
                                   {"section", static_cast<int>(s)},
                                   {"section_kind", section_name(section.kind)},
                                   {"gear", section.gear == Gear::Forward ? "forward" : "reverse"},
                                   {"form", section.form},
                                   {"length_m", section.path.length_m()},
                                   {"drive_time_s", drive_s[s]},
                                   {"trip_length_m", result->length_m},
                                   {"trip_time_s", result->time_s}};
                if (c.checked) {
                    properties["clearance_m"] = number_or_null(c.min_m);
                    properties["clearance_to"] = c.obstacle_name;
                }
                features.push_back(feature(line_of(section.path, origin), std::move(properties)));
            }
            if (std::string(variant) == "reverse")
                features.push_back(feature(point(result->reverse_point, origin), {{"kind", "reverse point"},
                                                                                  {"route", route},
                                                                                  {"pinned", result->reverse_point_pinned}}));
            if (envelope->ok && !envelope->outlines.empty())
                features.push_back(feature(multipolygon(*envelope, origin),
                                           {{"kind", "envelope"}, {"route", route}, {"pair", r.pair}, {"dump", r.dump},
                                            {"variant", variant}, {"area_m2", envelope->area_m2()}}));
        }
    }
    // The ground each variant needs about each dump, measured from the same envelopes.
    for (const DumpGround& d : ground_freed(scene, solution, envelopes).dumps) {
        if (!d.measured()) continue;
        for (const auto& [variant, g] : {std::pair{"turntable", &d.turntable}, std::pair{"reverse", &d.reverse}}) {
            if (g->outlines.empty()) continue;
            Envelope region;
            region.outlines = g->outlines;
            features.push_back(feature(multipolygon(region, origin),
                                       {{"kind", "ground"}, {"dump", d.dump}, {"variant", variant},
                                        {"radius_m", d.within.radius_m}, {"area_m2", g->area_m2},
                                        {"freed_m2", d.freed_m2}}));
        }
    }
    for (const RouteSettings& rs : scene.routes) {
        int n = 1;
        for (const auto& [leg, list] : {std::pair{"inbound with a turntable", &rs.waypoints.inbound_turntable},
                                        std::pair{"inbound reversing", &rs.waypoints.inbound_reverse},
                                        std::pair{"outbound", &rs.waypoints.outbound}})
            for (const Pose& wp : *list)
                features.push_back(feature(point(wp, origin), {{"kind", "waypoint"},
                                                               {"route", rs.pair + " -> " + rs.dump},
                                                               {"leg", leg},
                                                               {"number", n++},
                                                               {"bearing_deg", bearing_deg_from_heading(wp.heading_rad)}}));
    }
    GeoValue out = {{"type", "FeatureCollection"}};
    if (!scene.site.name.empty()) out["name"] = scene.site.name;
    if (!crs.empty()) {
        // "EPSG:7850" as the OGC's URN, which GDAL and GIS programs read.
        const std::size_t colon = crs.find(':');
        const std::string urn = colon == std::string::npos
                                    ? crs
                                    : "urn:ogc:def:crs:" + crs.substr(0, colon) + "::" + crs.substr(colon + 1);
        out["crs"] = {{"type", "name"}, {"properties", {{"name", urn}}}};
    }
    out["features"] = std::move(features);
    return out.dump(1) + "\n";
}

}  // namespace haulpath
