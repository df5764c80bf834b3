#pragma once
// The site's aerial image: checked by core, decoded straight to the size the
// texture can take (core's bounded decoder: the full image is never held),
// uploaded, and placed in the world through the project's calibration.
#include <string>

#include "haulpath/scene/calibration.h"
#include "widgets/texture.h"

namespace haulpath::ui {

// The texture's side at most, below any GL limit: a 20,000 px orthophoto shown
// on a 4K screen needs no more, and its texture stays 256 MB.
constexpr int kMaxSiteTexturePx = 8192;

struct SiteImage {
    std::string path;          // resolved path of the image now loaded (or tried)
    ImTextureID texture = nullptr;
    int width_px = 0;          // size of the original image, in its own pixels
    int height_px = 0;
    int texture_width_px = 0;  // the uploaded copy's size, at most the texture limit a side
    int texture_height_px = 0;
    bool missing = false;      // the project names an image that cannot be shown
    bool rejected = false;     // it failed core's check, which the project's loader reports too
    std::string notice;        // e.g. "downsampled to fit the texture limit"
    std::string format;        // a raster's format, "GeoTIFF"; empty for PNG and JPEG
    std::string crs;           // the coordinate system a raster names
    std::string crs_code;      // and its code, "EPSG:7850"
    std::string error;         // why it cannot be shown, to follow its quoted name: "is truncated"
};

// Loads (or unloads) the image when `resolved_path` differs from the one loaded.
void syncSiteImage(SiteImage& image, const std::string& resolved_path, const TextureUploader& textures);
void releaseSiteImage(SiteImage& image, const TextureUploader& textures);

}  // namespace haulpath::ui
