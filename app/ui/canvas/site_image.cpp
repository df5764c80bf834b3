#include "canvas/site_image.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "haulpath/io/image_pixels.h"

namespace haulpath::ui {

namespace {

// Rows go to the GPU in bands of about this many bytes as they are decoded.
constexpr std::size_t kBandBytes = 4u << 20;

std::string sizeText(int width_px, int height_px) { return std::to_string(width_px) + "x" + std::to_string(height_px); }

void fail(SiteImage& image, const std::string& problem, bool rejected) {
    image.missing = true;
    image.rejected = rejected;
    image.error = problem;
    image.notice = "Site image " + image_problem_message(image.path, problem) + "; not shown";
}

// Takes the decoder's rows into a texture, a band at a time.
class TextureRows : public ImageRows {
public:
    explicit TextureRows(const TextureUploader& textures) : textures_(textures) {}
    ~TextureRows() override {
        if (texture_ && textures_.release) textures_.release(texture_);
    }
    TextureRows(const TextureRows&) = delete;
    TextureRows& operator=(const TextureRows&) = delete;

    bool begin(ImageSize size, bool) override {
        size_ = size;
        created_ = true;
        texture_ = textures_.create(size.width_px, size.height_px);
        const std::size_t row_bytes = static_cast<std::size_t>(size.width_px) * 4;
        band_rows_ = static_cast<int>(std::max<std::size_t>(1, kBandBytes / row_bytes));
        band_.reserve(static_cast<std::size_t>(band_rows_) * row_bytes);
        return texture_ != nullptr;
    }
    void row(int y, const std::uint8_t* rgba) override {
        const std::size_t row_bytes = static_cast<std::size_t>(size_.width_px) * 4;
        band_.insert(band_.end(), rgba, rgba + row_bytes);
        const int rows = static_cast<int>(band_.size() / row_bytes);
        if (rows == band_rows_ || y + 1 == size_.height_px) {
            uploaded_ = uploaded_ && textures_.update(texture_, y + 1 - rows, rows, band_.data());
            band_.clear();
        }
    }
    // Whether the texture could not be made or filled.
    bool failed() const { return created_ && (!texture_ || !uploaded_); }
    // The texture, whole, for the caller to keep.
    ImTextureID take() {
        const ImTextureID texture = texture_;
        texture_ = nullptr;
        return texture;
    }

private:
    const TextureUploader& textures_;
    ImageSize size_;
    ImTextureID texture_ = nullptr;
    int band_rows_ = 1;
    std::vector<std::uint8_t> band_;
    bool created_ = false;
    bool uploaded_ = true;
};

}  // namespace

void releaseSiteImage(SiteImage& image, const TextureUploader& textures) {
    if (image.texture && textures.release) textures.release(image.texture);
    image = SiteImage{};
}

void syncSiteImage(SiteImage& image, const std::string& resolved_path, const TextureUploader& textures) {
    if (resolved_path == image.path) return;
    releaseSiteImage(image, textures);
    image.path = resolved_path;
    if (resolved_path.empty()) return;

    if (!textures.available()) {
        // No GL to show it on: its size, for framing, is all that is needed.
        const ImageCheck check = check_image_file(resolved_path);
        if (!check.ok()) return fail(image, check.problem, true);
        image.width_px = check.size.width_px;
        image.height_px = check.size.height_px;
        image.format = check.raster_format;
        image.crs = check.crs;
        image.crs_code = check.crs_code;
        return;
    }
    const int limit_px = std::clamp(textures.max_size_px, 64, kMaxSiteTexturePx);
    // Decoded to the texture's size as it is read, straight into the texture.
    TextureRows rows(textures);
    const DecodedImage decoded = decode_image_file(resolved_path, limit_px, rows);
    if (!decoded.check.ok()) return fail(image, decoded.check.problem, true);
    const ImageSize shown = fitted_size(decoded.check.size, limit_px);
    if (rows.failed())
        return fail(image, "could not be uploaded as a " + sizeText(shown.width_px, shown.height_px) + " px texture",
                    false);
    if (!decoded.ok()) return fail(image, decoded.decode_error, false);
    image.texture = rows.take();
    image.format = decoded.check.raster_format;
    image.crs = decoded.check.crs;
    image.crs_code = decoded.check.crs_code;
    image.width_px = decoded.check.size.width_px;
    image.height_px = decoded.check.size.height_px;
    image.texture_width_px = shown.width_px;
    image.texture_height_px = shown.height_px;
    if (shown.width_px != image.width_px || shown.height_px != image.height_px) {
        image.notice = "Image " + sizeText(image.width_px, image.height_px) + " px shown at " +
                       sizeText(shown.width_px, shown.height_px) + " px, the texture limit of " +
                       std::to_string(limit_px) + " px a side";
    }
}

}  // namespace haulpath::ui
