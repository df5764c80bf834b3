#include "image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include "haulpath/io/atomic_file.h"

namespace haulpath::shell {

namespace {

void appendBytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

std::string encodePng(const Rgba8Image& image) {
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image.width_px) * image.height_px * 3);
    for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) {
        rgb[3 * i + 0] = image.rgba[4 * i + 0];
        rgb[3 * i + 1] = image.rgba[4 * i + 1];
        rgb[3 * i + 2] = image.rgba[4 * i + 2];
    }
    // The "up" filter on every row, level 6: on the demo's frame the same size
    // as stb's default (level 8, a filter tried per row) in about two thirds
    // of the time, and encoding is the largest part of a render.
    stbi_write_png_compression_level = 6;
    stbi_write_force_png_filter = 2;
    std::string png;
    if (!stbi_write_png_to_func(appendBytes, &png, image.width_px, image.height_px, 3, rgb.data(),
                                image.width_px * 3)) {
        png.clear();
    }
    return png;
}

void writePngAtomically(const std::string& path, const Rgba8Image& image) {
    const std::string png = encodePng(image);
    if (png.empty()) throw FileWriteError(path + ": cannot write: the PNG encoder failed");
    write_file_atomically(path, png, "write");
}

bool readImage(const std::string& path, Rgba8Image& image) {
    int channels = 0;
    stbi_uc* pixels = stbi_load(path.c_str(), &image.width_px, &image.height_px, &channels, 4);
    if (!pixels) return false;
    image.rgba.assign(pixels, pixels + static_cast<std::size_t>(image.width_px) * image.height_px * 4);
    stbi_image_free(pixels);
    return true;
}

}  // namespace haulpath::shell
