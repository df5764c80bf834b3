#pragma once
// How the UI gets pixels onto the GPU without linking a GL library itself:
// each shell hands in functions backed by the GL it links (libGL in the window,
// libOSMesa off-screen); tests leave them empty and the UI draws placeholders.
#include <cstdint>
#include <functional>

#include <imgui.h>

namespace haulpath::ui {

struct TextureUploader {
    // RGBA, 8 bits a channel, rows top to bottom; returns 0 on failure.
    std::function<ImTextureID(const std::uint8_t* rgba, int width_px, int height_px)> upload;
    std::function<void(ImTextureID)> release;
    int max_size_px = 4096;

    bool available() const { return static_cast<bool>(upload); }
};

}  // namespace haulpath::ui
