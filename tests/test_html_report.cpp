// The client report: what is in the page, and what headless Chromium draws of it.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <stb/stb_image.h>

#include "haulpath/report/html_report.h"
#include "haulpath/io/image_size.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/route_palette.h"
#include "haulpath/scene/solve.h"

using namespace haulpath;
namespace fs = std::filesystem;

namespace {

const std::string kDemoDir = std::string(HAULPATH_ASSETS_DIR) + "/demo";

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

size_t count(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

std::string demo_report() {
    const Scene scene = load_project(kDemoDir + "/demo.json").scene;
    return report_html(scene, solve(scene), {"demo", read_file(kDemoDir + "/site.png")});
}

// Runs Chromium headless as the probe of this machine does; true on success.
bool chromium(const std::string& args) {
    const std::string profile = (fs::temp_directory_path() / ("haulpath_chromium_" + std::to_string(getpid()))).string();
    const std::string command =
        "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking "
        "--disable-component-update --disable-sync --hide-scrollbars --user-data-dir=" + profile + " " + args +
        " >/dev/null 2>&1";
    const int status = std::system(command.c_str());
    fs::remove_all(profile);
    return status == 0;
}

struct Image {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
    int near(Rgb8 c, int tolerance) const {
        int n = 0;
        for (size_t i = 0; i + 2 < rgb.size(); i += 3)
            if (std::abs(rgb[i] - c.r) + std::abs(rgb[i + 1] - c.g) + std::abs(rgb[i + 2] - c.b) <= tolerance) ++n;
        return n;
    }
};

Image load_png(const std::string& path) {
    Image img;
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &img.width, &img.height, &channels, 3);
    REQUIRE(data != nullptr);
    img.rgb.assign(data, data + 3 * static_cast<size_t>(img.width) * img.height);
    stbi_image_free(data);
    return img;
}

}  // namespace

TEST_CASE("base64 and image headers") {
    CHECK(base64("") == "");
    CHECK(base64("f") == "Zg==");
    CHECK(base64("fo") == "Zm8=");
    CHECK(base64("foo") == "Zm9v");
    CHECK(base64("foobar") == "Zm9vYmFy");
    CHECK(base64(std::string("\xff\x00\x80", 3)) == "/wCA");
    const std::optional<ImageSize> png = image_size(read_file(kDemoDir + "/site.png"));
    REQUIRE(png.has_value());
    CHECK(png->width_px == 1600);
    CHECK(png->height_px == 1200);
    // A JPEG: start of image, an APP0 segment, then a baseline frame 200 x 100.
    const std::string jpeg("\xff\xd8\xff\xe0\x00\x04\x00\x00\xff\xc0\x00\x11\x08\x00\x64\x00\xc8\x03", 18);
    const std::optional<ImageSize> j = image_size(jpeg + std::string(20, '\0'));
    REQUIRE(j.has_value());
    CHECK(j->width_px == 200);
    CHECK(j->height_px == 100);
    CHECK(std::string(image_mime_type(jpeg)) == "image/jpeg");
    CHECK_FALSE(image_size("GIF89a............................").has_value());
}

TEST_CASE("the report holds both maps, the results, a speed profile per route and the parameters") {
    const std::string html = demo_report();
    CHECK(count(html, "<svg class=\"map\"") == 2);
    CHECK(count(html, "<svg class=\"chart\"") == 4);  // a speed profile a route
    CHECK(count(html, "<svg class=\"chart sensitivity\"") == 1);
    CHECK(count(html, "data:image/png;base64,") == 1);  // embedded once, drawn twice
    CHECK(count(html, "<use href=\"#site-image\"/>") == 2);
    CHECK(html.find("truck hours") != std::string::npos);
    CHECK(html.find("West &rarr; Front") != std::string::npos);
    CHECK(html.find("Turning circle radius") != std::string::npos);
    CHECK(html.find("@page { size: A4;") != std::string::npos);
    // What the figures hang on: the sensitivity, the rules in force, our assumptions.
    CHECK(html.find("What the saving hangs on") != std::string::npos);
    CHECK(html.find("Rules in force") != std::string::npos);
    CHECK(html.find("4 of 4 routes reverse from a point set in the project") != std::string::npos);
    CHECK(html.find("Fastest: the reverse point that makes the trip quickest, with a straight of 15 m") !=
          std::string::npos);
    CHECK(html.find("no time is given to the gear change") != std::string::npos);
    // Names are escaped.
    Scene scene = load_project(kDemoDir + "/demo.json").scene;
    scene.pairs[0].name = "<b>West & co</b>";
    const std::string escaped = report_html(scene, solve(scene), {"t", ""});
    CHECK(escaped.find("<b>West") == std::string::npos);
    CHECK(escaped.find("&lt;b&gt;West &amp; co&lt;/b&gt;") != std::string::npos);
    // Without an image the maps frame the paths on a plain ground.
    CHECK(count(escaped, "<use href=\"#site-image\"/>") == 0);
    CHECK(count(escaped, "<svg class=\"map\"") == 2);
}

TEST_CASE("headless Chromium draws the report: site, every route's colour, the headline, A4 pages") {
    const fs::path dir = fs::temp_directory_path() / ("haulpath_report_" + std::to_string(getpid()));
    fs::create_directories(dir);
    const fs::path html = dir / "report.html", shot = dir / "report.png", pdf = dir / "report.pdf";
    std::ofstream(html) << demo_report();

    REQUIRE(chromium("--window-size=1240,1800 --screenshot=" + shot.string() + " file://" + html.string()));
    const Image img = load_png(shot.string());
    CHECK(img.width == 1240);
    // The site image shows in the maps: its cleared pad's gravel.
    CHECK(img.near({196, 176, 146}, 40) > 20000);
    // Each route's colour: its paths, legend swatch, table swatch and speed trace.
    for (int i = 0; i < 4; ++i) {
        CAPTURE(i);
        CHECK(img.near(route_colour(i), 30) > 300);
    }
    // The headline figures are drawn in the report's green.
    CHECK(img.near({19, 111, 58}, 40) > 500);

    REQUIRE(chromium("--no-pdf-header-footer --print-to-pdf=" + pdf.string() + " file://" + html.string()));
    const std::string pdf_bytes = read_file(pdf);
    const size_t pages = count(pdf_bytes, "/Type /Page") - count(pdf_bytes, "/Type /Pages");
    CHECK(pages >= 2);
    CHECK(pages <= 6);
    fs::remove_all(dir);
}
