#pragma once
// Where a site image lies in the site's grid, from the image itself: a
// GeoTIFF's geotransform (or any raster GDAL reads with one), else a world
// file beside it (io/world_file.h). Only north-up, square pixels map to a
// Calibration; a rotated image, or one in degrees of latitude and longitude,
// is told of and left to be placed by hand.
#include <optional>
#include <string>

#include "haulpath/scene/calibration.h"

namespace haulpath {

struct ImagePlacement {
    std::optional<Calibration> calibration;  // its origin pixel at the grid's zero
    // Where the placement came from.
    enum class Source { None, Geotransform, WorldFile } source = Source::None;
    // The coordinate system the image names, "GDA94 / MGA zone 50 (EPSG:28350)".
    std::string crs;
    // Why an image that says where it lies cannot be placed so.
    std::string error;
};

ImagePlacement read_image_placement(const std::string& image_path);

}  // namespace haulpath
