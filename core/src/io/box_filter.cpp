#include "box_filter.h"

#include <algorithm>
#include <cmath>

namespace haulpath::image_io {

namespace {

std::uint8_t to_byte(double value) { return static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L)); }

}  // namespace

BoxFilter::BoxFilter(ImageSize image, int source_width, double column_px, ImageSize out, bool opaque,
                     ImageRows* rows)
    : image_(image),
      out_(out),
      row_px_(static_cast<double>(image.height_px) / out.height_px),
      opaque_(opaque),
      identity_(source_width == out.width_px && out.width_px == image.width_px && out.height_px == image.height_px &&
                column_px == 1.0),
      rows_(rows) {
    result_.width_px = out.width_px;
    result_.height_px = out.height_px;
    result_.opaque = opaque;
    // Reserved, not filled: memory is taken as rows are written, so a file that
    // fails half way has cost only what was decoded.
    if (!rows_) result_.rgba.reserve(static_cast<std::size_t>(out.width_px) * out.height_px * 4);
    out_row_.resize(static_cast<std::size_t>(out.width_px) * 4);
    if (identity_) return;
    const double out_column_px = static_cast<double>(image.width_px) / out.width_px;
    middle_weight_ = static_cast<float>(column_px);
    first_.assign(static_cast<std::size_t>(out.width_px), -1);
    last_.assign(first_.size(), -1);
    first_weight_.assign(first_.size(), 0.0f);
    last_weight_.assign(first_.size(), 0.0f);
    column_weight_.assign(first_.size(), 0.0);
    // Each source column's overlap with the output columns it falls in (at
    // most two, as no source column is wider than an output one).
    const auto take = [&](int o, int i, double weight) {
        if (!(weight > 0.0)) return;
        const std::size_t k = static_cast<std::size_t>(o);
        if (first_[k] < 0) {
            first_[k] = i;
            first_weight_[k] = static_cast<float>(weight);
        }
        last_[k] = i;
        last_weight_[k] = static_cast<float>(weight);
    };
    for (int i = 0; i < source_width; ++i) {
        const double a = std::min(i * column_px, static_cast<double>(image.width_px));
        const double b = std::min((i + 1) * column_px, static_cast<double>(image.width_px));
        const int o = std::min(static_cast<int>(a / out_column_px), out.width_px - 1);
        const double boundary = (o + 1) * out_column_px;
        take(o, i, std::min(b, boundary) - a);
        if (o + 1 < out.width_px) take(o + 1, i, b - boundary);
    }
    // The weights as the filter applies them, summed: each mean's divisor.
    for (std::size_t k = 0; k < first_.size(); ++k) {
        if (first_[k] < 0) continue;
        const int middle = std::max(0, last_[k] - first_[k] - 1);
        column_weight_[k] = first_weight_[k] + (last_[k] > first_[k] ? last_weight_[k] : 0.0f) +
                            static_cast<double>(middle_weight_) * middle;
    }
}

void BoxFilter::emit(int index, const std::uint8_t* rgba) {
    const std::size_t row_bytes = static_cast<std::size_t>(out_.width_px) * 4;
    if (index < rows_emitted_ || index >= out_.height_px) return;
    if (rows_) {
        // A row no source row reached (never, with rows that tile the image) is clear.
        if (rows_emitted_ < index) {
            const std::vector<std::uint8_t> clear(row_bytes, 0);
            for (int y = rows_emitted_; y < index; ++y) rows_->row(y, clear.data());
        }
        rows_->row(index, rgba);
    } else {
        result_.rgba.resize(static_cast<std::size_t>(index) * row_bytes, 0);
        result_.rgba.insert(result_.rgba.end(), rgba, rgba + row_bytes);
    }
    rows_emitted_ = index + 1;
}

void BoxFilter::add_row(const std::uint8_t* rgba, double y0_px, double y1_px) {
    if (identity_) {
        emit(static_cast<int>(y0_px), rgba);
        return;
    }
    y1_px = std::min(y1_px, static_cast<double>(image_.height_px));
    if (!(y1_px > y0_px)) return;
    // Rows that end where this one starts are done.
    while (!open_.empty() && (open_.front().index + 1) * row_px_ <= y0_px) {
        close(open_.front());
        open_.pop_front();
    }

    // The output rows this source row falls in, and its share of each.
    shares_.clear();
    const int first_row = std::min(static_cast<int>(y0_px / row_px_), out_.height_px - 1);
    for (int r = first_row; r < out_.height_px && r * row_px_ < y1_px; ++r) {
        const double overlap = std::min(y1_px, (r + 1) * row_px_) - std::max(y0_px, r * row_px_);
        if (!(overlap > 0.0)) continue;
        if (open_.empty() || open_.back().index < r)
            open_.push_back(OpenRow{r, 0.0, std::vector<float>(static_cast<std::size_t>(out_.width_px) * 4, 0.0f)});
        for (OpenRow& row : open_) {
            if (row.index != r) continue;
            row.weight += overlap;
            shares_.push_back({row.sums.data(), static_cast<float>(overlap)});
        }
    }

    // Across: each output column sums its middle source columns whole (in
    // integers) and weighs its first and last by their overlap; the sums go
    // straight into the rows they share.
    for (std::size_t k = 0, n = first_.size(); k < n; ++k) {
        const int first = first_[k], last = last_[k];
        if (first < 0) continue;
        const std::uint8_t* p = rgba + 4 * static_cast<std::size_t>(first);
        const std::uint8_t* q = rgba + 4 * static_cast<std::size_t>(last);
        const float wf = first_weight_[k], wl = last > first ? last_weight_[k] : 0.0f;
        float v[4];
        if (opaque_) {
            std::uint32_t r = 0, g = 0, b = 0;
            for (const std::uint8_t* m = p + 4; m < q; m += 4) {
                r += m[0];
                g += m[1];
                b += m[2];
            }
            v[0] = wf * p[0] + wl * q[0] + middle_weight_ * static_cast<float>(r);
            v[1] = wf * p[1] + wl * q[1] + middle_weight_ * static_cast<float>(g);
            v[2] = wf * p[2] + wl * q[2] + middle_weight_ * static_cast<float>(b);
            v[3] = 0.0f;
        } else {
            // Premultiplied, so a transparent pixel's colour does not bleed.
            std::uint32_t r = 0, g = 0, b = 0, a = 0;
            for (const std::uint8_t* m = p + 4; m < q; m += 4) {
                r += std::uint32_t(m[0]) * m[3];
                g += std::uint32_t(m[1]) * m[3];
                b += std::uint32_t(m[2]) * m[3];
                a += m[3];
            }
            const float af = wf * p[3], al = wl * q[3];
            v[0] = af * p[0] + al * q[0] + middle_weight_ * static_cast<float>(r);
            v[1] = af * p[1] + al * q[1] + middle_weight_ * static_cast<float>(g);
            v[2] = af * p[2] + al * q[2] + middle_weight_ * static_cast<float>(b);
            v[3] = af + al + middle_weight_ * static_cast<float>(a);
        }
        for (const Share& share : shares_) {
            float* acc = share.sums + 4 * k;
            for (int c = 0; c < 4; ++c) acc[c] += share.weight * v[c];
        }
    }
}

void BoxFilter::close(const OpenRow& row) {
    std::fill(out_row_.begin(), out_row_.end(), std::uint8_t{0});
    std::uint8_t* out = out_row_.data();
    for (int o = 0; o < out_.width_px; ++o, out += 4) {
        const float* s = &row.sums[static_cast<std::size_t>(o) * 4];
        const double area = column_weight_[static_cast<std::size_t>(o)] * row.weight;
        if (!(area > 0.0)) continue;
        if (opaque_) {
            out[0] = to_byte(s[0] / area);
            out[1] = to_byte(s[1] / area);
            out[2] = to_byte(s[2] / area);
            out[3] = 255;
        } else {
            const double alpha = s[3];
            out[3] = to_byte(alpha / area);
            if (alpha > 0.0) {
                out[0] = to_byte(s[0] / alpha);
                out[1] = to_byte(s[1] / alpha);
                out[2] = to_byte(s[2] / alpha);
            }
        }
    }
    emit(row.index, out_row_.data());
}

RgbaImage BoxFilter::finish() {
    for (const OpenRow& row : open_) close(row);
    open_.clear();
    if (rows_) {
        std::fill(out_row_.begin(), out_row_.end(), std::uint8_t{0});
        while (rows_emitted_ < out_.height_px) emit(rows_emitted_, out_row_.data());
        return RgbaImage{};
    }
    result_.rgba.resize(static_cast<std::size_t>(out_.width_px) * out_.height_px * 4, 0);
    return std::move(result_);
}

}  // namespace haulpath::image_io
