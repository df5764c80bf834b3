#pragma once
// The UI's TextureUploader backed by OpenGL 1.1 calls, which both libGL and
// libOSMesa provide: each shell compiles this file against the GL it links.
#include "widgets/texture.h"

namespace haulpath::shell {

// Call with the GL context current; the context must outlive the textures.
ui::TextureUploader glTextureUploader();

}  // namespace haulpath::shell
