// Keys tapped faster than a frame: a shell's events through KeyTaps, then the
// frames the UI draws, as the GLFW shell does.
#include <doctest/doctest.h>

#include <vector>

#include "widgets/key_taps.h"
#include "ui_harness.h"

namespace {

using namespace haulpath;
using haulpath::test::screenOf;
using haulpath::test::SmallSite;
using haulpath::test::UiHarness;
namespace keys = haulpath::ui::keys;

// The shell's side: a key event through KeyTaps into ImGui's key state, as
// the GLFW backend's callback sets it (modifiers from the keys held).
void apply(const ui::KeyTaps::Event& e) {
    ImGuiIO& io = ImGui::GetIO();
    io.KeysDown[e.key] = e.down;
    io.KeyCtrl = io.KeysDown[keys::kLeftControl] || io.KeysDown[keys::kRightControl];
    io.KeyShift = io.KeysDown[keys::kLeftShift] || io.KeysDown[keys::kRightShift];
}

void keyEvent(ui::KeyTaps& taps, int key, bool down) {
    const ui::KeyTaps::Event e{key, 0, 0, down};
    if (taps.pass(e)) apply(e);
}

// A frame, then what waited handed on, as the shell's loop does; again until
// nothing waits.
void framesUntilDone(UiHarness& h, ui::KeyTaps& taps) {
    for (int i = 0; i < 20; ++i) {
        h.frame();
        for (const ui::KeyTaps::Event& e : taps.takeDue()) apply(e);
        if (!taps.waiting()) break;
    }
    h.frame();
    h.frame();
}

// A site with a dump moved three times, three undo steps.
struct ThreeMoves {
    SmallSite site;
    UiHarness h{site.path};
    std::vector<Pose> poses;
    ThreeMoves() {
        poses.push_back(dump());
        for (int i = 0; i < 3; ++i) {
            const ImVec2 from = screenOf(h, dump());
            h.drag(from, ImVec2(from.x + 40.0f, from.y));
            poses.push_back(dump());
        }
    }
    Pose dump() const { return h.state.doc.scene().dumps.at(0).pose; }
};

}  // namespace

TEST_CASE("KeyTaps hands on one key press a frame, with the modifiers held for it, and the rest in order after") {
    ui::KeyTaps taps;
    using E = ui::KeyTaps::Event;
    CHECK(taps.pass(E{keys::kLeftControl, 0, 0, true}));
    CHECK(taps.pass(E{'Z', 1, 2, true}));
    CHECK_FALSE(taps.pass(E{'Z', 1, 2, false}));              // this frame must see Z down
    CHECK_FALSE(taps.pass(E{keys::kLeftControl, 0, 0, false}));  // and Ctrl with it
    CHECK(taps.waiting());
    auto due = taps.takeDue();
    REQUIRE(due.size() == 2);
    CHECK(due[0].key == 'Z');
    CHECK_FALSE(due[0].down);
    CHECK(due[0].scancode == 1);
    CHECK(due[0].mods == 2);
    CHECK(due[1].key == keys::kLeftControl);
    CHECK_FALSE(taps.waiting());
    CHECK(taps.takeDue().empty());
    // A key down over a frame: its release goes straight on.
    CHECK(taps.pass(E{keys::kLeftShift, 0, 0, true}));
    CHECK(taps.takeDue().empty());
    CHECK(taps.pass(E{keys::kLeftShift, 0, 0, false}));
    // Tapped twice within a frame: each press has a frame of its own.
    CHECK(taps.pass(E{'Y', 0, 0, true}));
    CHECK_FALSE(taps.pass(E{'Y', 0, 0, false}));
    CHECK_FALSE(taps.pass(E{'Y', 0, 0, true}));
    CHECK_FALSE(taps.pass(E{'Y', 0, 0, false}));
    due = taps.takeDue();
    REQUIRE(due.size() == 2);  // the release, then the second press
    CHECK_FALSE(due[0].down);
    CHECK(due[1].down);
    due = taps.takeDue();
    REQUIRE(due.size() == 1);
    CHECK_FALSE(due[0].down);
    CHECK_FALSE(taps.waiting());
}

TEST_CASE("a Ctrl+Z tapped between two frames undoes; without KeyTaps it would be lost") {
    ThreeMoves t;
    UiHarness& h = t.h;
    // All four events between two frames, as a fast typist's Ctrl+Z comes.
    ui::KeyTaps taps;
    keyEvent(taps, keys::kLeftControl, true);
    keyEvent(taps, keys::kZ, true);
    keyEvent(taps, keys::kZ, false);
    keyEvent(taps, keys::kLeftControl, false);
    framesUntilDone(h, taps);
    CHECK(t.dump() == t.poses[2]);
    CHECK_FALSE(ImGui::GetIO().KeysDown[keys::kZ]);
    CHECK_FALSE(ImGui::GetIO().KeyCtrl);

    // The same taps straight into ImGui's key state: no frame sees them.
    ImGuiIO& io = ImGui::GetIO();
    io.KeysDown[keys::kLeftControl] = io.KeyCtrl = true;
    io.KeysDown[keys::kZ] = true;
    io.KeysDown[keys::kZ] = false;
    io.KeysDown[keys::kLeftControl] = io.KeyCtrl = false;
    h.frame();
    CHECK(t.dump() == t.poses[2]);
}

TEST_CASE("Ctrl held over idle frames, then Z and Ctrl let go within one frame: one undo") {
    ThreeMoves t;
    ui::KeyTaps taps;
    keyEvent(taps, keys::kRightControl, true);
    framesUntilDone(t.h, taps);  // the window idles with Ctrl down
    keyEvent(taps, keys::kZ, true);
    keyEvent(taps, keys::kZ, false);
    keyEvent(taps, keys::kRightControl, false);
    framesUntilDone(t.h, taps);
    CHECK(t.dump() == t.poses[2]);
    CHECK_FALSE(ImGui::GetIO().KeyCtrl);
}

TEST_CASE("Ctrl+Z twice within one frame undoes twice; a Z before Ctrl is not a chord") {
    ThreeMoves t;
    ui::KeyTaps taps;
    keyEvent(taps, keys::kLeftControl, true);
    for (int i = 0; i < 2; ++i) {
        keyEvent(taps, keys::kZ, true);
        keyEvent(taps, keys::kZ, false);
    }
    keyEvent(taps, keys::kLeftControl, false);
    framesUntilDone(t.h, taps);
    CHECK(t.dump() == t.poses[1]);

    // Z tapped, then Ctrl pressed and let go, all between two frames.
    keyEvent(taps, keys::kZ, true);
    keyEvent(taps, keys::kZ, false);
    keyEvent(taps, keys::kLeftControl, true);
    keyEvent(taps, keys::kLeftControl, false);
    framesUntilDone(t.h, taps);
    CHECK(t.dump() == t.poses[1]);
}
