#pragma once
// Box-filters an image's rows into a smaller image as they arrive: each output
// pixel is the area-weighted mean of the part of the image it covers, so the
// result spans exactly the image's rectangle. Holds the output and the few
// output rows still open, never the image.
#include <cstdint>
#include <deque>
#include <vector>

#include "haulpath/io/image_pixels.h"

namespace haulpath::image_io {

class BoxFilter {
public:
    // Source rows are `source_width` pixels of RGBA, each column covering
    // `column_px` of the image's pixels (more than 1 when the decoder has
    // already scaled it; the last column is cut at the image's edge). `out`
    // is at most the image's size on each side; `opaque` skips the alpha.
    // With `rows`, each output row goes there as it is finished and none is kept.
    BoxFilter(ImageSize image, int source_width, double column_px, ImageSize out, bool opaque,
              ImageRows* rows = nullptr);

    // A source row covering image rows [y0_px, y1_px); rows come top to bottom.
    void add_row(const std::uint8_t* rgba, double y0_px, double y1_px);
    // Closes the rows still open and hands the image over (empty with `rows`).
    RgbaImage finish();

private:
    struct OpenRow {
        int index = 0;
        double weight = 0.0;
        std::vector<float> sums;  // premultiplied by alpha unless opaque
    };
    void close(const OpenRow& row);
    // Appends output row `index`: rows are written in order, once each.
    void emit(int index, const std::uint8_t* rgba);

    ImageSize image_;
    ImageSize out_;
    double row_px_;  // image rows per output row
    bool opaque_;
    bool identity_;  // one source pixel per output pixel: copied as it is
    // Output column k takes source columns first_[k] to last_[k]: the first
    // and last by their overlap, those between by middle_weight_ (a source
    // column's width in image pixels). -1 for none.
    std::vector<int> first_, last_;
    std::vector<float> first_weight_, last_weight_;
    float middle_weight_ = 1.0f;
    std::vector<double> column_weight_;  // per output column, the sum of its weights
    struct Share {
        float* sums;   // of an open row
        float weight;  // the part of it the current source row covers
    };
    std::vector<Share> shares_;
    std::vector<std::uint8_t> out_row_;  // an output row as it is closed
    int rows_emitted_ = 0;
    ImageRows* rows_;
    std::deque<OpenRow> open_;
    RgbaImage result_;
};

}  // namespace haulpath::image_io
