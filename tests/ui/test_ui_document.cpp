// The document: every edit through it, one history step per gesture holding
// the parts it changed, undo and redo that restore them exactly, the saved
// state remembered, and a solution kept current by re-solving what changed.
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "document/document.h"
#include "haulpath/scene/scene_edits.h"
#include "haulpath/scene/solve.h"

using haulpath::Pose;
using haulpath::Scene;
using haulpath::ui::Document;
namespace ui = haulpath::ui;

namespace {

Scene twoByTwo() {
    Scene scene;
    for (int i = 0; i < 2; ++i) {
        scene.pairs.push_back({"P" + std::to_string(i), {-200.0 + 50 * i, -150.0, 1.0}, {-180.0 + 50 * i, -170.0, 4.0}});
        scene.dumps.push_back({"D" + std::to_string(i), {40.0 * i, 0.0, haulpath::heading_from_bearing_rad(180.0)}});
    }
    return scene;
}

void moveDump(Document& doc, int index, double dx_m) {
    doc.edit(ui::kDumpsPart, [&](Scene& s) { s.dumps[index].pose.x_m += dx_m; });
}

}  // namespace

TEST_CASE("an edit with nothing held is one step; undo and redo restore it exactly") {
    Document doc;
    doc.reset(twoByTwo());
    const Scene before = doc.scene();
    CHECK_FALSE(doc.dirty());
    moveDump(doc, 0, 5.0);
    doc.endFrame(0);
    CHECK(doc.undoCount() == 1);
    CHECK(doc.dirty());
    const Scene after = doc.scene();
    doc.undo();
    CHECK(doc.scene() == before);
    CHECK_FALSE(doc.dirty());
    doc.redo();
    CHECK(doc.scene() == after);
    CHECK(doc.dirty());
}

TEST_CASE("a drag, many edits while one item is held, is one step") {
    Document doc;
    doc.reset(twoByTwo());
    const Scene before = doc.scene();
    for (int frame = 0; frame < 30; ++frame) {
        moveDump(doc, 1, 1.0);
        doc.endFrame(42);  // the knob stays active
    }
    CHECK(doc.undoCount() == 1);  // the open gesture
    doc.endFrame(0);              // released
    CHECK(doc.undoCount() == 1);
    CHECK(doc.scene().dumps[1].pose.x_m == doctest::Approx(before.dumps[1].pose.x_m + 30.0));
    doc.undo();
    CHECK(doc.scene() == before);
}

TEST_CASE("frames held on an item without an edit make no step, nor does an edit that changes nothing") {
    Document doc;
    doc.reset(twoByTwo());
    doc.endFrame(7);
    doc.endFrame(0);
    doc.edit(ui::kTruckPart, [](Scene& s) { s.truck.turning_radius_m = s.truck.turning_radius_m; });
    doc.endFrame(0);
    CHECK(doc.undoCount() == 0);
    CHECK_FALSE(doc.dirty());
}

TEST_CASE("undo restores the parts a step changed and leaves later changes to other parts alone") {
    Document doc;
    doc.reset(twoByTwo());
    moveDump(doc, 0, 10.0);
    doc.endFrame(0);
    doc.edit(ui::kPairsPart, [](Scene& s) { s.pairs[1].entry.y_m = 77.0; });
    doc.endFrame(0);
    doc.edit(ui::kTruckPart, [](Scene& s) { s.truck.max_reverse_speed_kmh = 4.0; });
    doc.endFrame(0);
    doc.undo();
    CHECK(doc.scene().truck.max_reverse_speed_kmh == 2.5);
    CHECK(doc.scene().pairs[1].entry.y_m == 77.0);
    doc.undo();
    CHECK(doc.scene().pairs[1].entry.y_m == -150.0);
    CHECK(doc.scene().dumps[0].pose.x_m == 10.0);
    // A new edit after undo drops the redo branch.
    moveDump(doc, 1, 1.0);
    doc.endFrame(0);
    CHECK_FALSE(doc.canRedo());
}

TEST_CASE("saving marks a state clean; undoing to it and redoing from it is tracked") {
    Document doc;
    doc.reset(twoByTwo());
    moveDump(doc, 0, 1.0);
    doc.endFrame(0);
    doc.markSaved();
    CHECK_FALSE(doc.dirty());
    moveDump(doc, 0, 1.0);
    doc.endFrame(0);
    CHECK(doc.dirty());
    doc.undo();
    CHECK_FALSE(doc.dirty());
    doc.undo();
    CHECK(doc.dirty());
    doc.redo();
    CHECK_FALSE(doc.dirty());
    doc.markUnsaved();
    CHECK(doc.dirty());
}

TEST_CASE("the solution follows every edit, undo and redo, re-solving only what changed") {
    Document doc;
    doc.reset(twoByTwo());
    CHECK(doc.solution().routes.size() == 4);
    const std::size_t first = doc.routesSolved();
    CHECK(first == 4);
    moveDump(doc, 1, 12.0);
    const double moved_time_s = doc.solution().routes[1].turntable.time_s;
    CHECK(moved_time_s == haulpath::solve(doc.scene()).routes[1].turntable.time_s);
    CHECK(doc.routesSolved() == first + 2);  // the dump's two routes
    doc.solution();
    CHECK(doc.routesSolved() == first + 2);  // read again: nothing solved
    doc.endFrame(0);
    doc.undo();
    CHECK(doc.solution().routes[1].turntable.time_s == haulpath::solve(doc.scene()).routes[1].turntable.time_s);
    CHECK(doc.solution().routes[1].turntable.time_s != moved_time_s);
}

TEST_CASE("a rewrite changes the scene and every state in the history, and makes no step") {
    Document doc;
    doc.reset(twoByTwo());
    doc.edit(ui::kSitePart, [](Scene& s) { s.site.image = "old/site.png"; });
    doc.endFrame(0);
    moveDump(doc, 0, 3.0);
    doc.endFrame(0);
    const std::size_t steps = doc.undoCount();
    doc.rewrite(ui::kSitePart, [](Scene& s) {
        if (s.site.image == "old/site.png") s.site.image = "site.png";
    });
    CHECK(doc.undoCount() == steps);
    CHECK(doc.scene().site.image == "site.png");
    doc.undo();
    CHECK(doc.scene().site.image == "site.png");
    doc.undo();
    CHECK(doc.scene().site.image.empty());
    doc.redo();
    CHECK(doc.scene().site.image == "site.png");
}

TEST_CASE("random edits through the document: undo all returns the start, redo all the end") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Document doc;
    doc.reset(twoByTwo());
    const Scene start = doc.scene();
    int steps = 0;
    for (int i = 0; i < 300; ++i) {
        const int kind = static_cast<int>(unit(rng) * 7.0);
        switch (kind) {
            case 0: moveDump(doc, static_cast<int>(unit(rng) * 2), unit(rng) * 10.0 - 5.0); break;
            case 1: doc.edit(ui::kPairsPart | ui::kRoutesPart, [&](Scene& s) {
                        if (s.pairs.size() > 1) haulpath::delete_pair(s, 0);
                    }); break;
            case 2: doc.edit(ui::kPairsPart, [&](Scene& s) { haulpath::add_pair(s, {unit(rng) * 100.0, 0.0}); }); break;
            case 3: doc.edit(ui::kRoutesPart, [&](Scene& s) {
                        haulpath::insert_waypoint(s, s.pairs[0].name, "D0", haulpath::WaypointList::Outbound, 0,
                                                  Pose{unit(rng) * 50.0, -80.0, 1.0});
                    }); break;
            case 4: doc.edit(ui::kTruckPart, [&](Scene& s) { s.truck.turning_radius_m = 15.0 + unit(rng) * 20.0; }); break;
            case 5: doc.edit(ui::kSolverPart, [&](Scene& s) { s.solver.min_reverse_straight_m = unit(rng) * 30.0; }); break;
            default: doc.edit(ui::kDumpsPart | ui::kRoutesPart, [&](Scene& s) {
                         haulpath::rename_dump(s, 1, "D1-" + std::to_string(i));
                     }); break;
        }
        // Half the steps are drags of a few frames.
        const unsigned item = unit(rng) < 0.5 ? 9u : 0u;
        doc.endFrame(item);
        doc.endFrame(0);
        ++steps;
        CHECK(doc.solution().routes.size() == doc.scene().pairs.size() * doc.scene().dumps.size());
    }
    const Scene end = doc.scene();
    while (doc.canUndo()) doc.undo();
    CHECK(doc.scene() == start);
    while (doc.canRedo()) doc.redo();
    CHECK(doc.scene() == end);
    CHECK(steps > 0);
}
