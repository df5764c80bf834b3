// Decoding a PNG (libpng) or JPEG (libjpeg) row by row into a BoxFilter.
//
// Both libraries report errors by longjmp. Each setjmp sits in a function that
// creates nothing with a destructor after it and calls the library directly,
// so a jump leaves only the library's own C frames; every C++ object it uses
// lives in the caller's frame.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>

// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>

#include "box_filter.h"
#include "haulpath/io/image_pixels.h"
#include "image_source.h"
#include "raster_gdal.h"

namespace haulpath {

namespace {

using image_io::BoxFilter;
using image_io::ByteSource;
using image_io::Cursor;

std::string decode_problem(const char* reason) { return std::string("cannot be decoded: ") + reason; }

// ---------------------------------------------------------------- PNG

struct PngState {
    explicit PngState(ByteSource& source) : cursor(source) {}
    Cursor cursor;
    char message[200] = "";
    ImageSize image;
    ImageSize out;
    ImageRows* rows = nullptr;  // where finished rows go, else kept
    std::vector<std::uint8_t> row;
    std::optional<BoxFilter> filter;
    RgbaImage whole;  // an interlaced image shown at its own size
};

void png_error_handler(png_structp png, png_const_charp message) {
    auto* state = static_cast<PngState*>(png_get_error_ptr(png));
    std::snprintf(state->message, sizeof state->message, "%s", message);
    png_longjmp(png, 1);
}

void png_warning_handler(png_structp, png_const_charp) {}

void png_read_bytes(png_structp png, png_bytep data, size_t length) {
    auto* state = static_cast<PngState*>(png_get_io_ptr(png));
    if (state->cursor.read(length, data) != length) png_error(png, "unexpected end of file");
}

constexpr const char* kRowsRefused = "no room for the image's pixels";

// Sets up the rows and the filter; called between libpng's calls, never from
// them. False when the rows' taker refuses them.
bool begin_png(PngState& state, bool opaque, bool whole) {
    const ImageSize image = state.image;
    if (state.rows && !state.rows->begin(state.out, opaque)) return false;
    state.row.assign(static_cast<std::size_t>(image.width_px) * 4, 0);
    if (whole) {
        state.whole.width_px = image.width_px;
        state.whole.height_px = image.height_px;
        state.whole.opaque = opaque;
        state.whole.rgba.assign(static_cast<std::size_t>(image.width_px) * image.height_px * 4, 0);
    } else {
        state.filter.emplace(image, image.width_px, 1.0, state.out, opaque, state.rows);
    }
    return true;
}

std::uint8_t* whole_row(PngState& state, int y) {
    return &state.whole.rgba[static_cast<std::size_t>(y) * state.image.width_px * 4];
}

// Reads the image to its end; false with state.message on an error.
bool read_png(png_structp png, png_infop info, PngState& state) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_info(png, info);
    if (static_cast<int>(png_get_image_width(png, info)) != state.image.width_px ||
        static_cast<int>(png_get_image_height(png, info)) != state.image.height_px) {
        png_error(png, "the header changed while it was read");
    }
    const int colour_type = png_get_color_type(png, info);
    const bool opaque = (colour_type & PNG_COLOR_MASK_ALPHA) == 0 && !png_get_valid(png, info, PNG_INFO_tRNS);
    // Whatever it holds, RGBA with 8 bits a channel.
    png_set_expand(png);
    png_set_scale_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
    const int passes = png_set_interlace_handling(png);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != static_cast<std::size_t>(state.image.width_px) * 4)
        png_error(png, "unexpected row size");
    const int height = state.image.height_px;
    const bool same_size = state.out.width_px == state.image.width_px && state.out.height_px == height;
    if (!begin_png(state, opaque, passes > 1 && (same_size || height < 2))) {
        std::snprintf(state.message, sizeof state.message, "%s", kRowsRefused);
        return false;
    }
    if (passes == 1) {
        for (int y = 0; y < height; ++y) {
            png_read_row(png, state.row.data(), nullptr);
            state.filter->add_row(state.row.data(), y, y + 1);
        }
    } else if (same_size || height < 2) {
        // Adam7 spreads every row over seven passes: shown at its own size the
        // image is the output anyway, and a single row is small.
        for (int pass = 0; pass < passes; ++pass)
            for (int y = 0; y < height; ++y) png_read_row(png, whole_row(state, y), nullptr);
    } else {
        // Shown smaller: the last pass alone holds every odd row whole, each
        // standing for itself and the even row above it (and the last, when
        // the height is odd, for the row below it too).
        for (int pass = 0; pass + 1 < passes; ++pass)
            for (int y = 0; y < height; ++y) png_read_row(png, state.row.data(), nullptr);
        for (int y = 0; y < height; ++y) {
            png_read_row(png, state.row.data(), nullptr);
            if (y % 2 == 1) state.filter->add_row(state.row.data(), y - 1, y + 2 < height ? y + 1 : height);
        }
    }
    png_read_end(png, nullptr);
    return true;
}

DecodedImage decode_png(ByteSource& source, DecodedImage decoded, ImageRows* rows) {
    PngState state(source);
    state.rows = rows;
    state.image = decoded.check.size;
    state.out = {decoded.pixels.width_px, decoded.pixels.height_px};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, png_error_handler, png_warning_handler);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        decoded.decode_error = decode_problem("out of memory");
        return decoded;
    }
    png_set_read_fn(png, &state, png_read_bytes);
    // The check has bounded the size already; libpng's own limit must not be lower.
    png_set_user_limits(png, kMaxImageSidePx, kMaxImageSidePx);
    const bool read = read_png(png, info, state);
    png_destroy_read_struct(&png, &info, nullptr);
    if (!read) {
        decoded.decode_error = decode_problem(state.message);
        decoded.pixels = RgbaImage{};
        return decoded;
    }
    if (!state.filter && (state.out.width_px != state.image.width_px || state.out.height_px != state.image.height_px)) {
        // A single interlaced row wider than the output, read whole.
        state.filter.emplace(state.image, state.image.width_px, 1.0, state.out, state.whole.opaque, rows);
        for (int y = 0; y < state.image.height_px; ++y) state.filter->add_row(whole_row(state, y), y, y + 1);
    }
    if (state.filter) {
        decoded.pixels = state.filter->finish();
    } else if (rows) {
        for (int y = 0; y < state.image.height_px; ++y) rows->row(y, whole_row(state, y));
        decoded.pixels = RgbaImage{};
    } else {
        decoded.pixels = std::move(state.whole);
    }
    return decoded;
}

// ---------------------------------------------------------------- JPEG

struct JpegError {
    jpeg_error_mgr manager;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX] = "";
};

void jpeg_error_exit(j_common_ptr cinfo) {
    auto* error = reinterpret_cast<JpegError*>(cinfo->err);
    (*cinfo->err->format_message)(cinfo, error->message);
    std::longjmp(error->jump, 1);
}

// Corrupt-data warnings leave a picture worth showing; the check has already
// refused a file cut short.
void jpeg_ignore_message(j_common_ptr, int) {}

constexpr std::size_t kJpegBufferBytes = 64 * 1024;

struct JpegSource {
    explicit JpegSource(ByteSource& source) : cursor(source), buffer(kJpegBufferBytes) {}
    jpeg_source_mgr manager{};
    Cursor cursor;
    std::vector<JOCTET> buffer;
};

void jpeg_init_source(j_decompress_ptr) {}

boolean jpeg_fill_buffer(j_decompress_ptr cinfo) {
    auto* source = reinterpret_cast<JpegSource*>(cinfo->src);
    std::size_t got = source->cursor.read(source->buffer.size(), source->buffer.data());
    if (got == 0) {
        // The usual answer to a file that ends early: an end-of-image marker.
        source->buffer[0] = 0xFF;
        source->buffer[1] = JPEG_EOI;
        got = 2;
    }
    source->manager.next_input_byte = source->buffer.data();
    source->manager.bytes_in_buffer = got;
    return TRUE;
}

void jpeg_skip(j_decompress_ptr cinfo, long count) {
    auto* source = reinterpret_cast<JpegSource*>(cinfo->src);
    while (count > 0) {
        if (source->manager.bytes_in_buffer == 0) jpeg_fill_buffer(cinfo);
        const std::size_t step = std::min(static_cast<std::size_t>(count), source->manager.bytes_in_buffer);
        source->manager.next_input_byte += step;
        source->manager.bytes_in_buffer -= step;
        count -= static_cast<long>(step);
    }
}

void jpeg_term_source(j_decompress_ptr) {}

struct JpegState {
    explicit JpegState(ByteSource& bytes) : source(bytes) {}
    JpegError error;
    JpegSource source;
    ImageSize image;
    ImageSize out;
    int scale_eighths = 8;  // libjpeg's DCT scaling: scale_num over 8
    ImageRows* rows = nullptr;
    std::vector<std::uint8_t> row;
    std::optional<BoxFilter> filter;
};

// The smallest DCT scaling that still leaves at least `out` pixels' worth of detail.
int jpeg_scale_eighths(ImageSize image, ImageSize out) {
    for (int n = 1; n < 8; ++n)
        if (std::int64_t(image.width_px) * n >= std::int64_t(out.width_px) * 8 &&
            std::int64_t(image.height_px) * n >= std::int64_t(out.height_px) * 8)
            return n;
    return 8;
}

bool begin_jpeg(JpegState& state, int source_width) {
    if (state.rows && !state.rows->begin(state.out, true)) return false;
    state.row.assign(static_cast<std::size_t>(source_width) * 4, 0);
    state.filter.emplace(state.image, source_width, 8.0 / state.scale_eighths, state.out, true, state.rows);
    return true;
}

// Adobe's CMYK, as Photoshop writes it, is stored inverted.
void cmyk_to_rgba(std::uint8_t* row, int width, bool inverted) {
    for (int x = 0; x < width; ++x, row += 4) {
        const int c = inverted ? row[0] : 255 - row[0], m = inverted ? row[1] : 255 - row[1],
                  y = inverted ? row[2] : 255 - row[2], k = inverted ? row[3] : 255 - row[3];
        row[0] = static_cast<std::uint8_t>((c * k + 127) / 255);
        row[1] = static_cast<std::uint8_t>((m * k + 127) / 255);
        row[2] = static_cast<std::uint8_t>((y * k + 127) / 255);
        row[3] = 255;
    }
}

bool read_jpeg(jpeg_decompress_struct* cinfo, JpegState& state) {
    if (setjmp(state.error.jump)) return false;
    jpeg_create_decompress(cinfo);
    cinfo->src = &state.source.manager;
    jpeg_read_header(cinfo, TRUE);
    if (static_cast<int>(cinfo->image_width) != state.image.width_px ||
        static_cast<int>(cinfo->image_height) != state.image.height_px) {
        std::snprintf(state.error.message, sizeof state.error.message, "the frame's size is not the header's");
        return false;
    }
    const bool cmyk = cinfo->jpeg_color_space == JCS_CMYK || cinfo->jpeg_color_space == JCS_YCCK;
    cinfo->out_color_space = cmyk ? JCS_CMYK : JCS_EXT_RGBA;
    cinfo->scale_num = static_cast<unsigned>(state.scale_eighths);
    cinfo->scale_denom = 8;
    jpeg_start_decompress(cinfo);
    if (!begin_jpeg(state, static_cast<int>(cinfo->output_width))) {
        std::snprintf(state.error.message, sizeof state.error.message, "%s", kRowsRefused);
        return false;
    }
    const double row_px = 8.0 / state.scale_eighths;
    while (cinfo->output_scanline < cinfo->output_height) {
        const double y = cinfo->output_scanline;
        JSAMPROW row = state.row.data();
        if (jpeg_read_scanlines(cinfo, &row, 1) != 1) break;
        if (cmyk) cmyk_to_rgba(state.row.data(), static_cast<int>(cinfo->output_width), cinfo->saw_Adobe_marker);
        state.filter->add_row(state.row.data(), y * row_px, (y + 1) * row_px);
    }
    jpeg_finish_decompress(cinfo);
    return true;
}

DecodedImage decode_jpeg(ByteSource& source, DecodedImage decoded, ImageRows* rows) {
    JpegState state(source);
    state.rows = rows;
    state.image = decoded.check.size;
    state.out = {decoded.pixels.width_px, decoded.pixels.height_px};
    state.scale_eighths = jpeg_scale_eighths(state.image, state.out);
    jpeg_decompress_struct cinfo{};
    cinfo.err = jpeg_std_error(&state.error.manager);
    state.error.manager.error_exit = jpeg_error_exit;
    state.error.manager.emit_message = jpeg_ignore_message;
    state.source.manager.init_source = jpeg_init_source;
    state.source.manager.fill_input_buffer = jpeg_fill_buffer;
    state.source.manager.skip_input_data = jpeg_skip;
    state.source.manager.resync_to_restart = jpeg_resync_to_restart;
    state.source.manager.term_source = jpeg_term_source;
    const bool read = read_jpeg(&cinfo, state);
    // Safe on a struct whose creation failed: it was zeroed.
    jpeg_destroy_decompress(&cinfo);
    if (!read) {
        decoded.decode_error = decode_problem(state.error.message);
        decoded.pixels = RgbaImage{};
        return decoded;
    }
    decoded.pixels = state.filter->finish();
    return decoded;
}

DecodedImage decode(ByteSource& source, int max_side_px, ImageRows* rows) {
    DecodedImage decoded;
    decoded.check = image_io::check(source);
    if (!decoded.ok()) return decoded;
    const ImageSize out = fitted_size(decoded.check.size, max_side_px);
    decoded.pixels.width_px = out.width_px;
    decoded.pixels.height_px = out.height_px;
    return decoded.check.format == ImageFormat::Png ? decode_png(source, std::move(decoded), rows)
                                                    : decode_jpeg(source, std::move(decoded), rows);
}

}  // namespace

ImageSize fitted_size(ImageSize size, int max_side_px) {
    max_side_px = std::max(max_side_px, 1);
    const int longer = std::max(size.width_px, size.height_px);
    if (longer <= max_side_px) return size;
    const double scale = static_cast<double>(max_side_px) / longer;
    const auto side = [&](int px) {
        return std::clamp(static_cast<int>(std::lround(px * scale)), 1, max_side_px);
    };
    return {side(size.width_px), side(size.height_px)};
}

DecodedImage decode_image(const std::string& bytes, int max_side_px) {
    image_io::StringSource source(bytes);
    return decode(source, max_side_px, nullptr);
}

namespace {

DecodedImage decode_file(const std::string& path, int max_side_px, ImageRows* rows) {
    {
        image_io::FileSource source(path);
        if (!source.error().empty()) {
            DecodedImage decoded;
            decoded.check.problem = "cannot be read: " + source.error();
            return decoded;
        }
        unsigned char magic[3] = {};
        const std::size_t got = source.read(0, sizeof magic, magic);
        const bool png_or_jpeg = got >= 1 && (magic[0] == 0x89 || magic[0] == 0xFF);
        if (png_or_jpeg || !raster::check_raster_file(path)) {
            DecodedImage decoded = decode(source, max_side_px, rows);
            if (!png_or_jpeg && !decoded.check.ok() && decoded.check.problem == "is not a PNG or JPEG image")
                decoded.check.problem = image_io::kNotAnImageFile;
            return decoded;
        }
    }
    // Neither PNG nor JPEG, and GDAL reads it.
    return raster::decode_raster_file(path, max_side_px, rows);
}

}  // namespace

DecodedImage decode_image_file(const std::string& path, int max_side_px) {
    return decode_file(path, max_side_px, nullptr);
}

DecodedImage decode_image_file(const std::string& path, int max_side_px, ImageRows& rows) {
    return decode_file(path, max_side_px, &rows);
}

}  // namespace haulpath
