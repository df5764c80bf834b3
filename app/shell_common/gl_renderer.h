#pragma once
// ImGui's draw data drawn with fixed-function OpenGL (1.1 vertex arrays), which
// both libGL and libOSMesa provide: each shell compiles gl_renderer.cpp against
// the GL it links. Unlike the OpenGL2 backend of Debian's ImGui 1.86 it honours
// ImDrawCmd::VtxOffset, so ImGui may split a draw list past 65,536 vertices
// while its indices stay 16-bit.
#include "widgets/cached_layer.h"

struct ImDrawData;

namespace haulpath::shell {

class GlRenderer {
public:
    // Needs a current ImGui context and a current GL context: declares the
    // renderer to ImGui and uploads the font atlas.
    GlRenderer();
    // Frees the font texture; both contexts must still be current.
    ~GlRenderer();
    GlRenderer(const GlRenderer&) = delete;
    GlRenderer& operator=(const GlRenderer&) = delete;

    // Draws `data` (ImGui::GetDrawData() after ImGui::Render) into the current
    // framebuffer, which the caller has sized and cleared.
    void render(const ImDrawData* data) const;

private:
    unsigned font_texture_ = 0;
};

// Draws cached layers (widgets/cached_layer.h) with the GL current when
// GlRenderer::render meets them.
ui::LayerPainter glLayerPainter();
// Frees a layer's texture; its GL context must be current.
void releaseLayer(ui::CachedLayer& layer);

// The name GlRenderer gives ImGui as io.BackendRendererName.
constexpr const char* kGlRendererName = "haulpath_gl_fixed_function";

}  // namespace haulpath::shell
