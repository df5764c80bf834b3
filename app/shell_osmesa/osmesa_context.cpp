#include "osmesa_context.h"

#include <GL/osmesa.h>

#include <cstring>
#include <stdexcept>

namespace haulpath::shell {

OsMesaContext::OsMesaContext(int width_px, int height_px) : width_px_(width_px), height_px_(height_px) {
    if (width_px < kMinFrameSidePx || height_px < kMinFrameSidePx || width_px > kMaxFrameSidePx ||
        height_px > kMaxFrameSidePx) {
        throw std::runtime_error("off-screen frame " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                                 " is outside " + std::to_string(kMinFrameSidePx) + ".." +
                                 std::to_string(kMaxFrameSidePx) + " pixels a side");
    }
    // ImGui draws flat 2D triangles: no depth, stencil or accumulation buffer.
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (!context) throw std::runtime_error("cannot create an OSMesa context");
    buffer_.resize(static_cast<std::size_t>(width_px) * height_px * 4);
    if (!OSMesaMakeCurrent(context, buffer_.data(), GL_UNSIGNED_BYTE, width_px, height_px)) {
        OSMesaDestroyContext(context);
        throw std::runtime_error("cannot make the OSMesa context current");
    }
    context_ = context;
}

OsMesaContext::~OsMesaContext() { OSMesaDestroyContext(static_cast<OSMesaContext>(context_)); }

Rgba8Image OsMesaContext::read() const {
    glFinish();
    Rgba8Image image;
    image.width_px = width_px_;
    image.height_px = height_px_;
    image.rgba.resize(buffer_.size());
    // OSMesa stores row 0 at the bottom, as GL does; images run top down.
    const std::size_t row_bytes = static_cast<std::size_t>(width_px_) * 4;
    for (int y = 0; y < height_px_; ++y) {
        std::memcpy(&image.rgba[static_cast<std::size_t>(y) * row_bytes],
                    &buffer_[static_cast<std::size_t>(height_px_ - 1 - y) * row_bytes], row_bytes);
    }
    return image;
}

}  // namespace haulpath::shell
