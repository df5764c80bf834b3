#pragma once
// Site images GDAL reads that are not PNG or JPEG: GeoTIFF orthophotos from
// drone surveys above all, and any other raster of GDAL's (Debian's
// libgdal-dev). Checked by their header (size, bands, coordinate system),
// decoded in strips straight to the size shown, each output pixel the mean
// of the image's pixels under it (GDAL's average resampling), so that memory
// is bounded by the result.
#include <optional>
#include <string>

#include "haulpath/io/image_pixels.h"

namespace haulpath::raster {

// The raster's format, size and coordinate system, or what is wrong with it;
// none when GDAL does not read the file as a raster at all.
std::optional<ImageCheck> check_raster_file(const std::string& path);

// As decode_image_file, for a file check_raster_file accepted; `rows`, when
// given, takes the rows instead of the result.
DecodedImage decode_raster_file(const std::string& path, int max_side_px, ImageRows* rows);

// Where the raster's pixels lie in its coordinate system: GDAL's affine
// geotransform, x = g0 + px g1 + py g2 and y = g3 + px g4 + py g5 for the
// corner (px, py) of the pixels, x right and y down from the top-left corner.
struct Geotransform {
    double g[6] = {0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    std::string crs;               // as ImageCheck::crs
    bool geographic = false;       // in degrees of latitude and longitude
    double metres_per_unit = 1.0;  // of a projected system's coordinates
};
std::optional<Geotransform> raster_geotransform(const std::string& path);

}  // namespace haulpath::raster
