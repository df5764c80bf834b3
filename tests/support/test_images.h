#pragma once
// Site images for the tests, made here: PNGs of any size written row by row
// with libpng (a 20,000 px square is never held whole, and a flat pattern
// keeps it small on disk), and crafted files that lie or end early.
#include <png.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace haulpath::test {

// Quadrants in four colours: rows repeat, so deflate packs them to almost nothing.
inline void quadrants(int x, int y, int width, int height, std::uint8_t* rgb) {
    const bool right = x >= width / 2, bottom = y >= height / 2;
    static const std::uint8_t kColours[4][3] = {{200, 60, 50}, {60, 170, 70}, {50, 80, 190}, {230, 200, 40}};
    const std::uint8_t* c = kColours[(bottom ? 2 : 0) + (right ? 1 : 0)];
    rgb[0] = c[0];
    rgb[1] = c[1];
    rgb[2] = c[2];
}

// Like an aerial photograph to a compressor: smooth shades with grain.
inline void photo_like(int x, int y, int width, int height, std::uint8_t* rgb) {
    std::uint32_t h = static_cast<std::uint32_t>(x) * 374761393u + static_cast<std::uint32_t>(y) * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    const int grain = static_cast<int>((h >> 24) & 15) - 8;
    rgb[0] = static_cast<std::uint8_t>(120 + 80 * x / width + grain);
    rgb[1] = static_cast<std::uint8_t>(110 + 60 * y / height + grain);
    rgb[2] = static_cast<std::uint8_t>(90 + grain);
}

struct PngOptions {
    int compression_level = 6;
    bool interlaced = false;
};

// Writes `path` through a temporary beside it and a rename, so a test running
// beside this one never sees half a file.
// `pixel(x, y, width, height, rgb)` gives each pixel's colour.
inline void write_png(const std::string& path, int width, int height,
                      const std::function<void(int, int, int, int, std::uint8_t*)>& pixel, PngOptions options = {}) {
    const std::string temporary = path + ".tmp-" + std::to_string(getpid());
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (!file) throw std::runtime_error("cannot write " + temporary);
    // Everything with a destructor exists before libpng may jump back here.
    std::vector<std::uint8_t> row(static_cast<std::size_t>(width) * 3);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        std::fclose(file);
        throw std::runtime_error("libpng failed writing " + temporary);
    }
    png_init_io(png, file);
    png_set_compression_level(png, options.compression_level);
    // Each row against the one above: a repeated row becomes zeros.
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
                 options.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    const int passes = options.interlaced ? png_set_interlace_handling(png) : 1;
    for (int pass = 0; pass < passes; ++pass) {
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) pixel(x, y, width, height, &row[static_cast<std::size_t>(x) * 3]);
            png_write_row(png, row.data());
        }
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fclose(file) != 0) throw std::runtime_error("cannot write " + temporary);
    std::filesystem::rename(temporary, path);
}

// The generated images, shared by the tests of one run: CTest's fixture makes
// them first (tests/CMakeLists.txt); run alone, a test makes what it needs.
inline std::filesystem::path generated_image_dir() { return HAULPATH_GENERATED_IMAGE_DIR; }

inline std::string generated_image(const std::string& name, int width, int height,
                                   void (*pixel)(int, int, int, int, std::uint8_t*), int compression_level) {
    const std::filesystem::path path = generated_image_dir() / name;
    if (!std::filesystem::exists(path)) {
        std::filesystem::create_directories(generated_image_dir());
        write_png(path.string(), width, height, pixel, PngOptions{compression_level, false});
    }
    return path.string();
}

// A 20,000 px orthophoto's size in four flat quadrants, about 2 MB on disk.
inline std::string orthophoto_20000() { return generated_image("quadrants_20000.png", 20000, 20000, quadrants, 1); }
// A 4096 px square that compresses like a photograph, tens of MB.
inline std::string photo_4096() { return generated_image("photo_4096.png", 4096, 4096, photo_like, 1); }

// ---------------------------------------------------------------- crafted files

inline void put_be32(std::string& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xFF);
}

inline std::string png_chunk(const char* type, const std::string& data) {
    std::string chunk;
    put_be32(chunk, static_cast<std::uint32_t>(data.size()));
    const std::string body = std::string(type, 4) + data;
    chunk += body;
    put_be32(chunk, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()),
                                                     static_cast<uInt>(body.size()))));
    return chunk;
}

// A PNG whose chunks are whole (signature, IHDR, one IDAT, IEND) and whose
// header claims `width` x `height`: its data is a few bytes, not the image.
inline std::string png_claiming(std::uint32_t width, std::uint32_t height) {
    std::string ihdr;
    put_be32(ihdr, width);
    put_be32(ihdr, height);
    ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, filter 0, not interlaced
    return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) +
           png_chunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) + png_chunk("IEND", "");
}

// A JPEG's segments up to its scan and some scan data, without the
// end-of-image marker: a download cut short.
inline std::string jpeg_without_end() {
    std::string jpeg("\xff\xd8", 2);
    jpeg += std::string("\xff\xe0\x00\x10JFIF\x00\x01\x01\x00\x00\x01\x00\x01\x00\x00", 18);
    jpeg += std::string("\xff\xc0\x00\x0b\x08\x00\x10\x00\x10\x01\x01\x11\x00", 13);  // 16 x 16, grey
    jpeg += std::string("\xff\xda\x00\x08\x01\x01\x00\x00\x3f\x00", 10);
    return jpeg + std::string(100, '\x55');
}

// The files users met, each with the problem core's check names.
struct CraftedImage {
    const char* name;
    std::string bytes;
    const char* problem;
};

inline std::vector<CraftedImage> crafted_site_images() {
    const std::string png = png_claiming(64, 64);
    return {
        {"huge.png", png_claiming(100000, 100000), "is 100000 x 100000 pixels; at most 32768 a side"},
        {"two_to_31.png", png_claiming(1u << 31, 1u << 31), "is 2147483648 x 2147483648 pixels; at most 32768 a side"},
        {"truncated.png", png.substr(0, 45), "is truncated"},
        {"twenty_bytes.png", png.substr(0, 20), "is truncated"},
        {"text.png", "This is not a picture, only named like one.\n",
         "is not a PNG or JPEG image, nor a raster GDAL reads (a GeoTIFF...)"},
        {"no_eoi.jpg", jpeg_without_end(), "is truncated"},
    };
}

}  // namespace haulpath::test
