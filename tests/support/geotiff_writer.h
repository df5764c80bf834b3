#pragma once
// GeoTIFF files composed by the tests byte by byte, as the TIFF 6.0 and
// GeoTIFF 1.0 specifications lay them out: one uncompressed strip of 8-bit
// RGB pixels, placed by a tie point and a pixel scale (or by a full
// transformation matrix, for a turned image) and named by an EPSG code in
// the GeoKey directory. Written here, not with GDAL, so that what the tests
// read back is checked against a file made independently of the reader.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace haulpath::test {

struct GeoTiffSpec {
    int width_px = 40, height_px = 30;
    // The top-left corner of the top-left pixel, and a pixel's size.
    double corner_x_m = 0.0, corner_y_m = 0.0;
    double pixel_x_m = 1.0, pixel_y_m = 1.0;
    double rotation_deg = 0.0;  // not 0: placed by a transformation matrix instead
    int epsg = 28350;           // GDA94 / MGA zone 50
    bool geographic = false;    // the code is a geographic system's (4326)
    // The pixel (x, y)'s red, green and blue.
    std::function<void(int x, int y, std::uint8_t rgb[3])> pixel = [](int x, int y, std::uint8_t rgb[3]) {
        rgb[0] = static_cast<std::uint8_t>(x * 5 + y);
        rgb[1] = static_cast<std::uint8_t>(y * 7);
        rgb[2] = static_cast<std::uint8_t>(200 - x);
    };
};

inline std::string geotiff_bytes(const GeoTiffSpec& spec) {
    std::string out;
    const auto put16 = [&](std::string& s, std::uint16_t v) {
        s.push_back(static_cast<char>(v & 0xFF));
        s.push_back(static_cast<char>(v >> 8));
    };
    const auto put32 = [&](std::string& s, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
    };
    const auto put_double = [&](std::string& s, double v) {
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        for (int i = 0; i < 8; ++i) s.push_back(static_cast<char>((bits >> (8 * i)) & 0xFF));
    };
    struct Entry {
        std::uint16_t tag, type;
        std::uint32_t count;
        std::string data;  // the values, little-endian
    };
    std::vector<Entry> entries;
    const auto shorts = [&](std::uint16_t tag, std::vector<std::uint16_t> values) {
        Entry e{tag, 3, static_cast<std::uint32_t>(values.size()), ""};
        for (const std::uint16_t v : values) put16(e.data, v);
        entries.push_back(e);
    };
    const auto longs = [&](std::uint16_t tag, std::vector<std::uint32_t> values) {
        Entry e{tag, 4, static_cast<std::uint32_t>(values.size()), ""};
        for (const std::uint32_t v : values) put32(e.data, v);
        entries.push_back(e);
    };
    const auto doubles = [&](std::uint16_t tag, std::vector<double> values) {
        Entry e{tag, 12, static_cast<std::uint32_t>(values.size()), ""};
        for (const double v : values) put_double(e.data, v);
        entries.push_back(e);
    };
    const std::uint32_t w = static_cast<std::uint32_t>(spec.width_px), h = static_cast<std::uint32_t>(spec.height_px);
    std::string pixels;
    for (int y = 0; y < spec.height_px; ++y)
        for (int x = 0; x < spec.width_px; ++x) {
            std::uint8_t rgb[3];
            spec.pixel(x, y, rgb);
            pixels.append(reinterpret_cast<const char*>(rgb), 3);
        }
    shorts(256, {static_cast<std::uint16_t>(w)});
    shorts(257, {static_cast<std::uint16_t>(h)});
    shorts(258, {8, 8, 8});
    shorts(259, {1});  // no compression
    shorts(262, {2});  // RGB
    longs(273, {0});   // the strip's offset, set below
    shorts(277, {3});
    longs(278, {h});
    longs(279, {static_cast<std::uint32_t>(pixels.size())});
    shorts(284, {1});  // chunky
    if (spec.rotation_deg == 0.0) {
        doubles(33550, {spec.pixel_x_m, spec.pixel_y_m, 0.0});
        doubles(33922, {0.0, 0.0, 0.0, spec.corner_x_m, spec.corner_y_m, 0.0});
    }
    if (spec.rotation_deg != 0.0) {
        const double a = spec.rotation_deg * 3.14159265358979323846 / 180.0;
        const double c = std::cos(a), s = std::sin(a);
        doubles(34264, {spec.pixel_x_m * c, spec.pixel_y_m * s, 0.0, spec.corner_x_m,  //
                        spec.pixel_x_m * s, -spec.pixel_y_m * c, 0.0, spec.corner_y_m,  //
                        0.0, 0.0, 0.0, 0.0,                                            //
                        0.0, 0.0, 0.0, 1.0});
    }
    // GeoKeys: the model type (1 projected, 2 geographic), pixels as areas,
    // and the coordinate system's EPSG code.
    const std::uint16_t model = spec.geographic ? 2 : 1;
    const std::uint16_t system_key = spec.geographic ? 2048 : 3072;
    shorts(34735, {1, 1, 0, 3, 1024, 0, 1, model, 1025, 0, 1, 1, system_key, 0, 1,
                   static_cast<std::uint16_t>(spec.epsg)});

    // Header, then the directory, then the values too long to sit in it, then
    // the pixels.
    put16(out, 0x4949);  // "II": little-endian
    put16(out, 42);
    put32(out, 8);
    const std::uint32_t directory_size = 2 + 12 * static_cast<std::uint32_t>(entries.size()) + 4;
    std::uint32_t data_at = 8 + directory_size;
    std::string data;
    std::string directory;
    put16(directory, static_cast<std::uint16_t>(entries.size()));
    std::uint32_t strip_entry = 0;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const Entry& e = entries[i];
        put16(directory, e.tag);
        put16(directory, e.type);
        put32(directory, e.count);
        if (e.tag == 273) strip_entry = static_cast<std::uint32_t>(directory.size());
        if (e.data.size() <= 4) {
            std::string inline_data = e.data;
            inline_data.resize(4, '\0');
            directory += inline_data;
        } else {
            put32(directory, data_at + static_cast<std::uint32_t>(data.size()));
            data += e.data;
            if (data.size() % 2) data.push_back('\0');
        }
    }
    put32(directory, 0);  // no next directory
    const std::uint32_t pixels_at = data_at + static_cast<std::uint32_t>(data.size());
    std::string offset;
    put32(offset, pixels_at);
    directory.replace(strip_entry, 4, offset);
    return out + directory + data + pixels;
}

}  // namespace haulpath::test
