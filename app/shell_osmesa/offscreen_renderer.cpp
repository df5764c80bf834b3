#include "offscreen_renderer.h"

#include <GL/osmesa.h>
#include <imgui.h>

#include "widgets/colours.h"
#include "gl_textures.h"

namespace haulpath::shell {

OffscreenRenderer::OffscreenRenderer(int width_px, int height_px) : context_(width_px, height_px) {
    ImGui::GetIO().DisplaySize = ImVec2(static_cast<float>(width_px), static_cast<float>(height_px));
}

OffscreenRenderer::~OffscreenRenderer() = default;

ui::TextureUploader OffscreenRenderer::textures() const { return glTextureUploader(); }

Rgba8Image OffscreenRenderer::render() const {
    glViewport(0, 0, context_.widthPx(), context_.heightPx());
    const float* clear = ui::colours::kClearRgba;
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    gl_.render(ImGui::GetDrawData());
    return context_.read();
}

}  // namespace haulpath::shell
