#include "offscreen_renderer.h"

#include <GL/osmesa.h>
#include <imgui.h>
#include <imgui_impl_opengl2.h>

#include <stdexcept>

#include "colours.h"
#include "gl_textures.h"

namespace haulpath::shell {

OffscreenRenderer::OffscreenRenderer(int width_px, int height_px) : context_(width_px, height_px) {
    ImGui::GetIO().DisplaySize = ImVec2(static_cast<float>(width_px), static_cast<float>(height_px));
    if (!ImGui_ImplOpenGL2_Init()) throw std::runtime_error("cannot start ImGui's OpenGL2 renderer");
    // The backend would build the font texture on its first NewFrame; building
    // it now lets callers that drive ImGui themselves render any frame.
    if (!ImGui_ImplOpenGL2_CreateDeviceObjects()) {
        ImGui_ImplOpenGL2_Shutdown();
        throw std::runtime_error("cannot upload ImGui's font texture");
    }
}

OffscreenRenderer::~OffscreenRenderer() { ImGui_ImplOpenGL2_Shutdown(); }

ui::TextureUploader OffscreenRenderer::textures() const { return glTextureUploader(); }

Rgba8Image OffscreenRenderer::render() const {
    glViewport(0, 0, context_.widthPx(), context_.heightPx());
    const float* clear = ui::colours::kClearRgba;
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
    return context_.read();
}

}  // namespace haulpath::shell
