// The layout as GeoJSON, read back with GDAL's own OGR reader (not ours): the
// features a GIS sees, their geometry in the site's grid and their
// properties, and the grid named by the site image's coordinate system.
#include <doctest/doctest.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "temp_dir.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/geojson_export.h"
#include "haulpath/scene/solve.h"

using namespace haulpath;
using haulpath::test::TempDir;

namespace {

struct ReadBack {
    int features = 0;
    std::map<std::string, int> by_kind;
    std::string srs_code;
    // The first entry's point, and the West -> Front reverse variant's
    // first section's properties and first vertex.
    double entry_x = NAN, entry_y = NAN;
    std::string route_gear, route_section_kind;
    double route_length_m = NAN;
    double route_x = NAN, route_y = NAN;
};

ReadBack read_back(const std::string& path) {
    GDALAllRegister();
    ReadBack back;
    GDALDatasetH dataset = GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
    REQUIRE(dataset != nullptr);
    REQUIRE(GDALDatasetGetLayerCount(dataset) == 1);
    OGRLayerH layer = GDALDatasetGetLayer(dataset, 0);
    if (OGRSpatialReferenceH srs = OGR_L_GetSpatialRef(layer)) {
        const char* authority = OSRGetAuthorityName(srs, nullptr);
        const char* code = OSRGetAuthorityCode(srs, nullptr);
        if (authority && code) back.srs_code = std::string(authority) + ":" + code;
    }
    OGR_L_ResetReading(layer);
    while (OGRFeatureH feature = OGR_L_GetNextFeature(layer)) {
        ++back.features;
        const auto text = [&](const char* field) {
            const int i = OGR_F_GetFieldIndex(feature, field);
            return i >= 0 && OGR_F_IsFieldSetAndNotNull(feature, i) ? std::string(OGR_F_GetFieldAsString(feature, i))
                                                                    : std::string();
        };
        const std::string kind = text("kind");
        ++back.by_kind[kind];
        OGRGeometryH geometry = OGR_F_GetGeometryRef(feature);
        if (kind == "entry" && std::isnan(back.entry_x)) {
            back.entry_x = OGR_G_GetX(geometry, 0);
            back.entry_y = OGR_G_GetY(geometry, 0);
        }
        if (kind == "path" && text("route") == "West -> Front" && text("variant") == "reverse" && text("section") == "0") {
            back.route_gear = text("gear");
            back.route_section_kind = text("section_kind");
            back.route_length_m = OGR_F_GetFieldAsDouble(feature, OGR_F_GetFieldIndex(feature, "length_m"));
            back.route_x = OGR_G_GetX(geometry, 0);
            back.route_y = OGR_G_GetY(geometry, 0);
        }
        OGR_F_Destroy(feature);
    }
    GDALClose(dataset);
    return back;
}

}  // namespace

TEST_CASE("the layout as GeoJSON, read back with OGR: every feature, a vertex in the grid, a property, the grid named") {
    const LoadedProject mga = load_project(std::string(HAULPATH_ASSETS_DIR) + "/mga/mga.json");
    const Scene& scene = mga.scene;
    const Solution solution = solve(scene);
    TempDir dir;
    const std::string path = dir / "layout.geojson";
    std::ofstream(path) << export_geojson(scene, solution, "EPSG:7850");
    ReadBack back = read_back(path);

    // What the scene holds, counted here.
    std::size_t sections = 0, waypoints = 0;
    for (const RouteResult& r : solution.routes) sections += r.turntable.sections.size() + r.reverse.sections.size();
    for (const RouteSettings& rs : scene.routes)
        waypoints += rs.waypoints.inbound_turntable.size() + rs.waypoints.inbound_reverse.size() + rs.waypoints.outbound.size();
    const std::size_t routes = solution.routes.size();
    CHECK(back.by_kind["entry"] == static_cast<int>(scene.pairs.size()));
    CHECK(back.by_kind["exit"] == static_cast<int>(scene.pairs.size()));
    CHECK(back.by_kind["dump"] == static_cast<int>(scene.dumps.size()));
    CHECK(back.by_kind["barrier"] == static_cast<int>(scene.barriers.size()));
    CHECK(back.by_kind["boundary"] == 1);
    CHECK(back.by_kind["path"] == static_cast<int>(sections));
    CHECK(back.by_kind["reverse point"] == static_cast<int>(routes));
    CHECK(back.by_kind["envelope"] == static_cast<int>(2 * routes));
    CHECK(back.by_kind["waypoint"] == static_cast<int>(waypoints));
    // Each dump's ground, with the turntable and reversing.
    CHECK(back.by_kind["ground"] == static_cast<int>(2 * scene.dumps.size()));
    CHECK(back.features == static_cast<int>(4 + 2 + 4 + 1 + sections + 3 * routes + waypoints + 2 * scene.dumps.size()));
    CHECK(back.srs_code == "EPSG:7850");

    // The West entry where the project file puts it, in the grid.
    CHECK(std::fabs(back.entry_x - (scene.pairs[0].entry.x_m + scene.site.origin.x_m)) < 1e-3);
    CHECK(std::fabs(back.entry_y - (scene.pairs[0].entry.y_m + scene.site.origin.y_m)) < 1e-3);
    // West -> Front reversing: its first section driven forward from the entry.
    const RouteResult* west_front = nullptr;
    for (const RouteResult& r : solution.routes)
        if (r.pair == "West" && r.dump == "Front") west_front = &r;
    REQUIRE(west_front != nullptr);
    CHECK(back.route_gear == "forward");
    CHECK(back.route_section_kind == "inbound");
    CHECK(back.route_length_m == doctest::Approx(west_front->reverse.sections[0].path.length_m()));
    CHECK(std::fabs(back.route_x - (west_front->reverse.sections[0].path.start.x_m + scene.site.origin.x_m)) < 1e-3);
    CHECK(std::fabs(back.route_y - (west_front->reverse.sections[0].path.start.y_m + scene.site.origin.y_m)) < 1e-3);
}

TEST_CASE("GeoJSON with no coordinate system known names none; a section's drive times add up to the trip's moving time") {
    const Scene demo = load_project(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json").scene;
    const Solution solution = solve(demo);
    const std::string text = export_geojson(demo, solution);
    CHECK(text.find("\"crs\"") == std::string::npos);
    const nlohmann::json parsed = nlohmann::json::parse(text);
    CHECK(parsed["type"] == "FeatureCollection");
    // Per variant, the sections' drive times and the stops between them
    // (rotation, tipping, the gear change) make the trip's time.
    std::map<std::string, double> driven_s;
    for (const auto& f : parsed["features"])
        if (f["properties"]["kind"] == "path")
            driven_s[f["properties"]["route"].get<std::string>() + " " + f["properties"]["variant"].get<std::string>()] +=
                f["properties"]["drive_time_s"].get<double>();
    for (const RouteResult& r : solution.routes) {
        for (const auto& [name, v] : {std::pair{"turntable", &r.turntable}, std::pair{"reverse", &r.reverse}}) {
            double stopped_s = 0.0;
            for (const Phase& phase : v->phases)
                if (!(phase.distance_m > 0.0)) stopped_s += phase.duration_s;
            CHECK(driven_s[r.pair + " -> " + r.dump + " " + name] + stopped_s == doctest::Approx(v->time_s));
        }
    }
}
