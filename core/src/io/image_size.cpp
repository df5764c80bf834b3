#include "haulpath/io/image_size.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>
#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include "image_source.h"
#include "raster_gdal.h"

namespace haulpath {

namespace image_io {

std::size_t StringSource::read(std::uint64_t at, std::size_t n, unsigned char* out) {
    if (at >= bytes_.size()) return 0;
    const std::size_t count = static_cast<std::size_t>(std::min<std::uint64_t>(n, bytes_.size() - at));
    std::memcpy(out, bytes_.data() + at, count);
    return count;
}

FileSource::FileSource(const std::string& path) {
    file_ = std::fopen(path.c_str(), "rb");
    struct stat status {};
    if (!file_ || fstat(fileno(file_), &status) != 0) {
        error_ = std::strerror(errno);
        return;
    }
    // A folder opens for reading on Linux; only reading it fails.
    if (S_ISDIR(status.st_mode)) {
        error_ = std::strerror(EISDIR);
        return;
    }
    size_ = static_cast<std::uint64_t>(status.st_size);
}

FileSource::~FileSource() {
    if (file_) std::fclose(file_);
}

std::size_t FileSource::read(std::uint64_t at, std::size_t n, unsigned char* out) {
    if (!error_.empty() || at >= size_) return 0;
    if (at != position_) {
        if (std::fseek(file_, static_cast<long>(at), SEEK_SET) != 0) return 0;
        position_ = at;
    }
    const std::size_t got = std::fread(out, 1, n, file_);
    position_ += got;
    return got;
}

}  // namespace image_io

namespace {

using image_io::ByteSource;

constexpr const char* kNotAnImage = "is not a PNG or JPEG image";
constexpr const char* kTruncated = "is truncated";
constexpr const char* kDamagedPng = "is a damaged PNG";
constexpr const char* kDamagedJpeg = "is a damaged JPEG";

// Bytes [at, at + n) of the source, or false when the source ends first.
bool read_exact(ByteSource& source, std::uint64_t at, std::size_t n, unsigned char* out) {
    return source.read(at, n, out) == n;
}

std::uint32_t be32(const unsigned char* b) {
    return (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]);
}

unsigned be16(const unsigned char* b) { return (unsigned(b[0]) << 8) | unsigned(b[1]); }

// The size limits, on sides as the header states them (a PNG's may pass 2^31).
std::string size_problem(std::uint64_t width_px, std::uint64_t height_px) {
    const std::string size = std::to_string(width_px) + " x " + std::to_string(height_px) + " pixels";
    if (width_px == 0 || height_px == 0) return "is " + size + "; at least 1 a side";
    if (width_px > std::uint64_t(kMaxImageSidePx) || height_px > std::uint64_t(kMaxImageSidePx))
        return "is " + size + "; at most " + std::to_string(kMaxImageSidePx) + " a side";
    if (width_px * height_px > std::uint64_t(kMaxImagePixels))
        return "is " + size + "; at most " + std::to_string(kMaxImagePixels) + " pixels in all";
    return "";
}

bool valid_png_depth(unsigned colour_type, unsigned depth) {
    switch (colour_type) {
        case 0: return depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
        case 3: return depth == 1 || depth == 2 || depth == 4 || depth == 8;
        case 2:
        case 4:
        case 6: return depth == 8 || depth == 16;
        default: return false;
    }
}

// The IHDR chunk first, then chunk by chunk (lengths only, data skipped) to an
// IEND that is whole. Bytes after IEND are ignored, as decoders do.
ImageCheck check_png(ByteSource& source) {
    ImageCheck result;
    result.format = ImageFormat::Png;
    unsigned char ihdr[8 + 13];
    if (!read_exact(source, 8, sizeof ihdr, ihdr)) {
        result.problem = kTruncated;
        return result;
    }
    if (be32(ihdr) != 13 || std::memcmp(ihdr + 4, "IHDR", 4) != 0) {
        result.problem = kDamagedPng;
        return result;
    }
    const std::uint32_t width_px = be32(ihdr + 8), height_px = be32(ihdr + 12);
    result.problem = size_problem(width_px, height_px);
    if (!result.ok()) return result;
    const unsigned depth = ihdr[16], colour_type = ihdr[17], interlace = ihdr[20];
    if (!valid_png_depth(colour_type, depth) || ihdr[18] != 0 || ihdr[19] != 0 || interlace > 1) {
        result.problem = kDamagedPng;
        return result;
    }
    result.size = {static_cast<int>(width_px), static_cast<int>(height_px)};

    bool image_data = false;
    std::uint64_t at = 8 + 8 + 13 + 4;
    for (;;) {
        unsigned char head[8];
        if (!read_exact(source, at, sizeof head, head)) {
            result.problem = kTruncated;
            return result;
        }
        const std::uint32_t length = be32(head);
        if (length > 0x7FFFFFFFu) {
            result.problem = kDamagedPng;
            return result;
        }
        const std::uint64_t end = at + 8 + length + 4;  // the data, then its CRC
        if (end > source.size()) {
            result.problem = kTruncated;
            return result;
        }
        if (std::memcmp(head + 4, "IDAT", 4) == 0) image_data = true;
        if (std::memcmp(head + 4, "IEND", 4) == 0) {
            if (length != 0 || !image_data) result.problem = kDamagedPng;
            return result;
        }
        at = end;
    }
}

bool is_start_of_frame(unsigned marker) {
    return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

// An end-of-image marker this close to the end: cameras and editors append a
// little (padding, a trailer), a cut-off file ends inside its scan data.
constexpr std::uint64_t kJpegTrailerBytes = 64 * 1024;

// Segments from the start of image to the first scan, the frame's size on the
// way; then the end-of-image marker among the last bytes after that scan starts.
// Inside scan data 0xFF is always followed by 0x00 or a restart marker, so an
// 0xFF 0xD9 there can only be the end of the image (or of a later scan's tables).
ImageCheck check_jpeg(ByteSource& source) {
    ImageCheck result;
    result.format = ImageFormat::Jpeg;
    bool frame = false;
    std::uint64_t at = 2;
    for (;;) {
        unsigned char head[4];
        if (!read_exact(source, at, 2, head)) {
            result.problem = kTruncated;
            return result;
        }
        if (head[0] != 0xFF) {
            result.problem = kDamagedJpeg;
            return result;
        }
        const unsigned marker = head[1];
        if (marker == 0xFF) {  // fill byte
            ++at;
            continue;
        }
        if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length
            at += 2;
            continue;
        }
        if (marker == 0xD8 || marker == 0xD9 || marker == 0x00) {
            result.problem = kDamagedJpeg;
            return result;
        }
        if (!read_exact(source, at + 2, 2, head + 2)) {
            result.problem = kTruncated;
            return result;
        }
        const unsigned length = be16(head + 2);
        if (length < 2) {
            result.problem = kDamagedJpeg;
            return result;
        }
        const std::uint64_t end = at + 2 + length;
        if (end > source.size()) {
            result.problem = kTruncated;
            return result;
        }
        if (is_start_of_frame(marker)) {
            unsigned char sof[6];
            if (frame || length < 8 || !read_exact(source, at + 4, sizeof sof, sof)) {
                result.problem = kDamagedJpeg;
                return result;
            }
            const unsigned height_px = be16(sof + 1), width_px = be16(sof + 3);
            result.problem = size_problem(width_px, height_px);
            if (!result.ok()) return result;
            result.size = {static_cast<int>(width_px), static_cast<int>(height_px)};
            frame = true;
        }
        if (marker == 0xDA) {
            if (!frame) {
                result.problem = kDamagedJpeg;
                return result;
            }
            at = end;
            break;
        }
        at = end;
    }
    const std::uint64_t from = std::max(at, source.size() > kJpegTrailerBytes ? source.size() - kJpegTrailerBytes : 0);
    std::string tail(static_cast<std::size_t>(source.size() - from), '\0');
    if (!read_exact(source, from, tail.size(), reinterpret_cast<unsigned char*>(tail.data())) ||
        tail.find("\xFF\xD9") == std::string::npos) {
        result.problem = kTruncated;
    }
    return result;
}

}  // namespace

namespace image_io {

ImageCheck check(ByteSource& source) {
    unsigned char magic[8] = {};
    const std::size_t got = source.read(0, sizeof magic, magic);
    static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (got == sizeof magic && std::memcmp(magic, kPng, sizeof kPng) == 0) return check_png(source);
    if (got >= 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) return check_jpeg(source);
    ImageCheck result;
    // The start of a signature and nothing more is a file cut short.
    const bool png_start = got > 0 && got < sizeof kPng && std::memcmp(magic, kPng, got) == 0;
    const bool jpeg_start = got > 0 && got < 3 && magic[0] == 0xFF && (got == 1 || magic[1] == 0xD8);
    result.problem = png_start || jpeg_start ? kTruncated : kNotAnImage;
    return result;
}

}  // namespace image_io

ImageCheck check_image(const std::string& bytes) {
    image_io::StringSource source(bytes);
    return image_io::check(source);
}

ImageCheck check_image_file(const std::string& path) {
    ImageCheck result;
    {
        image_io::FileSource source(path);
        if (!source.error().empty()) {
            result.problem = "cannot be read: " + source.error();
            return result;
        }
        result = image_io::check(source);
    }
    if (result.problem != kNotAnImage) return result;
    if (std::optional<ImageCheck> raster = raster::check_raster_file(path)) return *raster;
    result.problem = image_io::kNotAnImageFile;
    return result;
}

const char* image_mime_type(ImageFormat format) {
    switch (format) {
        case ImageFormat::Png: return "image/png";
        case ImageFormat::Jpeg: return "image/jpeg";
        case ImageFormat::Raster: return "image/tiff";
    }
    return "image/png";
}

std::string image_problem_message(const std::string& name, const std::string& problem) {
    return nlohmann::json(name).dump() + " " + problem;
}

}  // namespace haulpath
