// haulpath-render: the off-screen shell behind `haulpath-cli render`. It links
// the shared UI and libOSMesa; haulpath-cli stays a core-only program (no
// ImGui, no Mesa to load for a solve) and runs this one for images.
//
// haulpath-cli has already checked the command line; it runs
//   haulpath-render PROJECT OUTPUT WIDTH HEIGHT VARIANT VIEW SELECT CENTRE SCALE
// with argv[0] set to its own name, which prefixes every message, so users see
// one program. VARIANT is turntable|reverse|both, VIEW app|canvas, SELECT
// "PAIR->DUMP" or "", CENTRE "X,Y" in metres and SCALE pixels a metre, or
// both "" for the site fitted.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "haulpath/io/atomic_file.h"
#include "haulpath/io/image_size.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/site_grid.h"
#include "offscreen_app.h"

namespace {

namespace shell = haulpath::shell;
namespace ui = haulpath::ui;

constexpr int kExitOk = 0;
constexpr int kExitInternalError = 1;
constexpr int kExitBadInput = 2;

class BadInput : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

std::string trimmed(const std::string& text) {
    const auto first = text.find_first_not_of(' ');
    if (first == std::string::npos) return "";
    return text.substr(first, text.find_last_not_of(' ') - first + 1);
}

std::string routeList(const haulpath::Scene& scene) {
    std::string list;
    for (const auto& pair : scene.pairs) {
        for (const auto& dump : scene.dumps) list += (list.empty() ? "" : ", ") + pair.name + "->" + dump.name;
    }
    return list.empty() ? "none" : list;
}

ui::RouteKey parseSelect(const std::string& text, const haulpath::Scene& scene) {
    const auto arrow = text.find("->");
    const ui::RouteKey key{trimmed(text.substr(0, arrow)),
                           arrow == std::string::npos ? std::string() : trimmed(text.substr(arrow + 2))};
    bool pair_found = false, dump_found = false;
    for (const auto& pair : scene.pairs) pair_found |= pair.name == key.pair;
    for (const auto& dump : scene.dumps) dump_found |= dump.name == key.dump;
    if (arrow == std::string::npos || !pair_found || !dump_found) {
        throw BadInput("--select: no route '" + text + "'; the routes are " + routeList(scene));
    }
    return key;
}

ui::VariantShown parseVariant(const std::string& text) {
    if (text == "turntable") return ui::VariantShown::Turntable;
    if (text == "reverse") return ui::VariantShown::Reverse;
    return ui::VariantShown::Both;
}

int render(char** argv) {
    const std::string project_path = argv[1];
    const std::string output_path = argv[2];
    const int width_px = std::atoi(argv[3]);
    const int height_px = std::atoi(argv[4]);
    const std::string view = argv[6];

    shell::OffscreenApp app(width_px, height_px);
    for (const std::string& warning : app.open(project_path)) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    app.state.ui.variant = parseVariant(argv[5]);
    if (argv[7][0] != '\0') app.state.ui.selected_route = parseSelect(argv[7], app.state.doc.scene());
    const shell::FrameKind kind = view == "canvas" ? shell::FrameKind::Canvas : shell::FrameKind::App;
    if (argv[8][0] != '\0') {
        // The frame that lays the panels out fits the site; the view then
        // moves to the one asked for, and stays (view_moved).
        app.render(kind, 1);
        const std::string centre = argv[8];
        const std::size_t comma = centre.find(',');
        // Given in the site's grid; the view is of the scene's positions.
        const haulpath::Vec2 grid_m{std::strtod(centre.substr(0, comma).c_str(), nullptr),
                                    std::strtod(centre.substr(comma + 1).c_str(), nullptr)};
        app.state.ui.view.setCentre(haulpath::site_from_grid(app.state.doc.scene().site, grid_m));
        app.state.ui.view.setPixelsPerMetre(std::strtod(argv[9], nullptr));
        app.state.ui.view_moved = true;
    }
    const shell::Rgba8Image image = app.render(kind);
    // What core's check finds the loader has said already; this is the rest.
    const ui::SiteImage& site_image = app.state.site_image;
    if (!site_image.error.empty() && !site_image.rejected) {
        std::fprintf(stderr, "warning: site image %s; the image shows none\n",
                     haulpath::image_problem_message(site_image.path, site_image.error).c_str());
    }
    shell::writePngAtomically(output_path, image);
    std::fprintf(stderr, "wrote %s (%dx%d)\n", output_path.c_str(), width_px, height_px);
    return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string program = argc > 0 && argv[0][0] != '\0' ? argv[0] : "haulpath-render";
    if (argc != 10) {
        std::fprintf(stderr, "%s: run me through 'haulpath-cli render' (see 'haulpath-cli help render')\n",
                     program.c_str());
        return kExitBadInput;
    }
    try {
        return render(argv);
    } catch (const haulpath::ProjectError& e) {
        std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
        return kExitBadInput;
    } catch (const haulpath::FileWriteError& e) {
        std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
        return kExitBadInput;
    } catch (const BadInput& e) {
        std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: internal error: %s\n", program.c_str(), e.what());
        return kExitInternalError;
    }
}
