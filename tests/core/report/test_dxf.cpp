#include "haulpath/report/dxf_export.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "envelope_oracle.h"
#include "haulpath/decision/ground_freed.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/solve.h"
#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

// A reader for what the exporter writes: (group code, value) pairs grouped into
// entities, independent of the writer's code.
struct Entity {
    std::string type;
    std::multimap<int, std::string> fields;
    double num(int code) const { return std::stod(fields.find(code)->second); }
    std::string str(int code) const { return fields.find(code)->second; }
};

std::vector<Entity> read_entities(const std::string& dxf, std::vector<std::string>& layers, int& units) {
    std::istringstream in(dxf);
    std::string code_line, value;
    std::vector<Entity> entities;
    std::string section;
    bool in_layer = false;
    while (std::getline(in, code_line) && std::getline(in, value)) {
        const int code = std::stoi(code_line);
        if (code == 0) {
            in_layer = value == "LAYER";
            if (section == "ENTITIES" && value != "ENDSEC") entities.push_back({value, {}});
        } else if (code == 2 && (value == "HEADER" || value == "TABLES" || value == "ENTITIES")) {
            section = value;
        } else if (section == "TABLES" && in_layer && code == 2) {
            layers.push_back(value);
        } else if (section == "HEADER" && code == 70) {
            units = std::stoi(value);
        } else if (section == "ENTITIES" && !entities.empty()) {
            entities.back().fields.insert({code, value});
        }
    }
    return entities;
}

double entity_length(const Entity& e) {
    if (e.type == "LINE") return std::hypot(e.num(11) - e.num(10), e.num(21) - e.num(20));
    double sweep = e.num(51) - e.num(50);
    if (sweep < 0.0) sweep += 360.0;
    return e.num(40) * sweep * kPi / 180.0;
}

std::vector<Vec2> entity_ends(const Entity& e) {
    if (e.type == "LINE") return {{e.num(10), e.num(20)}, {e.num(11), e.num(21)}};
    const Vec2 c{e.num(10), e.num(20)};
    const double r = e.num(40);
    std::vector<Vec2> ends;
    for (int code : {50, 51}) {
        const double a = e.num(code) * kPi / 180.0;
        ends.push_back({c.x_m + r * std::cos(a), c.y_m + r * std::sin(a)});
    }
    return ends;
}

}  // namespace

TEST_CASE("the DXF has a layer per route and variant whose arcs and lines retrace the path") {
    const Scene scene = load_project(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json").scene;
    const Solution solution = solve(scene);
    std::vector<std::string> layers;
    int units = 0;
    const std::string dxf = export_dxf(scene, solution);
    const std::vector<Entity> entities = read_entities(dxf, layers, units);
    CHECK(units == 6);  // metres
    CHECK(dxf.size() > 4);
    CHECK(dxf.substr(dxf.size() - 4) == "EOF\n");

    for (const RouteResult& r : solution.routes) {
        for (const auto& [variant, v] : {std::pair{"turntable", &r.turntable}, std::pair{"reverse", &r.reverse}}) {
            const std::string layer = dxf_layer_name(r.pair, r.dump, variant);
            CAPTURE(layer);
            CHECK(std::find(layers.begin(), layers.end(), layer) != layers.end());
            double length_m = 0.0;
            std::vector<Vec2> ends;
            for (const Entity& e : entities) {
                if ((e.type != "LINE" && e.type != "ARC") || e.str(8) != layer) continue;
                length_m += entity_length(e);
                for (Vec2 p : entity_ends(e)) ends.push_back(p);
            }
            CHECK(length_m == doctest::Approx(v->length_m).epsilon(1e-6));
            // Every segment boundary of the path is an end of some entity.
            for (const Section& s : v->sections) {
                Pose at = s.path.start;
                for (const Segment& seg : s.path.segments) {
                    at = advance(at, seg, s.path.turning_radius_m);
                    bool found = false;
                    for (Vec2 p : ends) found = found || norm(p - at.position()) < 1e-4;
                    CHECK(found);
                }
            }
        }
    }
    // The directed points are marked and named.
    int names = 0;
    for (const Entity& e : entities)
        if (e.type == "TEXT" && e.str(8) == "POINTS") ++names;
    CHECK(names == 2 * 2 + 2 + 2 + 4);  // entries and exits, dumps, waypoints, reverse points
}

TEST_CASE("layer names are plain upper-case ASCII") {
    CHECK(dxf_layer_name("West pit", "Front", "turntable") == "WEST_PIT-FRONT-TURNTABLE");
    CHECK(dxf_layer_name("Nord-Öst", "R2", "reverse") == "NORD__ST-R2-REVERSE");
}

namespace {

// POLYLINE ... VERTEX ... SEQEND runs, as (layer, closed, vertices).
struct Outline {
    std::string layer;
    bool closed = false;
    std::vector<Vec2> vertices;
};

std::vector<Outline> read_polylines(const std::vector<Entity>& entities) {
    std::vector<Outline> outlines;
    bool open = false;
    for (const Entity& e : entities) {
        if (e.type == "POLYLINE") {
            outlines.push_back({e.str(8), (std::stoi(e.str(70)) & 1) == 1, {}});
            open = true;
        } else if (e.type == "VERTEX" && open) {
            CHECK(e.str(8) == outlines.back().layer);
            outlines.back().vertices.push_back({e.num(10), e.num(20)});
        } else if (e.type == "SEQEND") {
            open = false;
        }
    }
    CHECK(!open);
    return outlines;
}

// The demo with two barriers and a boundary around the pad.
Scene demo_with_site() {
    Scene scene = load_project(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json").scene;
    scene.barriers.push_back({"Crusher", BarrierKind::Building, {{10.0, 10.0}, {30.0, 10.0}, {30.0, 25.0}, {10.0, 25.0}}});
    scene.barriers.push_back({"Stockpile", BarrierKind::Stockpile, {{-80.0, -60.0}, {-60.0, -70.0}, {-50.0, -40.0}}});
    scene.site.boundary = Polygon{{-2000.0, -2000.0}, {2000.0, -2000.0}, {2000.0, 2000.0}, {-2000.0, 2000.0}};
    // The rules' own paths, conflicts and all: the second crusher leaves no
    // clear way onto the Rear turntable, and a route with no clear path has
    // no envelope to export.
    scene.solver.avoid_barriers = false;
    return scene;
}

}  // namespace

TEST_CASE("the DXF's barriers and boundary are closed polylines of the scene's vertices, on layers of their own") {
    const Scene scene = demo_with_site();
    std::vector<std::string> layers;
    int units = 0;
    const std::vector<Outline> outlines = read_polylines(read_entities(export_dxf(scene, solve(scene)), layers, units));
    for (const char* layer : {"BARRIERS", "BOUNDARY"})
        CHECK(std::find(layers.begin(), layers.end(), layer) != layers.end());
    std::vector<const Outline*> barriers, boundary;
    for (const Outline& o : outlines) {
        CHECK(o.closed);
        if (o.layer == "BARRIERS") barriers.push_back(&o);
        if (o.layer == "BOUNDARY") boundary.push_back(&o);
    }
    REQUIRE(barriers.size() == scene.barriers.size());
    for (std::size_t i = 0; i < barriers.size(); ++i) {
        REQUIRE(barriers[i]->vertices.size() == scene.barriers[i].vertices.size());
        for (std::size_t j = 0; j < barriers[i]->vertices.size(); ++j) {
            CHECK(norm(barriers[i]->vertices[j] - scene.barriers[i].vertices[j]) < 1e-6);
        }
    }
    REQUIRE(boundary.size() == 1);
    CHECK(boundary[0]->vertices.size() == 4);

    // Without them, no such layers.
    Scene plain = load_project(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json").scene;
    plain.barriers.clear();
    plain.site.boundary.reset();
    layers.clear();
    read_entities(export_dxf(plain, solve(plain)), layers, units);
    CHECK(std::find(layers.begin(), layers.end(), "BARRIERS") == layers.end());
    CHECK(std::find(layers.begin(), layers.end(), "BOUNDARY") == layers.end());
}

TEST_CASE("each variant's envelope in the DXF, re-read from its text, holds the body placed along the path") {
    const Scene scene = demo_with_site();
    const Solution solution = solve(scene);
    std::vector<std::string> layers;
    int units = 0;
    const std::vector<Outline> outlines = read_polylines(read_entities(export_dxf(scene, solution), layers, units));
    const BodyShape body = body_shape(scene.truck);
    const OracleBody b{body.front_m, body.rear_m, body.half_width_m};
    for (const RouteResult& r : solution.routes) {
        for (const auto& [variant, v] : {std::pair{"turntable", &r.turntable}, std::pair{"reverse", &r.reverse}}) {
            const std::string layer = dxf_envelope_layer_name(r.pair, r.dump, variant);
            CAPTURE(layer);
            CHECK(std::find(layers.begin(), layers.end(), layer) != layers.end());
            std::vector<std::vector<Vec2>> mine;
            for (const Outline& o : outlines)
                if (o.layer == layer) {
                    CHECK(o.closed);
                    CHECK(o.vertices.size() >= 3);
                    mine.push_back(o.vertices);
                }
            REQUIRE(!mine.empty());
            const EvenOddRegion region(mine);
            long outside = 0;
            for (const Section& s : v->sections)
                for (const Placement& p : placements(s.path, 0.01))
                    for (const Vec2 q : body_samples(p.pose(), b))
                        if (!region.inside(q)) ++outside;
            CHECK(outside == 0);
        }
    }
}

TEST_CASE("each variant's ground about the dumps in the DXF: its outlines' area, re-read, is the decision's, within its circle") {
    const Scene scene = demo_with_site();
    const Solution solution = solve(scene);
    std::vector<std::string> layers;
    int units = 0;
    const std::vector<Entity> entities = read_entities(export_dxf(scene, solution), layers, units);
    const std::vector<Outline> outlines = read_polylines(entities);
    const GroundFreed ground = ground_freed(scene, solution);
    REQUIRE(ground.dumps_measured == 2);
    for (const auto& [layer, area_m2] : {std::pair{"GROUND-TURNTABLE", ground.site_turntable.area_m2},
                                         std::pair{"GROUND-REVERSE", ground.site_reverse.area_m2}}) {
        CAPTURE(layer);
        CHECK(std::find(layers.begin(), layers.end(), layer) != layers.end());
        // Signed areas by the shoelace: outer outlines count, holes take away.
        double twice_m2 = 0.0;
        for (const Outline& o : outlines) {
            if (o.layer != layer) continue;
            CHECK(o.closed);
            for (std::size_t i = 0; i < o.vertices.size(); ++i) {
                const Vec2 a = o.vertices[i], b = o.vertices[(i + 1) % o.vertices.size()];
                twice_m2 += a.x_m * b.y_m - b.x_m * a.y_m;
            }
        }
        // The dumps' grounds overlap: the layer holds each whole, so its
        // area is their sum, not the site's union.
        double dumps_m2 = 0.0;
        for (const DumpGround& d : ground.dumps)
            dumps_m2 += std::string(layer) == "GROUND-TURNTABLE" ? d.turntable.area_m2 : d.reverse.area_m2;
        CHECK(0.5 * twice_m2 == doctest::Approx(dumps_m2).epsilon(1e-5));
        CHECK(dumps_m2 >= area_m2 * (1.0 - 1e-9));
        // The circle each was measured within, one a dump.
        int circles = 0;
        for (const Entity& e : entities) {
            if (e.type != "CIRCLE" || e.str(8) != layer) continue;
            ++circles;
            CHECK(e.num(40) == doctest::Approx(scene.capital.ground_radius_m));
        }
        CHECK(circles == 2);
    }
}
