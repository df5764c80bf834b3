// PNG (libpng) and JPEG (libjpeg) bytes in memory. As in image_decode.cpp,
// each setjmp's function creates nothing with a destructor after it.
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstdlib>

#include <jpeglib.h>

#include "haulpath/io/image_pixels.h"

namespace haulpath {

namespace {

void png_write_error(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void png_write_warning(png_structp, png_const_charp) {}

void png_append(png_structp png, png_bytep data, size_t length) {
    static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}

void png_flush_nothing(png_structp) {}

bool write_png(png_structp png, png_infop info, const RgbaImage& image, std::string& out) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_write_fn(png, &out, png_append, png_flush_nothing);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width_px), static_cast<png_uint_32>(image.height_px), 8,
                 image.opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    // The rows are RGBA: an opaque image's alpha is dropped on the way out.
    if (image.opaque) png_set_filler(png, 0, PNG_FILLER_AFTER);
    for (int y = 0; y < image.height_px; ++y) {
        png_write_row(png, &image.rgba[static_cast<std::size_t>(y) * image.width_px * 4]);
    }
    png_write_end(png, nullptr);
    return true;
}

struct JpegWriteError {
    jpeg_error_mgr manager;
    std::jmp_buf jump;
};

void jpeg_write_error(j_common_ptr cinfo) { std::longjmp(reinterpret_cast<JpegWriteError*>(cinfo->err)->jump, 1); }

struct JpegOutput {
    unsigned char* bytes = nullptr;
    unsigned long size = 0;
};

bool write_jpeg(jpeg_compress_struct* cinfo, JpegWriteError& error, const RgbaImage& image, int quality,
                JpegOutput& out) {
    if (setjmp(error.jump)) return false;
    jpeg_create_compress(cinfo);
    jpeg_mem_dest(cinfo, &out.bytes, &out.size);
    cinfo->image_width = static_cast<JDIMENSION>(image.width_px);
    cinfo->image_height = static_cast<JDIMENSION>(image.height_px);
    cinfo->input_components = 4;
    cinfo->in_color_space = JCS_EXT_RGBA;
    jpeg_set_defaults(cinfo);
    jpeg_set_quality(cinfo, quality, TRUE);
    jpeg_start_compress(cinfo, TRUE);
    while (cinfo->next_scanline < cinfo->image_height) {
        // libjpeg reads the rows without writing them.
        JSAMPROW row = const_cast<JSAMPROW>(&image.rgba[static_cast<std::size_t>(cinfo->next_scanline) * image.width_px * 4]);
        jpeg_write_scanlines(cinfo, &row, 1);
    }
    jpeg_finish_compress(cinfo);
    return true;
}

}  // namespace

std::string encode_png(const RgbaImage& image) {
    if (image.width_px <= 0 || image.height_px <= 0) return "";
    std::string out;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_write_error, png_write_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    const bool written = info && write_png(png, info, image, out);
    png_destroy_write_struct(&png, &info);
    if (!written) out.clear();
    return out;
}

std::string encode_jpeg(const RgbaImage& image, int quality) {
    if (image.width_px <= 0 || image.height_px <= 0) return "";
    jpeg_compress_struct cinfo{};
    JpegWriteError error;
    cinfo.err = jpeg_std_error(&error.manager);
    error.manager.error_exit = jpeg_write_error;
    JpegOutput out;
    const bool written = write_jpeg(&cinfo, error, image, quality, out);
    jpeg_destroy_compress(&cinfo);
    std::string bytes;
    if (written) bytes.assign(reinterpret_cast<const char*>(out.bytes), out.size);
    std::free(out.bytes);
    return bytes;
}

}  // namespace haulpath
