// GeoTIFFs made by GDAL itself, as a survey's software makes them, read back
// by Haulpath's reader: the demo's image turned into a GeoTIFF by GDAL from
// its world file lies where the world file puts it; a geotransform with
// rotation terms is refused with why; a 20,000 x 20,000 orthophoto is read
// through the overviews GDAL built for it, never at full size. The files are
// written with GDAL's API here (the oracle), read with core's io/.
#include <doctest/doctest.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>
#include <utility>
#include <vector>

#include "temp_dir.h"
#include "test_files.h"
#include "haulpath/io/image_pixels.h"
#include "haulpath/io/image_placement.h"
#include "haulpath/io/image_size.h"

using namespace haulpath;
using haulpath::test::TempDir;

namespace {

// Half-metre pixels; the top-left pixel's centre (a world file's C and F) at
// E 652,000.25, N 7,483,499.75, so its top-left corner is at (652,000, 7,483,500).
constexpr double kPixelM = 0.5;
constexpr double kCornerE = 652000.0, kCornerN = 7483500.0;

std::string demo_image() { return test::kDemo.substr(0, test::kDemo.find_last_of('/')) + "/site.png"; }

// GDAL's GTiff driver copying `from` to `to`, with options and a coordinate system.
void gdal_copy(GDALDatasetH from, const std::string& to, std::vector<const char*> options, int epsg) {
    GDALDriverH gtiff = GDALGetDriverByName("GTiff");
    REQUIRE(gtiff != nullptr);
    options.push_back(nullptr);
    GDALDatasetH copy = GDALCreateCopy(gtiff, to.c_str(), from, FALSE, const_cast<char**>(options.data()), nullptr, nullptr);
    REQUIRE(copy != nullptr);
    OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
    REQUIRE(OSRImportFromEPSG(srs, epsg) == OGRERR_NONE);
    CHECK(GDALSetSpatialRef(copy, srs) == CE_None);
    OSRDestroySpatialReference(srs);
    GDALClose(copy);
}

struct Size {
    int width_px, height_px;
};

Size gdal_size(const std::string& path) {
    GDALDatasetH dataset = GDALOpen(path.c_str(), GA_ReadOnly);
    REQUIRE(dataset != nullptr);
    const Size size{GDALGetRasterXSize(dataset), GDALGetRasterYSize(dataset)};
    GDALClose(dataset);
    return size;
}

}  // namespace

TEST_CASE("the demo's image made a GeoTIFF by GDAL from its world file lies where the world file puts it") {
    GDALAllRegister();
    TempDir dir;
    std::filesystem::copy_file(demo_image(), dir / "site.png");
    // ESRI's world file: the pixel's size, no rotation, the top-left pixel's centre.
    std::ofstream(dir / "site.pgw") << kPixelM << "\n0\n0\n" << -kPixelM << "\n" << std::setprecision(12)
                                    << kCornerE + 0.5 * kPixelM << "\n" << kCornerN - 0.5 * kPixelM << "\n";
    // GDAL's PNG driver reads the world file itself; its GTiff driver writes
    // that placement as the GeoTIFF's geotransform.
    GDALDatasetH png = GDALOpen((dir / "site.png").c_str(), GA_ReadOnly);
    REQUIRE(png != nullptr);
    double gdal_transform[6];
    REQUIRE(GDALGetGeoTransform(png, gdal_transform) == CE_None);
    gdal_copy(png, dir / "site.tif", {"TILED=YES", "COMPRESS=DEFLATE"}, 7850);
    GDALClose(png);
    const Size size = gdal_size(dir / "site.tif");

    const ImagePlacement from_world = read_image_placement(dir / "site.png");
    const ImagePlacement from_tiff = read_image_placement(dir / "site.tif");
    REQUIRE(from_world.calibration);
    REQUIRE(from_tiff.calibration);
    CHECK(from_world.source == ImagePlacement::Source::WorldFile);
    CHECK(from_tiff.source == ImagePlacement::Source::Geotransform);
    CHECK(from_tiff.crs == "GDA2020 / MGA zone 50 (EPSG:7850)");
    CHECK(check_image_file(dir / "site.tif").crs_code == "EPSG:7850");
    // The image's corners and centre: where the world file says, where GDAL
    // says, and the same from either file, to the centimetre and far better.
    for (const auto& [x_px, y_px] : {std::pair{0.0, 0.0}, std::pair{1.0 * size.width_px, 1.0 * size.height_px},
                                     std::pair{0.5 * size.width_px, 0.25 * size.height_px}}) {
        const Vec2 want{kCornerE + x_px * kPixelM, kCornerN - y_px * kPixelM};
        const Vec2 by_gdal{gdal_transform[0] + x_px * gdal_transform[1], gdal_transform[3] + y_px * gdal_transform[5]};
        const Vec2 world = world_from_image_pixel(*from_world.calibration, x_px, y_px);
        const Vec2 tiff = world_from_image_pixel(*from_tiff.calibration, x_px, y_px);
        CHECK(std::fabs(by_gdal.x_m - want.x_m) < 1e-6);
        CHECK(std::fabs(by_gdal.y_m - want.y_m) < 1e-6);
        CHECK(std::fabs(world.x_m - want.x_m) < 1e-6);
        CHECK(std::fabs(world.y_m - want.y_m) < 1e-6);
        CHECK(std::fabs(tiff.x_m - want.x_m) < 1e-6);
        CHECK(std::fabs(tiff.y_m - want.y_m) < 1e-6);
    }
    // And its pixels are the PNG's.
    const DecodedImage a = decode_image_file(dir / "site.png", 4096);
    const DecodedImage b = decode_image_file(dir / "site.tif", 4096);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    REQUIRE(b.pixels.width_px == a.pixels.width_px);
    REQUIRE(b.pixels.height_px == a.pixels.height_px);
    CHECK(b.pixels.rgba == a.pixels.rgba);
}

TEST_CASE("a GeoTIFF GDAL wrote with rotation terms is refused, with why and what to do") {
    GDALAllRegister();
    TempDir dir;
    GDALDatasetH png = GDALOpen(demo_image().c_str(), GA_ReadOnly);
    REQUIRE(png != nullptr);
    gdal_copy(png, dir / "turned.tif", {}, 7850);
    GDALClose(png);
    // Turned 10 degrees: the geotransform's rotation terms set.
    const double turn_rad = 10.0 * std::acos(-1.0) / 180.0;
    const double c = std::cos(turn_rad) * kPixelM, s = std::sin(turn_rad) * kPixelM;
    const double transform[6] = {kCornerE, c, s, kCornerN, s, -c};
    GDALDatasetH turned = GDALOpen((dir / "turned.tif").c_str(), GA_Update);
    REQUIRE(turned != nullptr);
    REQUIRE(GDALSetGeoTransform(turned, const_cast<double*>(transform)) == CE_None);
    GDALClose(turned);
    const std::string path = dir / "turned.tif";
    CHECK(check_image_file(path).ok());  // an image still, to be placed by hand
    const ImagePlacement placement = read_image_placement(path);
    CHECK_FALSE(placement.calibration);
    CHECK(placement.error.rfind(path + ": its geotransform turns the image (rotation terms", 0) == 0);
    CHECK(placement.error.find("warp it north-up (gdalwarp) or set the scale by hand") != std::string::npos);
}

TEST_CASE("a 20,000 x 20,000 GeoTIFF with overviews is read through them, at the size asked for") {
    GDALAllRegister();
    TempDir dir;
    const std::string path = dir / "huge.tif";
    constexpr int kSidePx = 20000;
    // Tiled, its full-resolution tiles never written (SPARSE_OK: read as
    // zeros), so only an overview holds the picture: what decodes shows
    // which level was read.
    const char* options[] = {"TILED=YES", "COMPRESS=DEFLATE", "SPARSE_OK=TRUE", nullptr};
    GDALDatasetH huge = GDALCreate(GDALGetDriverByName("GTiff"), path.c_str(), kSidePx, kSidePx, 3, GDT_Byte,
                                   const_cast<char**>(options));
    REQUIRE(huge != nullptr);
    const double transform[6] = {kCornerE, 0.05, 0.0, kCornerN, 0.0, -0.05};
    REQUIRE(GDALSetGeoTransform(huge, const_cast<double*>(transform)) == CE_None);
    int levels[] = {2, 4, 8, 16};
    REQUIRE(GDALBuildOverviews(huge, "NONE", 4, levels, 0, nullptr, nullptr, nullptr) == CE_None);
    // The 1/8 level, 2,500 px a side: red left of the middle, blue right of it.
    for (int b = 1; b <= 3; ++b) {
        GDALRasterBandH band = GDALGetRasterBand(huge, b);
        REQUIRE(GDALGetOverviewCount(band) == 4);
        GDALRasterBandH eighth = GDALGetOverview(band, 2);
        REQUIRE(GDALGetRasterBandXSize(eighth) == kSidePx / 8);
        std::vector<std::uint8_t> row(kSidePx / 8);
        for (int x = 0; x < kSidePx / 8; ++x) {
            const bool left = x < kSidePx / 16;
            row[x] = b == 2 ? 40 : (left == (b == 1) ? 200 : 0);
        }
        for (int y = 0; y < kSidePx / 8; ++y)
            REQUIRE(GDALRasterIO(eighth, GF_Write, 0, y, kSidePx / 8, 1, row.data(), kSidePx / 8, 1, GDT_Byte, 0, 0) ==
                    CE_None);
    }
    GDALClose(huge);
    CHECK(std::filesystem::file_size(path) < 50'000'000);

    const ImageCheck check = check_image_file(path);
    REQUIRE(check.ok());
    CHECK(check.size.width_px == kSidePx);
    CHECK(check.size.height_px == kSidePx);
    const ImagePlacement placement = read_image_placement(path);
    REQUIRE(placement.calibration);
    CHECK(placement.calibration->metres_per_pixel() == doctest::Approx(0.05));
    // At a texture's side: 2,048 px, through the 1/8 level (the full size
    // would be black).
    const DecodedImage decoded = decode_image_file(path, 2048);
    REQUIRE(decoded.ok());
    REQUIRE(decoded.pixels.width_px == 2048);
    REQUIRE(decoded.pixels.height_px == 2048);
    const auto pixel = [&](int x, int y) { return &decoded.pixels.rgba[(static_cast<std::size_t>(y) * 2048 + x) * 4]; };
    for (int y : {0, 1000, 2047}) {
        CHECK(pixel(100, y)[0] == 200);
        CHECK(pixel(100, y)[1] == 40);
        CHECK(pixel(100, y)[2] == 0);
        CHECK(pixel(1900, y)[0] == 0);
        CHECK(pixel(1900, y)[1] == 40);
        CHECK(pixel(1900, y)[2] == 200);
    }
}

TEST_CASE("a GeoTIFF whose header claims 1,000,000 x 1,000,000 pixels is refused by its size, before a pixel is read") {
    GDALAllRegister();
    TempDir dir;
    const std::string path = dir / "claims.tif";
    // Tiles of 8,192 px a side, none written: a file of a few hundred kilobytes.
    const char* options[] = {"TILED=YES", "BLOCKXSIZE=8192", "BLOCKYSIZE=8192", "SPARSE_OK=TRUE", "BIGTIFF=YES", nullptr};
    GDALDatasetH claims = GDALCreate(GDALGetDriverByName("GTiff"), path.c_str(), 1000000, 1000000, 1, GDT_Byte,
                                     const_cast<char**>(options));
    REQUIRE(claims != nullptr);
    GDALClose(claims);
    const ImageCheck check = check_image_file(path);
    CHECK(check.problem == "is 1000000 x 1000000 pixels; at most 32768 a side and 536870912 in all");
    CHECK_FALSE(decode_image_file(path, 2048).ok());
}
