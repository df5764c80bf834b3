#include "gl_renderer.h"

#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace haulpath::shell {

namespace {

GLuint glTextureOf(ImTextureID id) { return static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(id)); }

constexpr GLenum kIndexType = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;

// Everything ImGui's triangles need: straight alpha blending, no depth or
// culling, textures modulated by the vertex colour, a pixel-space projection.
void setUpState(const ImDrawData* data, int framebuffer_width_px, int framebuffer_height_px) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_TEXTURE_2D);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glShadeModel(GL_SMOOTH);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);

    glViewport(0, 0, framebuffer_width_px, framebuffer_height_px);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double left = data->DisplayPos.x, right = data->DisplayPos.x + data->DisplaySize.x;
    const double top = data->DisplayPos.y, bottom = data->DisplayPos.y + data->DisplaySize.y;
    glOrtho(left, right, bottom, top, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

}  // namespace

GlRenderer::GlRenderer() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.BackendRendererName != nullptr) {
        throw std::logic_error(std::string("ImGui already has a renderer: ") + io.BackendRendererName);
    }
    unsigned char* pixels = nullptr;
    int width_px = 0, height_px = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width_px, &height_px);

    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    GLuint texture = 0;
    glGenTextures(1, &texture);
    if (texture == 0) throw std::runtime_error("cannot create the font texture");
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width_px, height_px, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
    if (glGetError() != GL_NO_ERROR) {
        glDeleteTextures(1, &texture);
        throw std::runtime_error("cannot upload the font texture");
    }
    font_texture_ = texture;
    io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture)));
    io.BackendRendererName = kGlRendererName;
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
}

GlRenderer::~GlRenderer() {
    const GLuint texture = font_texture_;
    glDeleteTextures(1, &texture);
    if (ImGui::GetCurrentContext() == nullptr) return;
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->SetTexID(nullptr);
    io.BackendRendererName = nullptr;
    io.BackendFlags &= ~ImGuiBackendFlags_RendererHasVtxOffset;
}

void GlRenderer::render(const ImDrawData* data) const {
    if (data == nullptr || !data->Valid) return;
    const ImVec2 scale = data->FramebufferScale;
    const int width_px = static_cast<int>(data->DisplaySize.x * scale.x);
    const int height_px = static_cast<int>(data->DisplaySize.y * scale.y);
    if (width_px <= 0 || height_px <= 0) return;

    // Leave the GL as we found it: the shells upload site images between frames.
    GLint previous_texture = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous_texture);
    glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_TRANSFORM_BIT | GL_SCISSOR_BIT | GL_VIEWPORT_BIT |
                 GL_TEXTURE_BIT | GL_POLYGON_BIT | GL_LIGHTING_BIT);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    setUpState(data, width_px, height_px);

    const ImVec2 offset = data->DisplayPos;
    for (int n = 0; n < data->CmdListsCount; ++n) {
        const ImDrawList* list = data->CmdLists[n];
        const ImDrawVert* vertices = list->VtxBuffer.Data;
        const ImDrawIdx* indices = list->IdxBuffer.Data;
        for (int c = 0; c < list->CmdBuffer.Size; ++c) {
            const ImDrawCmd& cmd = list->CmdBuffer[c];
            if (cmd.UserCallback != nullptr) {
                if (cmd.UserCallback == ImDrawCallback_ResetRenderState) {
                    setUpState(data, width_px, height_px);
                } else {
                    cmd.UserCallback(list, &cmd);
                }
                continue;
            }
            if (cmd.ElemCount == 0) continue;
            // The clip rectangle in framebuffer pixels, y up as GL counts it.
            const float x0 = std::max((cmd.ClipRect.x - offset.x) * scale.x, 0.0f);
            const float y0 = std::max((cmd.ClipRect.y - offset.y) * scale.y, 0.0f);
            const float x1 = std::min((cmd.ClipRect.z - offset.x) * scale.x, static_cast<float>(width_px));
            const float y1 = std::min((cmd.ClipRect.w - offset.y) * scale.y, static_cast<float>(height_px));
            if (x1 <= x0 || y1 <= y0) continue;
            glScissor(static_cast<GLint>(x0), static_cast<GLint>(static_cast<float>(height_px) - y1),
                      static_cast<GLsizei>(x1 - x0), static_cast<GLsizei>(y1 - y0));
            glBindTexture(GL_TEXTURE_2D, glTextureOf(cmd.GetTexID()));
            // The command's indices count from its VtxOffset: that is what lets a
            // list hold more vertices than 16-bit indices reach.
            const ImDrawVert* base = vertices + cmd.VtxOffset;
            glVertexPointer(2, GL_FLOAT, sizeof(ImDrawVert), &base->pos);
            glTexCoordPointer(2, GL_FLOAT, sizeof(ImDrawVert), &base->uv);
            glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(ImDrawVert), &base->col);
            glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), kIndexType, indices + cmd.IdxOffset);
        }
    }

    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glPopClientAttrib();
    glPopAttrib();
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous_texture));
}

}  // namespace haulpath::shell
