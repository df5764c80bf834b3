// haulpath-cli render: the app drawn off-screen by haulpath-render, run as a child.
#include "cli/commands.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "haulpath/io/project_file.h"
#include "haulpath/scene/limits.h"

namespace haulpath::cli {

namespace {

struct FrameSize {
    int width_px = 1600;
    int height_px = 1000;
};

// Sides the off-screen shell accepts (app/shell_osmesa/osmesa_context.h).
constexpr int kMinSidePx = 64;
constexpr int kMaxSidePx = 8192;

FrameSize parse_size(const std::string& text) {
    const std::string expected = "--size: expected WIDTHxHEIGHT in pixels, each " + std::to_string(kMinSidePx) +
                                 " to " + std::to_string(kMaxSidePx) + ", got '" + text + "'";
    const std::size_t x = text.find('x');
    const auto side = [&](const std::string& digits) {
        if (digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos)
            throw UsageError(expected);
        const int value = std::stoi(digits);
        if (value < kMinSidePx || value > kMaxSidePx) throw UsageError(expected);
        return value;
    };
    if (x == std::string::npos) throw UsageError(expected);
    return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

std::string parse_choice(const ParsedArgs& parsed, const std::string& option, const std::vector<std::string>& choices) {
    const std::string value = parsed.option_or(option, choices.front());
    for (const std::string& choice : choices)
        if (value == choice) return value;
    std::string list;
    for (std::size_t i = 0; i < choices.size(); ++i)
        list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
    throw UsageError(option + ": expected " + list + ", got '" + value + "'");
}

// --centre X,Y in metres in the site's grid, within the grid positions a
// project may hold; checked here, passed on as given.
std::string parse_centre(const std::string& text) {
    const std::string expected =
        "--centre: expected X,Y in metres, each " + haulpath::limits::kGridCoordinateM.text() + ", got '" + text + "'";
    const std::size_t comma = text.find(',');
    double x = 0.0, y = 0.0;
    if (comma == std::string::npos || !parse_number(text.substr(0, comma), x) ||
        !parse_number(text.substr(comma + 1), y) || !haulpath::limits::kGridCoordinateM.contains(x) ||
        !haulpath::limits::kGridCoordinateM.contains(y))
        throw UsageError(expected);
    return text;
}

// --scale in pixels per metre, as far as the app zooms either way
// (app/ui/canvas/view.h, kMinPixelsPerMetre and kMaxPixelsPerMetre).
std::string parse_scale(const std::string& text) {
    double value = 0.0;
    if (!parse_number(text, value) || value < 0.01 || value > 200.0)
        throw UsageError("--scale: expected pixels per metre, from 0.01 to 200, got '" + text + "'");
    return text;
}

// haulpath-render, built beside this program from app/shell_osmesa/.
std::string renderer_path() {
    char self[4096];
    const ssize_t length = readlink("/proc/self/exe", self, sizeof self - 1);
    if (length <= 0) throw std::runtime_error("cannot find this program's own path");
    std::string dir(self, static_cast<std::size_t>(length));
    return dir.substr(0, dir.rfind('/') + 1) + "haulpath-render";
}

}  // namespace

int run_render(const Args& args, Streams io) {
    const ParsedArgs parsed = parse_args(
        args, {{"-o", true}, {"--output", true}, {"--size", true}, {"--variant", true}, {"--view", true}, {"--select", true},
               {"--centre", true}, {"--scale", true}});
    if (print_command_help(parsed, "render", io)) return kExitOk;
    const std::string& file = single_positional(parsed, "render", "PROJECT");
    const std::string output = parsed.option_or("-o", parsed.option_or("--output", ""));
    if (output.empty()) throw UsageError("render: give the image file with -o OUT.png");
    const FrameSize size = parse_size(parsed.option_or("--size", "1600x1000"));
    const std::string variant = parse_choice(parsed, "--variant", {"both", "turntable", "reverse"});
    const std::string view = parse_choice(parsed, "--view", {"app", "canvas"});
    const std::string select = parsed.option_or("--select", "");
    // The view as the user had it: both, or neither (the site fitted).
    const std::string centre = parsed.option_or("--centre", "");
    const std::string scale = parsed.option_or("--scale", "");
    if (centre.empty() != scale.empty()) throw UsageError("render: give --centre and --scale together, or neither");
    if (!centre.empty()) {
        parse_centre(centre);
        parse_scale(scale);
    }
    check_not_project(output, file);

    const std::string renderer = renderer_path();
    if (access(renderer.c_str(), X_OK) != 0)
        throw std::runtime_error(renderer + " is missing: build haulpath with the app (HAULPATH_BUILD_APP=ON)");
    const std::string width = std::to_string(size.width_px), height = std::to_string(size.height_px);
    // argv[0] is our name, so the renderer's messages read as ours.
    const char* argv[] = {kProgram,       file.c_str(), output.c_str(), width.c_str(), height.c_str(), variant.c_str(),
                          view.c_str(),   select.c_str(), centre.c_str(), scale.c_str(), nullptr};
    io.out.flush();
    io.err.flush();
    // A child, not an exec: if the renderer dies (a bug, or the system's GL),
    // this program still ends with an exit status docs/command-line.md lists.
    const pid_t child = fork();
    if (child < 0) throw std::runtime_error(std::string("cannot start the renderer: ") + std::strerror(errno));
    if (child == 0) {
        execv(renderer.c_str(), const_cast<char* const*>(argv));
        std::fprintf(stderr, "%s: cannot run %s: %s\n", kProgram, renderer.c_str(), std::strerror(errno));
        _exit(kExitInternalError);
    }
    int status = 0;
    while (waitpid(child, &status, 0) < 0) {
        if (errno != EINTR) throw std::runtime_error(std::string("cannot wait for the renderer: ") + std::strerror(errno));
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    throw std::runtime_error("the renderer stopped on signal " + std::to_string(WTERMSIG(status)) + " (" +
                             strsignal(WTERMSIG(status)) + ")");
}

}  // namespace haulpath::cli
