// Barriers from GIS: a GeoJSON file's polygons imported like a drawing's
// outlines, written here by hand or by Haulpath's own export, with the
// messages for what cannot be barriers.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "temp_dir.h"
#include "haulpath/io/geojson_outlines.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/geojson_export.h"
#include "haulpath/scene/barrier_import.h"
#include "haulpath/scene/solve.h"

using namespace haulpath;
using haulpath::test::TempDir;

namespace {

CadOutlines geojson(const std::string& text) { return parse_geojson_outlines(text, "site.geojson", {}); }

std::string polygon_feature(const std::string& properties, const std::string& ring) {
    return R"({"type": "Feature", "properties": )" + properties + R"(, "geometry": {"type": "Polygon", "coordinates": [)" +
           ring + "]}}";
}

}  // namespace

TEST_CASE("a GeoJSON polygon is an outline in the site's grid, named by its layer or name, its kind kept") {
    const std::string text = R"({"type": "FeatureCollection", "features": [)" +
                             polygon_feature(R"({"name": "Shed", "barrier_kind": "building"})",
                                             "[[652400, 7483100], [652420, 7483100], [652420, 7483110], [652400, 7483100]]") +
                             "," +
                             polygon_feature(R"({"layer": "ROCKS", "name": "R1"})",
                                             "[[652500, 7483000], [652505, 7483000], [652505, 7483005], [652500, 7483000]]") +
                             R"(, {"type": "Feature", "properties": {"name": "haul road"}, "geometry": {"type": "LineString", "coordinates": [[0, 0], [1, 1]]}}]})";
    const CadOutlines read = geojson(text);
    CHECK(read.problems.empty());
    REQUIRE(read.outlines.size() == 2);
    CHECK(read.outlines[0].source.layer == "Shed");
    CHECK(read.outlines[0].vertices == Polygon{{652400, 7483100}, {652420, 7483100}, {652420, 7483110}});
    CHECK(read.outlines[0].kind == BarrierKind::Building);
    CHECK(read.outlines[1].source.layer == "ROCKS");
    REQUIRE(read.ignored.size() == 1);
    CHECK(read.ignored[0].entity_type == "LineString");
    Scene scene;
    const BarrierImportSummary summary = import_barriers(scene, read, {});
    CHECK(summary.barriers_added == 2);
    REQUIRE(scene.barriers.size() == 2);
    CHECK(scene.barriers[0].name == "Shed");
    CHECK(scene.barriers[0].kind == BarrierKind::Building);
    CHECK(scene.site.origin != Vec2{});  // worked from near the drawing
}

TEST_CASE("Haulpath's own GeoJSON layout imports back as its barriers and boundary, nothing added twice") {
    const Scene mga = load_project(std::string(HAULPATH_ASSETS_DIR) + "/mga/mga.json").scene;
    TempDir dir;
    const std::string path = dir.write("layout.geojson", export_geojson(mga, solve(mga), "EPSG:7850"));
    const CadOutlines read = read_drawing_outlines(path);
    // The ground about the dumps is on the layers its DXF writes it on, left out.
    CHECK(is_layout_output_layer("GROUND-TURNTABLE"));
    CHECK(export_geojson(mga, solve(mga), "EPSG:7850").find("\"kind\": \"ground\"") != std::string::npos);
    Scene bare = load_project(std::string(HAULPATH_ASSETS_DIR) + "/mga/pad.json").scene;
    BarrierImportOptions options;
    options.boundary_layer = "BOUNDARY";
    const BarrierImportSummary summary = import_barriers(bare, read, options);
    CHECK(summary.barriers_added == 4);
    CHECK(summary.boundary_set);
    REQUIRE(bare.barriers.size() == mga.barriers.size());
    for (std::size_t i = 0; i < mga.barriers.size(); ++i) {
        CHECK(bare.barriers[i].kind == mga.barriers[i].kind);
        REQUIRE(bare.barriers[i].vertices.size() == mga.barriers[i].vertices.size());
        for (std::size_t k = 0; k < mga.barriers[i].vertices.size(); ++k) {
            CHECK(std::fabs(bare.barriers[i].vertices[k].x_m - mga.barriers[i].vertices[k].x_m) < 1e-6);
            CHECK(std::fabs(bare.barriers[i].vertices[k].y_m - mga.barriers[i].vertices[k].y_m) < 1e-6);
        }
    }
    // Into the project itself: each layer, a barrier's name, gives that
    // barrier again in its place, so the project is as it was.
    Scene again = mga;
    const BarrierImportSummary second = import_barriers(again, read, options);
    CHECK(second.barriers_replaced == 4);
    REQUIRE(again.barriers.size() == mga.barriers.size());
    for (std::size_t i = 0; i < mga.barriers.size(); ++i) CHECK(again.barriers[i].name == mga.barriers[i].name);
}

TEST_CASE("GeoJSON that cannot give barriers says why: degrees, holes, open rings, bad positions, not GeoJSON") {
    const std::string ring = "[[652400, 7483100], [652420, 7483100], [652420, 7483110], [652400, 7483100]]";
    CHECK_THROWS_WITH_AS(geojson(R"({"type": "FeatureCollection", "features": [)" +
                                 polygon_feature("{}", "[[117.5, -22.7], [117.6, -22.7], [117.6, -22.6], [117.5, -22.7]]") +
                                 "]}"),
                         "site.geojson: its coordinates all lie within longitude and latitude (GeoJSON's default when it "
                         "names no coordinate system); reproject it to the mine's grid (ogr2ogr -t_srs EPSG:...)",
                         DxfError);
    CHECK_THROWS_WITH_AS(geojson(R"({"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:OGC:1.3:CRS84"}}, "features": []})"),
                         "site.geojson: its coordinates are longitude and latitude; reproject it to the mine's grid "
                         "(ogr2ogr -t_srs EPSG:...) and import it again",
                         DxfError);
    CHECK_THROWS_WITH_AS(geojson(R"({"type": "Topology"})"),
                         "site.geojson: not GeoJSON: its type is \"Topology\", not a FeatureCollection or a Feature",
                         DxfError);
    CHECK_THROWS_AS(geojson("{\"type\": "), DxfError);
    CHECK_THROWS_AS(geojson(std::string(100, '[') + std::string(100, ']')), DxfError);  // nested too deep
    const CadOutlines bad = geojson(
        R"({"type": "FeatureCollection", "features": [)" +
        polygon_feature(R"({"name": "A"})", ring + ", " + ring) + "," +
        polygon_feature(R"({"name": "B"})", "[[652400, 7483100], [652420, 7483100], [652420, 7483110]]") + "," +
        polygon_feature(R"({"name": "C"})", "[[652400, 7483100], [\"x\", 7483100], [652420, 7483110], [652400, 7483100]]") +
        "]}");
    CHECK(bad.outlines.empty());
    REQUIRE(bad.problems.size() == 3);
    CHECK(bad.problems[0].text() ==
          "layer A, Polygon entity 1: has 1 hole; a barrier is an outline without holes: draw each part as its own");
    CHECK(bad.problems[1].text() == "layer B, Polygon entity 2: its ring does not end where it begins, as GeoJSON's must");
    CHECK(bad.problems[2].text().rfind("layer C, Polygon entity 3: a position that is not [x, y]: [\"x\",7483100]", 0) == 0);
}
