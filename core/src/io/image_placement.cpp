#include "haulpath/io/image_placement.h"

#include <cmath>
#include <fstream>

#include "haulpath/io/world_file.h"
#include "dxf_groups.h"
#include "raster_gdal.h"

namespace haulpath {

namespace {

// A PNG or JPEG is placed by its world file alone, read by our reader (GDAL
// would read the same file, and say it came from a geotransform).
bool png_or_jpeg(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char head[4] = {0, 0, 0, 0};
    in.read(head, sizeof head);
    const auto byte = [&](int i) { return static_cast<unsigned char>(head[i]); };
    return (byte(0) == 0x89 && head[1] == 'P' && head[2] == 'N' && head[3] == 'G') ||
           (byte(0) == 0xFF && byte(1) == 0xD8 && byte(2) == 0xFF);
}

}  // namespace

ImagePlacement read_image_placement(const std::string& image_path) {
    ImagePlacement placement;
    const std::optional<raster::Geotransform> transform =
        png_or_jpeg(image_path) ? std::nullopt : raster::raster_geotransform(image_path);
    if (transform) {
        const double* g = transform->g;
        placement.crs = transform->crs;
        placement.source = ImagePlacement::Source::Geotransform;
        if (transform->geographic) {
            placement.error = image_path + ": placed in degrees of latitude and longitude (" + transform->crs +
                              "), not in a grid of metres; reproject it to the mine's grid (gdalwarp -t_srs) or "
                              "set the scale by hand";
            return placement;
        }
        if (g[2] != 0.0 || g[4] != 0.0) {
            placement.error = image_path + ": its geotransform turns the image (rotation terms " + dxf::number_text(g[2]) +
                              " and " + dxf::number_text(g[4]) + "); it is not placed: warp it north-up (gdalwarp) or set "
                              "the scale by hand";
            return placement;
        }
        // In metres: a projected system's unit may be a foot.
        const double unit = transform->metres_per_unit > 0.0 ? transform->metres_per_unit : 1.0;
        const double size_m = g[1] * unit;
        if (!(g[1] > 0.0) || !std::isfinite(size_m) || std::fabs(g[5] + g[1]) > 1e-9 * g[1]) {
            placement.error = image_path + ": its pixels are " + dxf::number_text(g[1]) + " by " + dxf::number_text(-g[5]) +
                              " units, not square and north-up; it is not placed: set the scale by hand";
            return placement;
        }
        // GDAL's geotransform places the corner of the top-left pixel, where
        // calibration pixels count from.
        placement.calibration = north_up_calibration(size_m, -g[0] / g[1], g[3] / g[1]);
        return placement;
    }
    const WorldFileResult world = read_world_file(image_path);
    placement.calibration = world.calibration;
    placement.error = world.error;
    if (world.calibration) placement.source = ImagePlacement::Source::WorldFile;
    return placement;
}

}  // namespace haulpath
