#pragma once
// A site image's pixels, decoded straight to the size they are shown at: the
// file is read row by row (JPEGs already scaled by libjpeg's DCT) and each row
// box-filtered into the result as it arrives, so memory is bounded by the
// result whatever the image's size. Encoded again as PNG or JPEG for reports.
#include <cstdint>
#include <string>
#include <vector>

#include "haulpath/io/image_size.h"

namespace haulpath {

struct RgbaImage {
    int width_px = 0;
    int height_px = 0;
    std::vector<std::uint8_t> rgba;  // width_px * height_px * 4 bytes, rows top to bottom
    bool opaque = true;              // every alpha is 255
};

// The size an image of `size` is shown at within `max_side_px` a side: itself
// when it fits, else scaled to fit (the longer side exactly `max_side_px`, the
// other rounded, at least 1 px).
ImageSize fitted_size(ImageSize size, int max_side_px);

struct DecodedImage {
    // The file's format and full size, which place it in the world; or what
    // is wrong with it.
    ImageCheck check;
    // "cannot be decoded: REASON" when the file passed its check and its data
    // still could not be read.
    std::string decode_error;
    // fitted_size(check.size, max_side_px), covering the whole image: pixel
    // (x, y) is the mean of the image's rectangle [x, x + 1) * width_px /
    // pixels.width_px by the same in y. Empty unless ok().
    RgbaImage pixels;

    bool ok() const { return check.ok() && decode_error.empty(); }
    const std::string& problem() const { return check.ok() ? decode_error : check.problem; }
};

DecodedImage decode_image(const std::string& bytes, int max_side_px);
DecodedImage decode_image_file(const std::string& path, int max_side_px);

// Takes a decoded image's rows as they are finished, so a caller that copies
// them elsewhere (a GPU texture) never holds the whole image either.
class ImageRows {
public:
    virtual ~ImageRows() = default;
    // Once, before any row: the size they come at and whether all are opaque.
    // False stops the decoding (the result's decode_error then says so).
    virtual bool begin(ImageSize size, bool opaque) = 0;
    // Every row once, top to bottom: size.width_px * 4 bytes of RGBA.
    virtual void row(int y, const std::uint8_t* rgba) = 0;
};

// As decode_image_file, the rows handed to `rows` instead of kept: the
// result's pixels stay empty.
DecodedImage decode_image_file(const std::string& path, int max_side_px, ImageRows& rows);

// PNG (RGB when opaque, else RGBA) and baseline JPEG (alpha dropped) bytes;
// "" when the encoder fails. The same pixels always give the same bytes.
std::string encode_png(const RgbaImage& image);
std::string encode_jpeg(const RgbaImage& image, int quality);

}  // namespace haulpath
