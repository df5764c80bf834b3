// Keys tapped faster than a frame: a shell's events through KeyTaps, then the
// frames the UI draws, as the GLFW shell does.
#include <doctest/doctest.h>

#include "widgets/key_taps.h"
#include "ui_harness.h"

namespace {

using namespace haulpath;
using haulpath::test::screenOf;
using haulpath::test::SmallSite;
using haulpath::test::UiHarness;
namespace keys = haulpath::ui::keys;

// The shell's side: a key event through KeyTaps into ImGui's key state, as
// the GLFW backend's callback sets it.
void keyEvent(ui::KeyTaps& taps, int key, bool down) {
    if (!taps.pass({key, 0, 0}, down)) return;
    ImGuiIO& io = ImGui::GetIO();
    io.KeysDown[key] = down;
    io.KeyCtrl = io.KeysDown[keys::kLeftControl];
    io.KeyShift = io.KeysDown[keys::kLeftShift];
}

void frameThenRelease(UiHarness& h, ui::KeyTaps& taps) {
    h.frame();
    for (const ui::KeyTaps::Event& e : taps.takeHeld()) keyEvent(taps, e.key, false);
}

}  // namespace

TEST_CASE("KeyTaps holds back the release of a key that went down since the last frame, once") {
    ui::KeyTaps taps;
    CHECK(taps.pass({'Z', 1, 2}, true));
    CHECK_FALSE(taps.pass({'Z', 1, 2}, false));
    CHECK(taps.pass({keys::kLeftShift, 0, 0}, true));
    const auto held = taps.takeHeld();
    REQUIRE(held.size() == 1);
    CHECK(held[0].key == 'Z');
    CHECK(held[0].scancode == 1);
    CHECK(held[0].mods == 2);
    CHECK(taps.takeHeld().empty());
    // Down over a frame: its release goes straight through.
    CHECK(taps.pass({keys::kLeftShift, 0, 0}, false));
    // Tapped twice within a frame: one press, one held release.
    CHECK(taps.pass({'Y', 0, 0}, true));
    CHECK_FALSE(taps.pass({'Y', 0, 0}, false));
    CHECK_FALSE(taps.pass({'Y', 0, 0}, true));
    CHECK_FALSE(taps.pass({'Y', 0, 0}, false));
    CHECK(taps.takeHeld().size() == 1);
}

TEST_CASE("a Ctrl+Z tapped between two frames undoes; without KeyTaps it would be lost") {
    SmallSite site;
    UiHarness h(site.path);
    const auto dump = [&] { return h.state.doc.scene().dumps.at(0).pose; };
    const Pose start = dump();
    const ImVec2 from = screenOf(h, start);
    h.drag(from, ImVec2(from.x + 40.0f, from.y));
    REQUIRE(dump() != start);

    // All four events between two frames, as a fast typist's Ctrl+Z comes.
    ui::KeyTaps taps;
    keyEvent(taps, keys::kLeftControl, true);
    keyEvent(taps, keys::kZ, true);
    keyEvent(taps, keys::kZ, false);
    keyEvent(taps, keys::kLeftControl, false);
    frameThenRelease(h, taps);
    h.frame();
    CHECK(dump() == start);
    CHECK_FALSE(ImGui::GetIO().KeysDown[keys::kZ]);
    CHECK_FALSE(ImGui::GetIO().KeyCtrl);

    // The same taps straight into ImGui's key state: no frame sees them.
    ImGuiIO& io = ImGui::GetIO();
    h.state.doc.redo();
    const Pose redone = dump();
    io.KeysDown[keys::kLeftControl] = io.KeyCtrl = true;
    io.KeysDown[keys::kZ] = true;
    io.KeysDown[keys::kZ] = false;
    io.KeysDown[keys::kLeftControl] = io.KeyCtrl = false;
    h.frame();
    CHECK(dump() == redone);
}
