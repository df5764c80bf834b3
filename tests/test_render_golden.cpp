// Golden images of the demo, rendered off-screen through the shared UI: the
// app and canvas views, each variant. Regenerate them deliberately with
// `cmake --build build --target update-goldens` and look at every one.
#include <doctest/doctest.h>

#include "offscreen_app.h"
#include "render_support.h"

namespace {

namespace shell = haulpath::shell;
namespace ui = haulpath::ui;

// Small enough to keep the repository light, large enough to show the layout.
constexpr int kGoldenWidthPx = 800;
constexpr int kGoldenHeightPx = 500;

shell::Rgba8Image renderDemo(shell::FrameKind kind, ui::VariantShown variant) {
    shell::OffscreenApp app(kGoldenWidthPx, kGoldenHeightPx);
    app.open(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json");
    // The status line names the file opened, which lives wherever the checkout does.
    app.state.ui.status.clear();
    app.state.ui.variant = variant;
    return app.render(kind);
}

}  // namespace

TEST_CASE("the app view of the demo, with a turntable, matches its golden") {
    haulpath::test::checkGolden("demo_app_turntable", renderDemo(shell::FrameKind::App, ui::VariantShown::Turntable));
}

TEST_CASE("the app view of the demo, reversing in, matches its golden") {
    haulpath::test::checkGolden("demo_app_reverse", renderDemo(shell::FrameKind::App, ui::VariantShown::Reverse));
}

TEST_CASE("the canvas view of the demo, with a turntable, matches its golden") {
    haulpath::test::checkGolden("demo_canvas_turntable",
                                renderDemo(shell::FrameKind::Canvas, ui::VariantShown::Turntable));
}

TEST_CASE("the canvas view of the demo, reversing in, matches its golden") {
    haulpath::test::checkGolden("demo_canvas_reverse", renderDemo(shell::FrameKind::Canvas, ui::VariantShown::Reverse));
}

TEST_CASE("the same scene renders to the same pixels every time") {
    const auto first = renderDemo(shell::FrameKind::App, ui::VariantShown::Both);
    const auto second = renderDemo(shell::FrameKind::App, ui::VariantShown::Both);
    CHECK(first.rgba == second.rgba);
    CHECK(shell::encodePng(first) == shell::encodePng(second));
}
