// The planner's via-points on the canvas, as a user meets them: a hollow knob
// on the planned path that, dragged, becomes a user waypoint of that route,
// in one undo step with the drag.
#include <doctest/doctest.h>

#include "haulpath/io/project_file.h"
#include "temp_dir.h"
#include "ui_harness.h"

namespace {

using namespace haulpath;
using haulpath::test::screenOf;
using haulpath::test::UiHarness;

// The demo with a block across the West routes' way in.
std::string writeBlockedDemo(const test::TempDir& dir) {
    Scene scene = load_project(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json").scene;
    scene.site.image.clear();
    scene.barriers.push_back({"Blocker", BarrierKind::Other, {{-80, -70}, {-55, -70}, {-55, -30}, {-80, -30}}});
    const std::string path = dir / "blocked.json";
    save_project(scene, path);
    return path;
}

}  // namespace

TEST_CASE("dragging a planner's via-point makes it a user waypoint, and one undo takes it back") {
    test::TempDir dir;
    UiHarness h(writeBlockedDemo(dir));
    h.state.ui.variant = ui::VariantShown::Turntable;
    h.frame();
    const Solution& solution = h.state.doc.solution();
    // West -> Front's turntable path bends round the block at a via-point.
    std::size_t route = solution.routes.size();
    for (std::size_t r = 0; r < solution.routes.size(); ++r)
        if (solution.routes[r].pair == "West" && solution.routes[r].dump == "Front") route = r;
    REQUIRE(route < solution.routes.size());
    const VariantPlanning planning = solution.routes[route].turntable.planning;
    REQUIRE(planning.status == PlanStatus::Planned);
    const PlannedVia* inbound = nullptr;
    for (const PlannedVia& via : planning.via)
        if (via.section == SectionKind::Inbound && !inbound) inbound = &via;
    REQUIRE(inbound != nullptr);
    const PlannedVia via = *inbound;
    const Scene before = h.state.doc.scene();
    const std::size_t waypoints_before = [&] {
        const RouteSettings* s = before.route_settings("West", "Front");
        return s ? s->waypoints.inbound_turntable.size() : std::size_t{0};
    }();

    const ImVec2 from = screenOf(h, via.pose);
    h.drag(from, ImVec2(from.x + 24.0f, from.y + 30.0f), 10);
    const RouteSettings* after = h.state.doc.scene().route_settings("West", "Front");
    REQUIRE(after != nullptr);
    REQUIRE(after->waypoints.inbound_turntable.size() == waypoints_before + 1);
    const Pose added = after->waypoints.inbound_turntable[static_cast<std::size_t>(via.before_waypoint)];
    const double px_per_m = h.state.ui.view.pixelsPerMetre();
    CHECK(added.x_m - via.pose.x_m == doctest::Approx(24.0 / px_per_m).epsilon(1e-6));
    CHECK(added.y_m - via.pose.y_m == doctest::Approx(-30.0 / px_per_m).epsilon(1e-6));
    CHECK(added.heading_rad == via.pose.heading_rad);
    CHECK(h.state.ui.selection.kind == ui::ItemKind::Waypoint);
    CHECK(h.state.ui.selection.list == WaypointList::InboundTurntable);
    // The route now passes the user's waypoint.
    bool passes = false;
    for (const Pose& p : h.state.doc.solution().routes[route].turntable.sections[0].path.sample(0.05))
        passes |= norm(p.position() - added.position()) < 0.05;
    CHECK(passes);

    h.state.doc.undo();
    h.frame();
    CHECK(h.state.doc.scene() == before);
}
