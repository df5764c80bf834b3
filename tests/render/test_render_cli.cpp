// haulpath-cli render as a user runs it: a PNG of the requested size, the same
// bytes every run, and clear errors (exit 2) that leave nothing half-written.
#include <doctest/doctest.h>

#include <unistd.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "temp_dir.h"
#include "image.h"

namespace {

namespace fs = std::filesystem;
using haulpath::test::entries;
using haulpath::test::fixture;
using haulpath::test::kDemo;
using haulpath::test::TempDir;
using haulpath::test::read_file;
using haulpath::test::run_cli;

}  // namespace

TEST_CASE("render writes a PNG of the requested size, the same bytes every run") {
    TempDir dir;
    for (const char* view : {"app", "canvas"}) {
        CAPTURE(view);
        const std::string first = dir / (std::string(view) + "1.png");
        const std::string second = dir / (std::string(view) + "2.png");
        const auto a = run_cli({"render", kDemo, "-o", first, "--size", "640x400", "--view", view, "--variant", "both",
                                "--select", "East->Rear"});
        REQUIRE(a.exit_code == 0);
        CHECK(a.err.find("wrote " + first) != std::string::npos);
        const auto b = run_cli({"render", kDemo, "--output=" + second, "--size=640x400", "--view", view, "--select",
                                "East -> Rear"});
        REQUIRE(b.exit_code == 0);
        haulpath::shell::Rgba8Image image;
        REQUIRE(haulpath::shell::readImage(first, image));
        CHECK(image.width_px == 640);
        CHECK(image.height_px == 400);
        CHECK(read_file(first) == read_file(second));
    }
}

TEST_CASE("an invalid project gives the core's message and exit 2, and writes nothing") {
    TempDir dir;
    const std::string out = dir / "out.png";
    const auto result = run_cli({"render", fixture("bad_bearing.json"), "-o", out});
    CHECK(result.exit_code == 2);
    CHECK(result.err.rfind("haulpath-cli: " + fixture("bad_bearing.json") + ": /", 0) == 0);
    CHECK(result.err.find("expected a number") != std::string::npos);
    CHECK(entries(dir.path()).empty());
    const auto missing = run_cli({"render", dir / "nope.json", "-o", out});
    CHECK(missing.exit_code == 2);
    CHECK(missing.err.find("cannot open file") != std::string::npos);
}

TEST_CASE("a bad size, view, variant or route is a usage error with exit 2") {
    TempDir dir;
    const std::string out = dir / "out.png";
    for (const char* size : {"1600", "0x100", "100x", "63x100", "100x8193", "axb", "-5x100", "1600x1000x3"}) {
        CAPTURE(size);
        const auto result = run_cli({"render", kDemo, "-o", out, "--size", size});
        CHECK(result.exit_code == 2);
        CHECK(result.err.find("--size: expected WIDTHxHEIGHT in pixels, each 64 to 8192, got '" + std::string(size) +
                              "'") != std::string::npos);
    }
    const auto view = run_cli({"render", kDemo, "-o", out, "--view", "slide"});
    CHECK(view.exit_code == 2);
    CHECK(view.err.find("--view: expected app or canvas, got 'slide'") != std::string::npos);
    const auto variant = run_cli({"render", kDemo, "-o", out, "--variant", "none"});
    CHECK(variant.exit_code == 2);
    CHECK(variant.err.find("--variant: expected both, turntable or reverse, got 'none'") != std::string::npos);
    const auto route = run_cli({"render", kDemo, "-o", out, "--select", "North->Front"});
    CHECK(route.exit_code == 2);
    CHECK(route.err.find("--select: no route 'North->Front'; the routes are West->Front") != std::string::npos);
    const auto no_output = run_cli({"render", kDemo});
    CHECK(no_output.exit_code == 2);
    CHECK(no_output.err.find("give the image file with -o OUT.png") != std::string::npos);
    CHECK(entries(dir.path()).empty());
}

TEST_CASE("--centre and --scale draw the view asked for: the point given at the image's middle, at that zoom") {
    TempDir dir;
    const std::string out = dir / "view.png";
    // The demo's Front dump is at (0, -18): its white knob in the middle.
    const auto centred = run_cli({"render", kDemo, "-o", out, "--size", "800x500", "--view", "canvas", "--centre",
                                  "0,-18", "--scale", "8"});
    REQUIRE(centred.exit_code == 0);
    haulpath::shell::Rgba8Image image;
    REQUIRE(haulpath::shell::readImage(out, image));
    const auto white_near_middle = [&](const haulpath::shell::Rgba8Image& im) {
        int white = 0;
        for (int y = im.height_px / 2 - 2; y <= im.height_px / 2 + 2; ++y)
            for (int x = im.width_px / 2 - 2; x <= im.width_px / 2 + 2; ++x) {
                const std::uint8_t* p = im.pixel(x, y);
                if (p[0] >= 235 && p[1] >= 235 && p[2] >= 235) ++white;
            }
        return white;
    };
    CHECK(white_near_middle(image) >= 20);
    // The demo in a survey grid, its origin stated at the shift: --centre is
    // in the grid, where the Front dump now is.
    {
        nlohmann::json demo = nlohmann::json::parse(read_file(kDemo));
        const double east_m = 652341.5, north_m = 7483120.25;
        for (nlohmann::json& dump : demo["dumps"]) {
            dump["x_m"] = dump["x_m"].get<double>() + east_m;
            dump["y_m"] = dump["y_m"].get<double>() + north_m;
        }
        for (nlohmann::json& pair : demo["pairs"])
            for (const char* end : {"entry", "exit"}) {
                pair[end]["x_m"] = pair[end]["x_m"].get<double>() + east_m;
                pair[end]["y_m"] = pair[end]["y_m"].get<double>() + north_m;
            }
        demo["site"]["origin"] = {{"x_m", east_m}, {"y_m", north_m}};
        // Only the points moved: no barriers, boundary or pins to move with them.
        demo.erase("barriers");
        demo.erase("routes");
        demo["site"]["boundary"] = nullptr;
        demo["site"]["image"] = "";
        const std::string grid_project = dir / "grid.json";
        std::ofstream(grid_project) << demo.dump(2);
        const std::string grid_out = dir / "grid.png";
        REQUIRE(run_cli({"render", grid_project, "-o", grid_out, "--size", "800x500", "--view", "canvas", "--centre",
                         "652341.5,7483102.25", "--scale", "8"})
                    .exit_code == 0);
        haulpath::shell::Rgba8Image grid_image;
        REQUIRE(haulpath::shell::readImage(grid_out, grid_image));
        CHECK(white_near_middle(grid_image) >= 20);
        // The site's own coordinates there are 0, -18: nothing of it.
        REQUIRE(run_cli({"render", grid_project, "-o", grid_out, "--size", "800x500", "--view", "canvas", "--centre",
                         "0,-18", "--scale", "8"})
                    .exit_code == 0);
        REQUIRE(haulpath::shell::readImage(grid_out, grid_image));
        CHECK(white_near_middle(grid_image) == 0);
    }
    // 40 m away, nothing white is there.
    REQUIRE(run_cli({"render", kDemo, "-o", out, "--size", "800x500", "--view", "canvas", "--centre", "40,-18",
                     "--scale", "8"})
                .exit_code == 0);
    REQUIRE(haulpath::shell::readImage(out, image));
    CHECK(white_near_middle(image) == 0);

    const std::string bad = dir / "bad.png";
    for (const auto& [centre, scale, message] : std::vector<std::array<std::string, 3>>{
             {"0", "8", "--centre: expected X,Y in metres, each from -100000000 to 100000000 m, got '0'"},
             {"0,2e8", "8", "--centre: expected X,Y in metres, each from -100000000 to 100000000 m, got '0,2e8'"},
             {"0,nan", "8", "--centre: expected X,Y in metres"},
             {"0,0", "0", "--scale: expected pixels per metre, from 0.01 to 200, got '0'"},
             {"0,0", "8x", "--scale: expected pixels per metre, from 0.01 to 200, got '8x'"},
             {"0,0", "", "render: give --centre and --scale together, or neither"},
         }) {
        CAPTURE(centre);
        CAPTURE(scale);
        std::vector<std::string> args = {"render", kDemo, "-o", bad, "--centre", centre};
        if (!scale.empty()) args.insert(args.end(), {"--scale", scale});
        const auto result = run_cli(args);
        CHECK(result.exit_code == 2);
        CHECK(result.err.find(message) != std::string::npos);
    }
    CHECK_FALSE(fs::exists(bad));
}

TEST_CASE("an unwritable output says so, and an existing file is left as it was") {
    TempDir dir;
    const auto missing_dir = run_cli({"render", kDemo, "-o", dir / "no/such/dir.png", "--size", "200x100"});
    CHECK(missing_dir.exit_code == 2);
    CHECK(missing_dir.err.find("haulpath-cli: " + (dir / "no/such/dir.png") + ": cannot write: No such file or directory") !=
          std::string::npos);

    const std::string existing = dir / "keep.png";
    { std::ofstream(existing) << "old"; }
    const auto bad_project = run_cli({"render", fixture("bad_bearing.json"), "-o", existing});
    CHECK(bad_project.exit_code == 2);
    CHECK(read_file(existing) == "old");
    CHECK(entries(dir.path()).size() == 1);  // no temporary file left behind
}

TEST_CASE("render --help shows its usage") {
    const auto result = run_cli({"render", "--help"});
    CHECK(result.exit_code == 0);
    CHECK(result.out.find("haulpath-cli render PROJECT -o OUT.png") != std::string::npos);
}
