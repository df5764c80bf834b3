// assets/mga/ made from the demo: its pad moved into GDA2020 / MGA zone 50
// (E 652,341.5 and N 7,483,120.25 at the demo's zero), as a mine's own files
// would give it. Writes, into the folder given:
// - site.tif: the demo's site image as a GeoTIFF placed by its geotransform;
// - barriers.dxf: the barriers as CAD users draw them (the crusher's four
//   LINEs, the stockpile two ARCs in a block, the berms open polylines and
//   lines end to end) and the boundary, in metres;
// - pad.json: the pairs and dumps over the image, no barriers yet;
// - mga.json: pad.json with barriers.dxf imported (the boundary from its
//   BOUNDARY layer), as `haulpath-cli import-barriers` does it.
// Usage: make_mga_example OUT_DIR
#include <cpl_string.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "haulpath/io/dxf_outlines.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/barrier_import.h"
#include "haulpath/scene/site_grid.h"

namespace {

using haulpath::Vec2;

constexpr double kEastingM = 652341.5, kNorthingM = 7483120.25;
constexpr int kEpsg = 7850;  // GDA2020 / MGA zone 50

std::string number(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.6f", v);
    return text;
}

Vec2 grid(Vec2 p) { return {p.x_m + kEastingM, p.y_m + kNorthingM}; }

std::string line(const std::string& layer, Vec2 a, Vec2 b) {
    return "0\nLINE\n8\n" + layer + "\n10\n" + number(a.x_m) + "\n20\n" + number(a.y_m) + "\n11\n" + number(b.x_m) +
           "\n21\n" + number(b.y_m) + "\n";
}

std::string polyline(const std::string& layer, const std::vector<Vec2>& points, bool closed) {
    std::string text = "0\nLWPOLYLINE\n8\n" + layer + "\n90\n" + std::to_string(points.size()) + "\n70\n" +
                       (closed ? "1" : "0") + "\n";
    for (const Vec2 p : points) text += "10\n" + number(p.x_m) + "\n20\n" + number(p.y_m) + "\n";
    return text;
}

std::string arc(const std::string& layer, Vec2 centre, double radius_m, double from_deg, double to_deg) {
    return "0\nARC\n8\n" + layer + "\n10\n" + number(centre.x_m) + "\n20\n" + number(centre.y_m) + "\n40\n" +
           number(radius_m) + "\n50\n" + number(from_deg) + "\n51\n" + number(to_deg) + "\n";
}

const haulpath::Barrier& barrier(const haulpath::Scene& scene, const std::string& name) {
    for (const haulpath::Barrier& b : scene.barriers)
        if (b.name == name) return b;
    throw std::runtime_error("the demo has no barrier " + name);
}

std::vector<Vec2> in_grid(const haulpath::Polygon& polygon) {
    std::vector<Vec2> out;
    for (const Vec2 p : polygon) out.push_back(grid(p));
    return out;
}

std::string barriers_dxf(const haulpath::Scene& demo) {
    std::string blocks, entities;
    // The crusher: four LINEs, round its building.
    const std::vector<Vec2> crusher = in_grid(barrier(demo, "Crusher").vertices);
    for (std::size_t i = 0; i < crusher.size(); ++i)
        entities += line("Crusher building", crusher[i], crusher[(i + 1) % crusher.size()]);
    // The stockpile: a circle's two halves as ARCs, in a block placed at its
    // centre.
    const haulpath::Polygon& pile = barrier(demo, "Stockpile").vertices;
    Vec2 centre{};
    for (const Vec2 p : pile) centre = centre + (1.0 / static_cast<double>(pile.size())) * p;
    double radius_m = 0.0;
    for (const Vec2 p : pile) radius_m = std::max(radius_m, haulpath::norm(p - centre));
    blocks += "0\nBLOCK\n8\n0\n2\nSTOCKPILE\n70\n0\n10\n0.0\n20\n0.0\n3\nSTOCKPILE\n" + arc("0", {0, 0}, radius_m, 0, 180) +
              arc("0", {0, 0}, radius_m, 180, 360) + "0\nENDBLK\n8\n0\n";
    const Vec2 at = grid(centre);
    entities += "0\nINSERT\n8\nStockpile\n2\nSTOCKPILE\n10\n" + number(at.x_m) + "\n20\n" + number(at.y_m) +
                "\n41\n1.0\n42\n1.0\n50\n0.0\n";
    // The north-west berm: three open polylines, end to end.
    const std::vector<Vec2> north = in_grid(barrier(demo, "North-west berm").vertices);
    const std::size_t third = north.size() / 3;
    entities += polyline("North-west berm", {north.begin(), north.begin() + static_cast<std::ptrdiff_t>(third + 1)}, false);
    entities += polyline("North-west berm",
                         {north.begin() + static_cast<std::ptrdiff_t>(third), north.begin() + static_cast<std::ptrdiff_t>(2 * third + 1)},
                         false);
    std::vector<Vec2> last(north.begin() + static_cast<std::ptrdiff_t>(2 * third), north.end());
    last.push_back(north.front());
    entities += polyline("North-west berm", last, false);
    // The south berm: a LINE from each vertex to the next.
    const std::vector<Vec2> south = in_grid(barrier(demo, "South berm").vertices);
    for (std::size_t i = 0; i < south.size(); ++i) entities += line("South berm", south[i], south[(i + 1) % south.size()]);
    // The pad's boundary, one closed polyline.
    entities += polyline("BOUNDARY", in_grid(*demo.site.boundary), true);
    return "0\nSECTION\n2\nHEADER\n9\n$INSUNITS\n70\n6\n0\nENDSEC\n0\nSECTION\n2\nBLOCKS\n" + blocks +
           "0\nENDSEC\n0\nSECTION\n2\nENTITIES\n" + entities + "0\nENDSEC\n0\nEOF\n";
}

// The demo's PNG copied as a deflated GeoTIFF, its geotransform the demo's
// calibration moved into the grid.
void write_geotiff(const std::string& png, const std::string& tif, const haulpath::Calibration& c) {
    GDALAllRegister();
    const GDALDatasetH source = GDALOpen(png.c_str(), GA_ReadOnly);
    if (!source) throw std::runtime_error(png + ": GDAL cannot read it");
    char** options = CSLSetNameValue(nullptr, "COMPRESS", "DEFLATE");
    options = CSLSetNameValue(options, "PREDICTOR", "2");
    const GDALDatasetH out = GDALCreateCopy(GDALGetDriverByName("GTiff"), tif.c_str(), source, FALSE, options, nullptr, nullptr);
    CSLDestroy(options);
    GDALClose(source);
    if (!out) throw std::runtime_error(tif + ": GDAL cannot write it");
    const double m = c.metres_per_pixel();
    // The corner of the top-left pixel: the origin pixel is the grid's
    // (E, N), and pixel rows run south.
    double transform[6] = {kEastingM - c.origin_x_px * m, m, 0.0, kNorthingM + c.origin_y_px * m, 0.0, -m};
    GDALSetGeoTransform(out, transform);
    const OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
    OSRImportFromEPSG(srs, kEpsg);
    GDALSetSpatialRef(out, srs);
    OSRDestroySpatialReference(srs);
    GDALClose(out);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_mga_example OUT_DIR\n");
        return 2;
    }
    try {
        const std::filesystem::path dir(argv[1]);
        std::filesystem::create_directories(dir);
        const haulpath::Scene demo = haulpath::load_project(HAULPATH_DEMO_PROJECT).scene;
        const std::filesystem::path demo_dir = std::filesystem::path(HAULPATH_DEMO_PROJECT).parent_path();
        write_geotiff((demo_dir / demo.site.image).string(), (dir / "site.tif").string(), demo.site.calibration);
        const std::string drawing = (dir / "barriers.dxf").string();
        std::ofstream(drawing, std::ios::binary) << barriers_dxf(demo);

        // The pad: its positions held from the grid's point at the demo's
        // zero, so that they are the demo's moved, and its origin pixel the
        // same.
        haulpath::Scene pad = demo;
        pad.site.name = "Demo crusher pad in MGA zone 50 (synthetic site)";
        pad.site.origin = {kEastingM, kNorthingM};
        pad.site.image = "site.tif";
        pad.barriers.clear();
        pad.site.boundary.reset();
        haulpath::save_project(pad, (dir / "pad.json").string());

        haulpath::Scene site = pad;
        haulpath::BarrierImportOptions options;
        options.boundary_layer = "BOUNDARY";
        const haulpath::BarrierImportSummary summary =
            haulpath::import_barriers(site, haulpath::read_dxf_outlines(drawing), options);
        haulpath::save_project(site, (dir / "mga.json").string());
        std::printf("wrote %s: %zu barriers and the boundary from barriers.dxf; %s\n", dir.string().c_str(),
                    summary.barriers_added, haulpath::joining_text(summary).c_str());
    } catch (const std::exception& error) {
        std::fprintf(stderr, "make_mga_example: %s\n", error.what());
        return 1;
    }
    return 0;
}
