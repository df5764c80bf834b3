// Site images in core: the check that every reader runs first (crafted files
// that lie about their size, end early or are not images at all, each with its
// exact message, from the check and from the project loader), the bounded
// decoder's box filter and placement, and the encoders.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "haulpath/io/image_pixels.h"
#include "haulpath/io/image_size.h"
#include "haulpath/io/project_file.h"
#include "temp_dir.h"
#include "test_images.h"

using namespace haulpath;
namespace fs = std::filesystem;

using haulpath::test::TempDir;

namespace {

// An image whose pixel (x, y) is `colour(x, y)`, opaque.
template <class Colour>
RgbaImage make_image(int width, int height, Colour colour) {
    RgbaImage image;
    image.width_px = width;
    image.height_px = height;
    image.rgba.resize(static_cast<std::size_t>(width) * height * 4);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * width + x) * 4];
            colour(x, y, p);
            p[3] = 255;
        }
    return image;
}

const std::uint8_t* pixel(const RgbaImage& image, int x, int y) {
    return &image.rgba[(static_cast<std::size_t>(y) * image.width_px + x) * 4];
}

std::string small_png() {
    return encode_png(make_image(40, 30, [](int x, int y, std::uint8_t* p) {
        p[0] = static_cast<std::uint8_t>(6 * x);
        p[1] = static_cast<std::uint8_t>(8 * y);
        p[2] = 100;
    }));
}

std::string small_jpeg() {
    return encode_jpeg(make_image(64, 48, [](int x, int y, std::uint8_t* p) {
                           p[0] = static_cast<std::uint8_t>(3 * x);
                           p[1] = static_cast<std::uint8_t>(4 * y);
                           p[2] = 90;
                       }),
                       90);
}

// The shared crafted files, and the same faults in files our encoders wrote.
std::vector<test::CraftedImage> crafted_files() {
    std::vector<test::CraftedImage> files = test::crafted_site_images();
    const std::string png = small_png(), jpeg = small_jpeg();
    files.push_back({"half.png", png.substr(0, png.size() / 2), "is truncated"});
    files.push_back({"no_eoi_encoded.jpg", jpeg.substr(0, jpeg.size() - 2), "is truncated"});
    return files;
}

}  // namespace

TEST_CASE("sound PNGs and JPEGs pass the check with their format and size") {
    const ImageCheck png = check_image(small_png());
    CHECK(png.ok());
    CHECK(png.format == ImageFormat::Png);
    CHECK(png.size.width_px == 40);
    CHECK(png.size.height_px == 30);
    const ImageCheck jpeg = check_image(small_jpeg());
    CHECK(jpeg.ok());
    CHECK(jpeg.format == ImageFormat::Jpeg);
    CHECK(jpeg.size.width_px == 64);
    CHECK(jpeg.size.height_px == 48);
    // A 20,000 px orthophoto is within the limits; so are the limits themselves.
    CHECK(check_image(test::png_claiming(20000, 20000)).ok());
    CHECK(check_image(test::png_claiming(32768, 16384)).ok());
    CHECK(check_image(test::png_claiming(1, 32768)).ok());
    // Bytes after IEND are ignored, as decoders ignore them.
    CHECK(check_image(small_png() + "trailing").ok());
    CHECK(std::string(image_mime_type(ImageFormat::Png)) == "image/png");
    CHECK(std::string(image_mime_type(ImageFormat::Jpeg)) == "image/jpeg");
}

TEST_CASE("crafted headers and cut files are refused with the exact problem") {
    for (const test::CraftedImage& file : crafted_files()) {
        CAPTURE(file.name);
        // Bytes in memory are PNG or JPEG or nothing: only a file is offered
        // to GDAL as a raster.
        const std::string in_memory =
            file.name == std::string("text.png") ? "is not a PNG or JPEG image" : std::string(file.problem);
        CHECK(check_image(file.bytes).problem == in_memory);
    }
    CHECK(check_image(test::png_claiming(32769, 10)).problem == "is 32769 x 10 pixels; at most 32768 a side");
    CHECK(check_image(test::png_claiming(30000, 30000)).problem ==
          "is 30000 x 30000 pixels; at most 536870912 pixels in all");
    CHECK(check_image(test::png_claiming(0, 5)).problem == "is 0 x 5 pixels; at least 1 a side");
    CHECK(check_image("").problem == "is not a PNG or JPEG image");
    CHECK(check_image("GIF89a............................").problem == "is not a PNG or JPEG image");
    CHECK(check_image(std::string("\x89PNG", 4)).problem == "is truncated");
    CHECK(check_image(std::string("\xff\xd8", 2)).problem == "is truncated");
    // A JPEG header and a frame 200 x 100, then nothing: cut short before its scan.
    const std::string jpeg_head("\xff\xd8\xff\xe0\x00\x04\x00\x00\xff\xc0\x00\x11\x08\x00\x64\x00\xc8\x03", 18);
    CHECK(check_image(jpeg_head).problem == "is truncated");
    // The chunk after IHDR claims more bytes than the file has.
    const std::string png = small_png();
    CHECK(check_image(png.substr(0, 33) + std::string("\x00\x10\x00\x00IDAT", 8) + "xx").problem == "is truncated");
    // Not IHDR first; an IEND with data; no image data at all.
    CHECK(check_image(std::string("\x89PNG\r\n\x1a\n", 8) + test::png_chunk("IDAT", "") + png.substr(8)).problem ==
          "is a damaged PNG");
    std::string no_data = test::png_claiming(10, 10);
    no_data.erase(33, 20);
    CHECK(check_image(no_data).problem == "is a damaged PNG");
    // A JPEG's segment that is not a marker.
    CHECK(check_image(std::string("\xff\xd8\xff\xe0\x00\x04\x00\x00\x12\x34", 10)).problem == "is a damaged JPEG");
}

TEST_CASE("the check reads files in pieces and names what cannot be read") {
    TempDir dir;
    const ImageCheck png = check_image_file(dir.write("site.png", small_png()));
    CHECK(png.ok());
    CHECK(png.size.width_px == 40);
    CHECK(check_image_file(dir.write("cut.png", small_png().substr(0, 50))).problem == "is truncated");
    CHECK(check_image_file((dir.path() / "absent.png").string()).problem == "cannot be read: No such file or directory");
    CHECK(check_image_file(dir.path().string()).problem == "cannot be read: Is a directory");
    CHECK(image_problem_message("x.png", "is truncated") == "\"x.png\" is truncated");
}

TEST_CASE("the project loads beside an unusable image, the warning naming the file and the problem") {
    TempDir dir;
    for (const test::CraftedImage& file : crafted_files()) {
        CAPTURE(file.name);
        dir.write(file.name, file.bytes);
        const std::string json = std::string("{\"haulpath_project\": 1, \"site\": {\"image\": \"") + file.name +
                                 "\"}, \"pairs\": [], \"dumps\": []}";
        const LoadedProject project = parse_project(json, "site.json", dir.path().string());
        REQUIRE(project.warnings.size() == 1);
        CHECK(project.warnings[0] == std::string("site.json: /site/image: \"") + file.name + "\" " + file.problem);
        CHECK(project.scene.site.image == file.name);
    }
    dir.write("good.png", small_png());
    CHECK(parse_project("{\"haulpath_project\": 1, \"site\": {\"image\": \"good.png\"}, \"pairs\": [], \"dumps\": []}",
                        "site.json", dir.path().string())
              .warnings.empty());
}

TEST_CASE("fitted sizes: the image itself when it fits, else the longer side at the limit") {
    CHECK(fitted_size({100, 50}, 100).width_px == 100);
    CHECK(fitted_size({100, 50}, 100).height_px == 50);
    const ImageSize wide = fitted_size({20000, 15000}, 8192);
    CHECK(wide.width_px == 8192);
    CHECK(wide.height_px == 6144);
    const ImageSize tall = fitted_size({4096, 4097}, 2400);
    CHECK(tall.height_px == 2400);
    CHECK(tall.width_px == 2399);
    CHECK(fitted_size({32768, 1}, 64).height_px == 1);
}

TEST_CASE("decoding at the image's size gives its pixels back exactly") {
    const RgbaImage original = make_image(37, 23, [](int x, int y, std::uint8_t* p) {
        p[0] = static_cast<std::uint8_t>(7 * x);
        p[1] = static_cast<std::uint8_t>(11 * y);
        p[2] = static_cast<std::uint8_t>(x ^ y);
    });
    const DecodedImage decoded = decode_image(encode_png(original), 64);
    REQUIRE(decoded.ok());
    CHECK(decoded.pixels.width_px == 37);
    CHECK(decoded.pixels.height_px == 23);
    CHECK(decoded.pixels.opaque);
    CHECK(decoded.pixels.rgba == original.rgba);
}

TEST_CASE("downsampling by a fraction averages each output pixel's own rectangle of the image") {
    // 10 x 4 pixels into 4 x 2: each output pixel covers 2.5 x 2 of them, so
    // the one at x = 1 takes half of column 2 and columns 3 and 4 whole.
    const RgbaImage original = make_image(10, 4, [](int x, int y, std::uint8_t* p) {
        p[0] = static_cast<std::uint8_t>(20 * x);
        p[1] = static_cast<std::uint8_t>(y < 2 ? 0 : 200);
        p[2] = 0;
    });
    const DecodedImage decoded = decode_image(encode_png(original), 4);
    REQUIRE(decoded.ok());
    REQUIRE(decoded.pixels.width_px == 4);
    REQUIRE(decoded.pixels.height_px == 2);
    CHECK(decoded.check.size.width_px == 10);
    for (int x = 0; x < 4; ++x) {
        CAPTURE(x);
        // Columns [2.5 x, 2.5 x + 2.5): the mean of 20 * column over that span.
        const double a = 2.5 * x, b = a + 2.5;
        double sum = 0.0;
        for (int c = 0; c < 10; ++c) sum += 20.0 * c * std::max(0.0, std::min(b, c + 1.0) - std::max(a, double(c)));
        CHECK(pixel(decoded.pixels, x, 0)[0] == static_cast<int>(std::lround(sum / 2.5)));
        CHECK(pixel(decoded.pixels, x, 0)[1] == 0);
        CHECK(pixel(decoded.pixels, x, 1)[1] == 200);
    }
}

TEST_CASE("a transparent image is averaged by its alpha, so no colour bleeds from clear pixels") {
    RgbaImage image = make_image(4, 2, [](int x, int, std::uint8_t* p) {
        p[0] = x < 2 ? 0 : 250;
        p[1] = 0;
        p[2] = 0;
    });
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) image.rgba[(static_cast<std::size_t>(y) * 4 + x) * 4 + 3] = 0;
    image.opaque = false;
    const DecodedImage decoded = decode_image(encode_png(image), 1);
    REQUIRE(decoded.ok());
    CHECK_FALSE(decoded.pixels.opaque);
    REQUIRE(decoded.pixels.width_px == 1);
    CHECK(decoded.pixels.rgba[0] == 250);
    CHECK(decoded.pixels.rgba[3] == 128);
}

TEST_CASE("interlaced PNGs and scaled JPEGs come out as the same picture") {
    TempDir dir;
    const auto gradient = [](int x, int y, int width, int height, std::uint8_t* rgb) {
        rgb[0] = static_cast<std::uint8_t>(255 * x / width);
        rgb[1] = static_cast<std::uint8_t>(255 * y / height);
        rgb[2] = 60;
    };
    const std::string plain = (dir.path() / "plain.png").string(), adam7 = (dir.path() / "adam7.png").string();
    test::write_png(plain, 301, 203, gradient);
    test::write_png(adam7, 301, 203, gradient, {6, true});
    const DecodedImage a = decode_image_file(plain, 50), b = decode_image_file(adam7, 50);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    REQUIRE(b.pixels.width_px == 50);
    REQUIRE(b.pixels.height_px == 34);
    // At its own size an interlaced image is exact.
    CHECK(decode_image_file(adam7, 400).pixels.rgba == decode_image_file(plain, 400).pixels.rgba);
    const RgbaImage photo = make_image(1000, 600, [&](int x, int y, std::uint8_t* p) { gradient(x, y, 1000, 600, p); });
    const DecodedImage c = decode_image(encode_jpeg(photo, 95), 50);
    REQUIRE(c.ok());
    REQUIRE(c.pixels.width_px == 50);
    REQUIRE(c.pixels.height_px == 30);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 50; ++x) {
            CAPTURE(x);
            CAPTURE(y);
            // Each output pixel is the mean over its 20 x 20 block of the gradient.
            CHECK(std::abs(pixel(c.pixels, x, y)[0] - 255.0 * (20 * x + 9.5) / 1000.0) <= 3.0);
            CHECK(std::abs(pixel(c.pixels, x, y)[1] - 255.0 * (20 * y + 9.5) / 600.0) <= 3.0);
        }
    for (int y = 0; y < 34; ++y)
        for (int x = 0; x < 50; ++x) {
            CAPTURE(x);
            CAPTURE(y);
            CHECK(std::abs(pixel(a.pixels, x, y)[0] - pixel(b.pixels, x, y)[0]) <= 1);
            CHECK(std::abs(pixel(a.pixels, x, y)[1] - pixel(b.pixels, x, y)[1]) <= 5);
        }
}

TEST_CASE("image data that fails to decode is named as such, not as a bad file") {
    // Sound chunks around a deflate stream of garbage.
    std::string png = test::png_claiming(8, 8);
    const std::size_t idat = png.find("IDAT") - 4;
    png = png.substr(0, idat) + test::png_chunk("IDAT", "\x78\x9c garbage, not deflate") + test::png_chunk("IEND", "");
    REQUIRE(check_image(png).ok());
    const DecodedImage decoded = decode_image(png, 64);
    CHECK_FALSE(decoded.ok());
    CHECK(decoded.check.ok());
    CHECK(decoded.decode_error.rfind("cannot be decoded: ", 0) == 0);
    CHECK(decoded.pixels.rgba.empty());
    CHECK(decode_image("not an image", 64).problem() == "is not a PNG or JPEG image");
}

TEST_CASE("the encoders write what the decoder reads back") {
    const RgbaImage image = make_image(33, 17, [](int x, int y, std::uint8_t* p) {
        p[0] = static_cast<std::uint8_t>(5 * x);
        p[1] = static_cast<std::uint8_t>(9 * y);
        p[2] = 128;
    });
    const std::string png = encode_png(image), jpeg = encode_jpeg(image, 90);
    CHECK(check_image(png).format == ImageFormat::Png);
    CHECK(check_image(jpeg).format == ImageFormat::Jpeg);
    CHECK(check_image(jpeg).ok());
    CHECK(decode_image(png, 100).pixels.rgba == image.rgba);
    const DecodedImage lossy = decode_image(jpeg, 100);
    REQUIRE(lossy.ok());
    CHECK(std::abs(pixel(lossy.pixels, 20, 10)[0] - 100) <= 6);
    CHECK(encode_png(image) == png);  // the same bytes every time
    CHECK(encode_png(RgbaImage{}).empty());
}
