#include "gl_textures.h"

#include <GL/gl.h>

#include <cstdint>

namespace haulpath::shell {

ui::TextureUploader glTextureUploader() {
    ui::TextureUploader uploader;
    GLint max_size_px = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size_px);
    uploader.max_size_px = max_size_px > 0 ? max_size_px : 2048;
    uploader.upload = [](const std::uint8_t* rgba, int width_px, int height_px) -> ImTextureID {
        GLuint texture = 0;
        glGenTextures(1, &texture);
        if (texture == 0) return nullptr;
        GLint previous = 0;
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
        glBindTexture(GL_TEXTURE_2D, texture);
        // Mipmaps: the site image is mostly drawn smaller than its pixels, and a
        // software renderer samples a matching level much faster than the full one.
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width_px, height_px, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
        if (glGetError() != GL_NO_ERROR) {
            glDeleteTextures(1, &texture);
            return nullptr;
        }
        return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture));
    };
    uploader.release = [](ImTextureID id) {
        const auto texture = static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(id));
        glDeleteTextures(1, &texture);
    };
    return uploader;
}

}  // namespace haulpath::shell
