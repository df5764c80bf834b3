#include "haulpath/report/dxf_export.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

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
