#include "haulpath/io/image_size.h"

#include <cstdint>

namespace haulpath {
namespace {

std::uint32_t be32(const std::string& b, std::size_t at) {
    return (std::uint32_t(std::uint8_t(b[at])) << 24) | (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
}

unsigned be16(const std::string& b, std::size_t at) {
    return (unsigned(std::uint8_t(b[at])) << 8) | unsigned(std::uint8_t(b[at + 1]));
}

bool is_png(const std::string& b) { return b.size() >= 24 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0; }
bool is_jpeg(const std::string& b) { return b.size() >= 4 && b[0] == '\xff' && b[1] == '\xd8'; }

}  // namespace

const char* image_mime_type(const std::string& bytes) {
    if (is_png(bytes)) return "image/png";
    if (is_jpeg(bytes)) return "image/jpeg";
    return "";
}

std::optional<ImageSize> image_size(const std::string& b) {
    // PNG: the IHDR chunk comes first, width and height big-endian.
    if (is_png(b)) return ImageSize{static_cast<int>(be32(b, 16)), static_cast<int>(be32(b, 20))};
    if (!is_jpeg(b)) return std::nullopt;
    // JPEG: walk the marker segments to a start-of-frame (SOF0..SOF15 but the
    // DHT, JPG and DAC markers), which holds height then width.
    std::size_t at = 2;
    while (at + 9 < b.size()) {
        if (std::uint8_t(b[at]) != 0xFF) return std::nullopt;
        const unsigned marker = std::uint8_t(b[at + 1]);
        if (marker == 0xFF) {
            ++at;
            continue;
        }
        const unsigned length = be16(b, at + 2);
        if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC)
            return ImageSize{static_cast<int>(be16(b, at + 7)), static_cast<int>(be16(b, at + 5))};
        at += 2 + length;
    }
    return std::nullopt;
}

}  // namespace haulpath
