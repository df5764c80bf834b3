#pragma once
// Renders the current ImGui context's frames off-screen: an OSMesa context and
// our fixed-function GL renderer, the same one the window shell runs on libGL.
#include "gl_renderer.h"
#include "image.h"
#include "osmesa_context.h"
#include "widgets/texture.h"

namespace haulpath::shell {

class OffscreenRenderer {
public:
    // Needs a current ImGui context; sets its display size to the frame's.
    OffscreenRenderer(int width_px, int height_px);
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer&) = delete;
    OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

    // Site images go to this context's GL.
    ui::TextureUploader textures() const;

    // Draws ImGui::GetDrawData() (call after ImGui::Render) and reads it back.
    Rgba8Image render() const;

private:
    OsMesaContext context_;
    GlRenderer gl_;  // after the context, which it needs until it is gone
};

}  // namespace haulpath::shell
