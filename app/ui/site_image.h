#pragma once
// The site's aerial image: loaded with stb_image when the project names one,
// downsampled to fit the GPU's texture limit, placed in the world through the
// project's calibration.
#include <string>

#include "haulpath/scene/calibration.h"
#include "texture.h"

namespace haulpath::ui {

struct SiteImage {
    std::string path;          // resolved path of the image now loaded (or tried)
    ImTextureID texture = nullptr;
    int width_px = 0;          // size of the original image, in its own pixels
    int height_px = 0;
    bool missing = false;      // the project names an image that cannot be read
    std::string notice;        // e.g. "downsampled 2x to fit the texture limit"
    std::string error;
};

// Loads (or unloads) the image when `resolved_path` differs from the one loaded.
void syncSiteImage(SiteImage& image, const std::string& resolved_path, const TextureUploader& textures);
void releaseSiteImage(SiteImage& image, const TextureUploader& textures);

}  // namespace haulpath::ui
