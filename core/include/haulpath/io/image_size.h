#pragma once
// A site image's format and pixel size from its structure, without decoding
// it, and whether it can be trusted: the project loader, the commands and the
// app all check an image here before any pixel is allocated.
#include <cstdint>
#include <string>

namespace haulpath {

// The largest image accepted: a 20,000 px orthophoto fits with room; a header
// claiming more is refused before decoding.
constexpr int kMaxImageSidePx = 32768;
constexpr std::int64_t kMaxImagePixels = std::int64_t{1} << 29;  // 536,870,912, a 23,170 px square

// A raster is any other image GDAL reads (a GeoTIFF orthophoto above all).
enum class ImageFormat { Png, Jpeg, Raster };

struct ImageSize {
    int width_px = 0;
    int height_px = 0;
};

struct ImageCheck {
    ImageFormat format = ImageFormat::Png;
    ImageSize size;
    // Empty when the image is sound, else what is wrong, to follow its name:
    // "is not a PNG or JPEG image", "is truncated", "is a damaged PNG",
    // "is 100000 x 100000 pixels; at most 32768 a side", "cannot be read: REASON".
    std::string problem;
    // A raster's: GDAL's name of its format ("GeoTIFF"), and the coordinate
    // system it names, "GDA94 / MGA zone 50 (EPSG:28350)"; empty when it
    // names none.
    std::string raster_format;
    std::string crs;
    std::string crs_code;  // its authority and code, "EPSG:28350"

    bool ok() const { return problem.empty(); }
};

// Checks the whole structure: a PNG's chunks up to a whole IEND, a JPEG's
// segments up to its first scan and its end-of-image marker after it.
ImageCheck check_image(const std::string& bytes);
// The same on a file, read in small pieces (never held whole); a file that
// is neither is opened with GDAL (io/raster_gdal.h), and is a raster when
// GDAL reads it as one.
ImageCheck check_image_file(const std::string& path);

// "image/png", "image/jpeg", or "image/tiff" for a raster.
const char* image_mime_type(ImageFormat format);

// `"x.png" is truncated`: the name quoted as JSON, then the problem.
std::string image_problem_message(const std::string& name, const std::string& problem);

}  // namespace haulpath
