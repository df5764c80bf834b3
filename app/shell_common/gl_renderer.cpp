#include "gl_renderer.h"

#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "widgets/cached_layer.h"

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


// The frame being drawn, for the layers' callback, which ImGui hands only a
// list and a command.
struct Frame {
    const ImDrawData* data;
    int width_px, height_px;
};
thread_local const Frame* current_frame = nullptr;

// A rectangle of the framebuffer in pixels, y up as GL counts it.
struct PixelRect {
    int x = 0, y = 0, w = 0, h = 0;
};

// The pixels whose centres lie in the screen rectangle [lo, hi], within the
// framebuffer.
PixelRect pixelsOf(const Frame& frame, ImVec2 lo, ImVec2 hi) {
    const ImVec2 offset = frame.data->DisplayPos, scale = frame.data->FramebufferScale;
    const int x0 = std::max(0, static_cast<int>(std::lround((lo.x - offset.x) * scale.x)));
    const int x1 = std::min(frame.width_px, static_cast<int>(std::lround((hi.x - offset.x) * scale.x)));
    const int top = std::max(0, static_cast<int>(std::lround((lo.y - offset.y) * scale.y)));
    const int bottom = std::min(frame.height_px, static_cast<int>(std::lround((hi.y - offset.y) * scale.y)));
    if (x1 <= x0 || bottom <= top) return {};
    return {x0, frame.height_px - bottom, x1 - x0, bottom - top};
}

void renderList(const Frame& frame, const ImDrawList* list) {
    const ImDrawData* data = frame.data;
    const int width_px = frame.width_px, height_px = frame.height_px;
    const ImVec2 scale = data->FramebufferScale;
    const ImVec2 offset = data->DisplayPos;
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

// A cached layer (widgets/cached_layer.h): drawn where it lies and its pixels
// copied into its texture when the UI filled it afresh, else its texture
// drawn there as it is, texel for pixel, opaque (it was drawn over the clear
// colour alone, which its copy holds).
void drawLayer(const ImDrawList*, const ImDrawCmd* cmd) {
    auto& layer = *static_cast<ui::CachedLayer*>(cmd->UserCallbackData);
    const Frame* frame = current_frame;
    if (frame == nullptr) return;
    const PixelRect rect = pixelsOf(*frame, layer.min, layer.max);
    if (rect.w <= 0 || rect.h <= 0) return;
    const bool fits = layer.texture != 0 && layer.texture_w_px == rect.w && layer.texture_h_px == rect.h;
    if (layer.redraw || !layer.painted || !fits) {
        if (!layer.list) return;
        renderList(*frame, layer.list.get());
        if (!fits) {
            GLuint texture = layer.texture;
            if (texture == 0) glGenTextures(1, &texture);
            glBindTexture(GL_TEXTURE_2D, texture);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, rect.w, rect.h, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
            layer.texture = texture;
            layer.texture_w_px = rect.w;
            layer.texture_h_px = rect.h;
        }
        // Errors of earlier calls set aside, so that the copy's own is read.
        for (int i = 0; i < 8 && glGetError() != GL_NO_ERROR; ++i) {
        }
        glBindTexture(GL_TEXTURE_2D, layer.texture);
        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, rect.x, rect.y, rect.w, rect.h);
        const bool copied = glGetError() == GL_NO_ERROR;
        layer.redraw = false;
        layer.painted = copied;
        setUpState(frame->data, frame->width_px, frame->height_px);
        return;
    }
    // The texture's rows run up from the rectangle's foot, as GL counts them.
    const ImVec2 offset = frame->data->DisplayPos, scale = frame->data->FramebufferScale;
    const float left = offset.x + static_cast<float>(rect.x) / scale.x;
    const float right = offset.x + static_cast<float>(rect.x + rect.w) / scale.x;
    const float top = offset.y + static_cast<float>(frame->height_px - rect.y - rect.h) / scale.y;
    const float bottom = offset.y + static_cast<float>(frame->height_px - rect.y) / scale.y;
    glDisable(GL_BLEND);
    glScissor(rect.x, rect.y, rect.w, rect.h);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glBindTexture(GL_TEXTURE_2D, layer.texture);
    const GLfloat corners[] = {left, bottom, right, bottom, right, top, left, top};
    const GLfloat texels[] = {0.0f, 0.0f, 1.0f, 0.0f, 1.0f, 1.0f, 0.0f, 1.0f};
    glVertexPointer(2, GL_FLOAT, 0, corners);
    glTexCoordPointer(2, GL_FLOAT, 0, texels);
    glDrawArrays(GL_QUADS, 0, 4);
    setUpState(frame->data, frame->width_px, frame->height_px);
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

    const Frame frame{data, width_px, height_px};
    const Frame* outer = current_frame;
    current_frame = &frame;
    for (int n = 0; n < data->CmdListsCount; ++n) renderList(frame, data->CmdLists[n]);
    current_frame = outer;

    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glPopClientAttrib();
    glPopAttrib();
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous_texture));
}

void releaseLayer(ui::CachedLayer& layer) {
    if (layer.texture != 0) {
        const GLuint texture = layer.texture;
        glDeleteTextures(1, &texture);
    }
    layer.texture = 0;
    layer.texture_w_px = layer.texture_h_px = 0;
    layer.painted = false;
}

ui::LayerPainter glLayerPainter() {
    ui::LayerPainter painter;
    painter.callback = &drawLayer;
    painter.release = &releaseLayer;
    return painter;
}

}  // namespace haulpath::shell
