// The site image as the client report embeds it: scaled to the page, in
// whichever of PNG and JPEG is smaller.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "haulpath/io/image_pixels.h"
#include "haulpath/report/html_report.h"

namespace haulpath {

namespace {

// A file larger than its pixels unpacked holds something besides them
// (metadata, another image): re-encoded, it is smaller.
bool file_is_compact(const std::string& path, const RgbaImage& pixels) {
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    return !error && size <= pixels.rgba.size() + 64 * 1024;
}

std::string read_whole(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

ReportImage report_image(const std::string& path) {
    ReportImage result;
    const DecodedImage decoded = decode_image_file(path, kReportImageMaxSidePx);
    result.check = decoded.check;
    result.decode_error = decoded.decode_error;
    if (!decoded.ok()) return result;

    const auto consider = [&](const char* mime_type, std::string bytes) {
        if (bytes.empty() || (!result.bytes.empty() && bytes.size() >= result.bytes.size())) return;
        result.mime_type = mime_type;
        result.bytes = std::move(bytes);
    };
    const RgbaImage& pixels = decoded.pixels;
    const bool whole =
        pixels.width_px == decoded.check.size.width_px && pixels.height_px == decoded.check.size.height_px;
    bool lossless = false;  // a PNG candidate, or the file itself, is in
    if (whole && file_is_compact(path, pixels)) {
        // Checked again as read, so its type is the one named in the page.
        std::string bytes = read_whole(path);
        const ImageCheck again = check_image(bytes);
        if (again.ok() && again.format == decoded.check.format && again.size.width_px == pixels.width_px &&
            again.size.height_px == pixels.height_px) {
            consider(image_mime_type(again.format), std::move(bytes));
            lossless = true;
        }
    }
    if (!lossless || !pixels.opaque) consider("image/png", encode_png(pixels));
    // JPEG drops the alpha: only for an opaque image.
    if (pixels.opaque) consider("image/jpeg", encode_jpeg(pixels, kReportJpegQuality));
    return result;
}

}  // namespace haulpath
