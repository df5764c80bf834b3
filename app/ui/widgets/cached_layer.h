#pragma once
// A part of a window's drawing that is drawn once into a texture and then, frame
// after frame, drawn from it until what it shows changes: on a site of a
// thousand routes, the routes an edit has not moved, whose triangles would
// otherwise be most of what the software renderer draws on every frame of a
// drag. The UI fills the layer's list and says where it goes in a window's
// list with the shell's callback; the shell draws the list and keeps the
// pixels. Tests and shells without one leave the callback empty, and the UI
// then draws everything into the window's list itself.
#include <memory>

#include <imgui.h>

namespace haulpath::ui {

struct CachedLayer {
    // What the layer shows, filled by the UI when `redraw` is set.
    std::unique_ptr<ImDrawList> list;
    // Set by the UI with a list freshly filled; the shell draws it, keeps its
    // pixels and clears `redraw` and sets `painted`. A list filled on a frame
    // the shell never drew is filled again.
    bool redraw = false;
    bool painted = false;
    ImVec2 min, max;  // the screen rectangle the layer covers

    // The shell's: the texture holding the pixels, and its size.
    unsigned texture = 0;
    int texture_w_px = 0, texture_h_px = 0;
};

// The shell's way of drawing a layer: a draw-list callback to add, with the
// layer as its data, where the layer goes in a window's list. The layer must
// be drawn first within its rectangle, over the shell's clear colour alone,
// and covers it whole: what it holds is drawn over that colour.
struct LayerPainter {
    ImDrawCallback callback = nullptr;
    // Frees the layer's texture, with the shell's GL context current.
    void (*release)(CachedLayer& layer) = nullptr;
    bool available() const { return callback != nullptr; }
};

}  // namespace haulpath::ui
