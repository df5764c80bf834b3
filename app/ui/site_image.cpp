#include "site_image.h"

#include <stb_image.h>

#include <algorithm>
#include <vector>

namespace haulpath::ui {

namespace {

// Box filter by an integer factor: cheap, and good enough for a backdrop.
std::vector<std::uint8_t> downsample(const std::uint8_t* rgba, int width_px, int height_px, int factor,
                                     int& out_width_px, int& out_height_px) {
    out_width_px = std::max(1, width_px / factor);
    out_height_px = std::max(1, height_px / factor);
    std::vector<std::uint8_t> out(static_cast<std::size_t>(out_width_px) * out_height_px * 4);
    for (int y = 0; y < out_height_px; ++y) {
        for (int x = 0; x < out_width_px; ++x) {
            unsigned sum[4] = {0, 0, 0, 0};
            unsigned count = 0;
            for (int dy = 0; dy < factor && y * factor + dy < height_px; ++dy) {
                for (int dx = 0; dx < factor && x * factor + dx < width_px; ++dx) {
                    const std::uint8_t* p =
                        rgba + (static_cast<std::size_t>(y * factor + dy) * width_px + (x * factor + dx)) * 4;
                    for (int c = 0; c < 4; ++c) sum[c] += p[c];
                    ++count;
                }
            }
            std::uint8_t* q = &out[(static_cast<std::size_t>(y) * out_width_px + x) * 4];
            for (int c = 0; c < 4; ++c) q[c] = static_cast<std::uint8_t>(sum[c] / count);
        }
    }
    return out;
}

}  // namespace

void releaseSiteImage(SiteImage& image, const TextureUploader& textures) {
    if (image.texture && textures.release) textures.release(image.texture);
    image = SiteImage{};
}

void syncSiteImage(SiteImage& image, const std::string& resolved_path, const TextureUploader& textures) {
    if (resolved_path == image.path) return;
    releaseSiteImage(image, textures);
    image.path = resolved_path;
    if (resolved_path.empty()) return;

    int width_px = 0, height_px = 0, channels = 0;
    stbi_uc* pixels = stbi_load(resolved_path.c_str(), &width_px, &height_px, &channels, 4);
    if (!pixels) {
        image.missing = true;
        image.error = stbi_failure_reason() ? stbi_failure_reason() : "cannot read the image";
        return;
    }
    image.width_px = width_px;
    image.height_px = height_px;
    if (textures.available()) {
        const int limit_px = std::max(textures.max_size_px, 64);
        int factor = 1;
        while ((width_px + factor - 1) / factor > limit_px || (height_px + factor - 1) / factor > limit_px) ++factor;
        if (factor == 1) {
            image.texture = textures.upload(pixels, width_px, height_px);
        } else {
            int small_w = 0, small_h = 0;
            const auto small = downsample(pixels, width_px, height_px, factor, small_w, small_h);
            image.texture = textures.upload(small.data(), small_w, small_h);
            image.notice = "Image " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                           " px downsampled " + std::to_string(factor) + "x to fit the texture limit of " +
                           std::to_string(limit_px) + " px";
        }
    }
    stbi_image_free(pixels);
}

}  // namespace haulpath::ui
