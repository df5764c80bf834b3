#pragma once
// How the UI gets pixels onto the GPU without linking a GL library itself:
// each shell hands in functions backed by the GL it links (libGL in the window,
// libOSMesa off-screen); tests leave them empty and the UI draws placeholders.
#include <cstdint>
#include <functional>

#include <imgui.h>

namespace haulpath::ui {

// A texture is made empty, then filled a band of rows at a time as they are
// decoded, so no whole copy of its pixels need exist outside the GPU.
struct TextureUploader {
    // A texture `width_px` x `height_px`, its pixels to come; 0 on failure.
    std::function<ImTextureID(int width_px, int height_px)> create;
    // Rows [y_px, y_px + rows) of it: RGBA, 8 bits a channel, top to bottom.
    // The band that reaches the last row completes it. False on failure.
    std::function<bool(ImTextureID texture, int y_px, int rows, const std::uint8_t* rgba)> update;
    std::function<void(ImTextureID)> release;
    // A small square texture, `side_px` a side (RGBA, top to bottom), that
    // repeats across whatever it is drawn on and is sampled unsmoothed, one
    // texel a screen pixel: a pattern drawn in one pass. 0 on failure.
    std::function<ImTextureID(int side_px, const std::uint8_t* rgba)> create_pattern;
    int max_size_px = 4096;

    bool available() const { return create && update; }
};

// A texture the UI makes once, the first time the shell can make one, and
// keeps until the shell's GL context goes.
struct MadeTexture {
    ImTextureID id = nullptr;
    bool tried = false;
};

inline void releaseTexture(MadeTexture& texture, const TextureUploader& textures) {
    if (texture.id && textures.release) textures.release(texture.id);
    texture = MadeTexture{};
}

}  // namespace haulpath::ui
