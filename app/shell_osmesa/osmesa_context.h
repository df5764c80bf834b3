#pragma once
// An off-screen OpenGL context from Mesa's OSMesa, drawing into a buffer we own.
// Link libOSMesa, never libGL, into the executable that uses this.
#include <string>
#include <vector>

#include "image.h"

namespace haulpath::shell {

// Frame sizes the off-screen shell accepts, in pixels on each side.
constexpr int kMinFrameSidePx = 64;
constexpr int kMaxFrameSidePx = 8192;

class OsMesaContext {
public:
    // Creates the context and makes it current. Throws std::runtime_error when
    // OSMesa cannot (a size outside kMinFrameSidePx..kMaxFrameSidePx, no memory).
    OsMesaContext(int width_px, int height_px);
    ~OsMesaContext();
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    int widthPx() const { return width_px_; }
    int heightPx() const { return height_px_; }

    // Finishes the GL work and returns the frame, rows top to bottom.
    Rgba8Image read() const;

private:
    int width_px_;
    int height_px_;
    std::vector<unsigned char> buffer_;  // OSMesa's colour buffer, rows bottom to top
    void* context_ = nullptr;            // OSMesaContext, kept opaque to spare users GL/osmesa.h
};

}  // namespace haulpath::shell
