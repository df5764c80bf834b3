// GeoTIFF orthophotos as site images: checked, decoded to the size shown
// (each pixel the mean of those under it), placed in the site's grid by
// their geotransform with no calibration clicks and their coordinate system
// named; a turned image or one in degrees refused with why. The files are
// written byte by byte by the tests (geotiff_writer.h), not by GDAL; and
// assets/mga/'s GeoTIFF, drawing and projects agree with one another.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "geotiff_writer.h"
#include "temp_dir.h"
#include "haulpath/io/dxf_outlines.h"
#include "haulpath/io/image_pixels.h"
#include "haulpath/io/image_placement.h"
#include "haulpath/io/image_size.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/html_report.h"
#include "haulpath/scene/barrier_import.h"
#include "haulpath/scene/site_grid.h"

using namespace haulpath;
using haulpath::test::GeoTiffSpec;
using haulpath::test::TempDir;

namespace {

// The demo's pad in MGA zone 50: half-metre pixels, the top-left corner at
// E 652,341.5, N 7,483,120.25.
GeoTiffSpec mga_spec() {
    GeoTiffSpec spec;
    spec.corner_x_m = 652341.5;
    spec.corner_y_m = 7483120.25;
    spec.pixel_x_m = spec.pixel_y_m = 0.5;
    return spec;
}

}  // namespace

TEST_CASE("a GeoTIFF is a site image: its size, format and coordinate system from its header") {
    TempDir dir;
    const std::string path = dir.write("ortho.tif", test::geotiff_bytes(mga_spec()));
    const ImageCheck check = check_image_file(path);
    REQUIRE(check.ok());
    CHECK(check.format == ImageFormat::Raster);
    CHECK(check.raster_format == "GeoTIFF");
    CHECK(check.size.width_px == 40);
    CHECK(check.size.height_px == 30);
    CHECK(check.crs == "GDA94 / MGA zone 50 (EPSG:28350)");
}

TEST_CASE("a GeoTIFF decodes to the size shown, each pixel the mean of the four under it") {
    TempDir dir;
    const GeoTiffSpec spec = mga_spec();
    const std::string path = dir.write("ortho.tif", test::geotiff_bytes(spec));
    const DecodedImage whole = decode_image_file(path, 64);
    REQUIRE(whole.ok());
    REQUIRE(whole.pixels.width_px == 40);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
            std::uint8_t rgb[3];
            spec.pixel(x, y, rgb);
            const std::size_t at = (static_cast<std::size_t>(y) * 40 + static_cast<std::size_t>(x)) * 4;
            CHECK(whole.pixels.rgba[at] == rgb[0]);
            CHECK(whole.pixels.rgba[at + 1] == rgb[1]);
            CHECK(whole.pixels.rgba[at + 2] == rgb[2]);
            CHECK(whole.pixels.rgba[at + 3] == 255);
        }
    CHECK(whole.pixels.opaque);

    const DecodedImage half = decode_image_file(path, 20);
    REQUIRE(half.ok());
    REQUIRE(half.pixels.width_px == 20);
    REQUIRE(half.pixels.height_px == 15);
    for (int y = 0; y < 15; ++y)
        for (int x = 0; x < 20; ++x)
            for (int c = 0; c < 3; ++c) {
                double sum = 0.0;
                for (int dy = 0; dy < 2; ++dy)
                    for (int dx = 0; dx < 2; ++dx) {
                        std::uint8_t rgb[3];
                        spec.pixel(2 * x + dx, 2 * y + dy, rgb);
                        sum += rgb[c];
                    }
                const std::size_t at = (static_cast<std::size_t>(y) * 20 + static_cast<std::size_t>(x)) * 4;
                CHECK(std::fabs(half.pixels.rgba[at + static_cast<std::size_t>(c)] - sum / 4.0) <= 0.5);
            }
}

TEST_CASE("a GeoTIFF's geotransform places it in the site's grid, with no clicks") {
    TempDir dir;
    const std::string path = dir.write("ortho.tif", test::geotiff_bytes(mga_spec()));
    const ImagePlacement placement = read_image_placement(path);
    CHECK(placement.error.empty());
    CHECK(placement.source == ImagePlacement::Source::Geotransform);
    CHECK(placement.crs == "GDA94 / MGA zone 50 (EPSG:28350)");
    REQUIRE(placement.calibration);
    const Calibration& c = *placement.calibration;
    CHECK(c.metres_per_pixel() == doctest::Approx(0.5));
    // The image's corners where the file says, to the millimetre and better.
    const Vec2 top_left = world_from_image_pixel(c, 0.0, 0.0);
    const Vec2 bottom_right = world_from_image_pixel(c, 40.0, 30.0);
    CHECK(std::fabs(top_left.x_m - 652341.5) < 1e-6);
    CHECK(std::fabs(top_left.y_m - 7483120.25) < 1e-6);
    CHECK(std::fabs(bottom_right.x_m - 652361.5) < 1e-6);
    CHECK(std::fabs(bottom_right.y_m - 7483105.25) < 1e-6);
}

TEST_CASE("a turned GeoTIFF, or one in degrees, is not placed, and says why") {
    TempDir dir;
    GeoTiffSpec turned = mga_spec();
    turned.rotation_deg = 10.0;
    const std::string turned_path = dir.write("turned.tif", test::geotiff_bytes(turned));
    CHECK(check_image_file(turned_path).ok());  // still an image, placed by hand
    const ImagePlacement a = read_image_placement(turned_path);
    CHECK_FALSE(a.calibration);
    CHECK(a.error.rfind(turned_path + ": its geotransform turns the image (rotation terms", 0) == 0);
    CHECK(a.error.find("it is not placed: warp it north-up (gdalwarp) or set the scale by hand") != std::string::npos);

    GeoTiffSpec degrees;
    degrees.corner_x_m = 117.5;
    degrees.corner_y_m = -22.7;
    degrees.pixel_x_m = degrees.pixel_y_m = 1e-5;
    degrees.epsg = 4326;
    degrees.geographic = true;
    const std::string degrees_path = dir.write("wgs84.tif", test::geotiff_bytes(degrees));
    const ImagePlacement b = read_image_placement(degrees_path);
    CHECK_FALSE(b.calibration);
    CHECK(b.error == degrees_path + ": placed in degrees of latitude and longitude (WGS 84 (EPSG:4326)), not in a grid "
                                    "of metres; reproject it to the mine's grid (gdalwarp -t_srs) or set the scale by "
                                    "hand");
}

TEST_CASE("a file neither PNG, JPEG nor a raster GDAL reads is refused; a TIFF cut short says so") {
    TempDir dir;
    const std::string text = dir.write("notes.tif", "These are notes, not a picture.\n");
    CHECK(check_image_file(text).problem == "is not a PNG or JPEG image, nor a raster GDAL reads (a GeoTIFF...)");
    const std::string bytes = test::geotiff_bytes(mga_spec());
    const std::string cut = dir.write("cut.tif", bytes.substr(0, bytes.size() - 600));
    const DecodedImage decoded = decode_image_file(cut, 64);
    CHECK_FALSE(decoded.ok());
    CHECK_FALSE(decoded.problem().empty());
}

TEST_CASE("a project whose site image is a GeoTIFF loads, and its report names the image's coordinate system") {
    TempDir dir;
    dir.write("ortho.tif", test::geotiff_bytes(mga_spec()));
    const std::string project = dir.write("site.json", R"({
  "haulpath_project": 1,
  "site": {"image": "ortho.tif", "origin": {"x_m": 652000, "y_m": 7483000},
           "calibration": {"point_a": {"x_px": 0, "y_px": 0}, "point_b": {"x_px": 100, "y_px": 0},
                           "distance_m": 50, "origin": {"x_px": -683, "y_px": 240.5}}},
  "pairs": [{"name": "West", "entry": {"x_m": 652300, "y_m": 7483050, "bearing_deg": 90},
             "exit": {"x_m": 652300, "y_m": 7483010, "bearing_deg": 270}}],
  "dumps": [{"name": "Front", "x_m": 652350, "y_m": 7483080, "bearing_deg": 0}]
}
)");
    const LoadedProject loaded = load_project(project);
    CHECK(loaded.warnings.empty());
    const ReportImage image = report_image(dir.file("ortho.tif"));
    REQUIRE(image.check.ok());
    CHECK(image.mime_type.rfind("image/", 0) == 0);
    CHECK(image.mime_type != "image/tiff");  // embedded as PNG or JPEG
    CHECK(image.check.crs == "GDA94 / MGA zone 50 (EPSG:28350)");
}

TEST_CASE("assets/mga: the pad's GeoTIFF places itself where the project does, and its DXF gives the project's barriers") {
    const std::string dir = std::string(HAULPATH_ASSETS_DIR) + "/mga/";
    const LoadedProject site = load_project(dir + "mga.json");
    CHECK(site.warnings.empty());
    const Scene& scene = site.scene;
    CHECK(scene.site.origin == Vec2{652341.5, 7483120.25});
    // The image's own geotransform gives the calibration the project holds
    // (its origin pixel at the grid's zero): the corners agree to 1e-6 m.
    const ImagePlacement placement = read_image_placement(dir + "site.tif");
    REQUIRE(placement.calibration);
    CHECK(placement.crs == "GDA2020 / MGA zone 50 (EPSG:7850)");
    const ImageCheck check = check_image_file(dir + "site.tif");
    REQUIRE(check.ok());
    for (const Vec2 px : {Vec2{0, 0}, Vec2{static_cast<double>(check.size.width_px), static_cast<double>(check.size.height_px)}}) {
        const Vec2 from_file = world_from_image_pixel(*placement.calibration, px.x_m, px.y_m);
        const Vec2 in_project = world_from_image_pixel(scene.site.calibration, px.x_m, px.y_m) + scene.site.origin;
        CHECK(std::fabs(from_file.x_m - in_project.x_m) < 1e-6);
        CHECK(std::fabs(from_file.y_m - in_project.y_m) < 1e-6);
    }
    // barriers.dxf imported into pad.json is mga.json, barrier for barrier.
    Scene pad = load_project(dir + "pad.json").scene;
    CHECK(pad.barriers.empty());
    BarrierImportOptions options;
    options.boundary_layer = "BOUNDARY";
    const BarrierImportSummary summary = import_barriers(pad, read_dxf_outlines(dir + "barriers.dxf"), options);
    CHECK(summary.problems.empty());
    CHECK(summary.outlines_joined == 4);
    CHECK(pad.barriers == scene.barriers);
    CHECK(pad.site.boundary == scene.site.boundary);
}
