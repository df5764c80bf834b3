#pragma once
// An RGBA image in memory, rows top to bottom, and its PNG form. Nothing here
// needs GL, so tests compare and write images with it too.
#include <cstdint>
#include <string>
#include <vector>

namespace haulpath::shell {

struct Rgba8Image {
    int width_px = 0;
    int height_px = 0;
    std::vector<std::uint8_t> rgba;  // width_px * height_px * 4 bytes

    const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width_px + x) * 4]; }
    std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width_px + x) * 4]; }
};

// PNG bytes of `image` without its alpha channel (every frame is opaque).
// The same pixels always give the same bytes.
std::string encodePng(const Rgba8Image& image);

// Writes the PNG through haulpath::write_file_atomically: the file is whole or
// untouched. Throws haulpath::FileWriteError ("PATH: cannot write: reason").
void writePngAtomically(const std::string& path, const Rgba8Image& image);

// Reads a PNG (or any image stb_image reads) as RGBA; false when it cannot.
bool readImage(const std::string& path, Rgba8Image& image);

}  // namespace haulpath::shell
