// haulpath-cli render as a user runs it: a PNG of the requested size, the same
// bytes every run, and clear errors (exit 2) that leave nothing half-written.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>

#include "cli_runner.h"
#include "image.h"

namespace {

namespace fs = std::filesystem;
using haulpath::test::fixture;
using haulpath::test::read_file;
using haulpath::test::run_cli;

std::string demo() { return std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json"; }

struct TempDir {
    fs::path path = fs::temp_directory_path() / ("haulpath_render_cli_" + std::to_string(getpid()));
    TempDir() { fs::create_directories(path); }
    ~TempDir() { fs::remove_all(path); }
    std::string operator/(const std::string& name) const { return (path / name).string(); }
    std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), {})); }
};

}  // namespace

TEST_CASE("render writes a PNG of the requested size, the same bytes every run") {
    TempDir dir;
    for (const char* view : {"app", "canvas"}) {
        CAPTURE(view);
        const std::string first = dir / (std::string(view) + "1.png");
        const std::string second = dir / (std::string(view) + "2.png");
        const auto a = run_cli({"render", demo(), "-o", first, "--size", "640x400", "--view", view, "--variant", "both",
                                "--select", "East->Rear"});
        REQUIRE(a.exit_code == 0);
        CHECK(a.err.find("wrote " + first) != std::string::npos);
        const auto b = run_cli({"render", demo(), "--output=" + second, "--size=640x400", "--view", view, "--select",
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
    CHECK(dir.entries() == 0);
    const auto missing = run_cli({"render", dir / "nope.json", "-o", out});
    CHECK(missing.exit_code == 2);
    CHECK(missing.err.find("cannot open file") != std::string::npos);
}

TEST_CASE("a bad size, view, variant or route is a usage error with exit 2") {
    TempDir dir;
    const std::string out = dir / "out.png";
    for (const char* size : {"1600", "0x100", "100x", "63x100", "100x8193", "axb", "-5x100", "1600x1000x3"}) {
        CAPTURE(size);
        const auto result = run_cli({"render", demo(), "-o", out, "--size", size});
        CHECK(result.exit_code == 2);
        CHECK(result.err.find("--size: expected WIDTHxHEIGHT in pixels, each 64 to 8192, got '" + std::string(size) +
                              "'") != std::string::npos);
    }
    const auto view = run_cli({"render", demo(), "-o", out, "--view", "slide"});
    CHECK(view.exit_code == 2);
    CHECK(view.err.find("--view: expected app or canvas, got 'slide'") != std::string::npos);
    const auto variant = run_cli({"render", demo(), "-o", out, "--variant", "none"});
    CHECK(variant.exit_code == 2);
    CHECK(variant.err.find("--variant: expected both, turntable or reverse, got 'none'") != std::string::npos);
    const auto route = run_cli({"render", demo(), "-o", out, "--select", "North->Front"});
    CHECK(route.exit_code == 2);
    CHECK(route.err.find("--select: no route 'North->Front'; the routes are West->Front") != std::string::npos);
    const auto no_output = run_cli({"render", demo()});
    CHECK(no_output.exit_code == 2);
    CHECK(no_output.err.find("give the image file with -o OUT.png") != std::string::npos);
    CHECK(dir.entries() == 0);
}

TEST_CASE("an unwritable output says so, and an existing file is left as it was") {
    TempDir dir;
    const auto missing_dir = run_cli({"render", demo(), "-o", dir / "no/such/dir.png", "--size", "200x100"});
    CHECK(missing_dir.exit_code == 2);
    CHECK(missing_dir.err.find("haulpath-cli: " + (dir / "no/such/dir.png") + ": cannot write: No such file or directory") !=
          std::string::npos);

    const std::string existing = dir / "keep.png";
    { std::ofstream(existing) << "old"; }
    const auto bad_project = run_cli({"render", fixture("bad_bearing.json"), "-o", existing});
    CHECK(bad_project.exit_code == 2);
    CHECK(read_file(existing) == "old");
    CHECK(dir.entries() == 1);  // no temporary file left behind
}

TEST_CASE("render --help shows its usage") {
    const auto result = run_cli({"render", "--help"});
    CHECK(result.exit_code == 0);
    CHECK(result.out.find("haulpath-cli render PROJECT -o OUT.png") != std::string::npos);
}
