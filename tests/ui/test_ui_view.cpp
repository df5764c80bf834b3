// The view transform: the one place pixels become metres.
#include <doctest/doctest.h>

#include "canvas/view.h"

using haulpath::Vec2;
using haulpath::ui::View;

TEST_CASE("world and screen round-trip, with y flipped") {
    View view;
    view.setViewport(ImVec2(100.0f, 50.0f), ImVec2(800.0f, 600.0f));
    view.setCentre({10.0, 20.0});
    view.setPixelsPerMetre(2.0);
    const ImVec2 centre = view.worldToScreen({10.0, 20.0});
    CHECK(centre.x == doctest::Approx(500.0));
    CHECK(centre.y == doctest::Approx(350.0));
    const ImVec2 north = view.worldToScreen({10.0, 30.0});
    CHECK(north.y == doctest::Approx(330.0));  // north is up
    const Vec2 back = view.screenToWorld(ImVec2(123.0f, 456.0f));
    const ImVec2 again = view.worldToScreen(back);
    CHECK(again.x == doctest::Approx(123.0));
    CHECK(again.y == doctest::Approx(456.0));
}

TEST_CASE("zooming keeps the point under the cursor; panning moves by pixels") {
    View view;
    view.setViewport(ImVec2(0.0f, 0.0f), ImVec2(1000.0f, 800.0f));
    view.setPixelsPerMetre(1.5);
    const ImVec2 cursor(700.0f, 200.0f);
    const Vec2 under = view.screenToWorld(cursor);
    view.zoomAt(cursor, 1.15 * 1.15);
    const Vec2 still = view.screenToWorld(cursor);
    CHECK(still.x_m == doctest::Approx(under.x_m));
    CHECK(still.y_m == doctest::Approx(under.y_m));
    const Vec2 before = view.centre();
    view.panByPixels(ImVec2(30.0f, -15.0f));
    CHECK(view.centre().x_m == doctest::Approx(before.x_m - 30.0 / view.pixelsPerMetre()));
    CHECK(view.centre().y_m == doctest::Approx(before.y_m - 15.0 / view.pixelsPerMetre()));
}

TEST_CASE("fit frames a box with the margin on its tighter side") {
    View view;
    view.setViewport(ImVec2(0.0f, 0.0f), ImVec2(1000.0f, 500.0f));
    view.fit({-100.0, -50.0}, {300.0, 50.0}, 50.0);
    CHECK(view.pixelsPerMetre() == doctest::Approx(900.0 / 400.0));
    CHECK(view.centre().x_m == doctest::Approx(100.0));
    CHECK(view.centre().y_m == doctest::Approx(0.0));
}
