#include "raster_gdal.h"

#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <vector>

namespace haulpath::raster {

namespace {

// GDAL's drivers, registered once for the process; its own messages are
// kept from standard error (the caller says what went wrong).
void register_gdal() {
    static std::once_flag once;
    std::call_once(once, [] {
        GDALAllRegister();
        CPLSetErrorHandler(CPLQuietErrorHandler);
        // GDAL keeps the blocks it reads in a cache of 5% of the memory by
        // default; a strip at a time needs far less.
        GDALSetCacheMax64(std::int64_t{64} << 20);
    });
}

// The last error GDAL raised on this thread, for a message.
std::string gdal_error(const char* otherwise) {
    const char* message = CPLGetLastErrorMsg();
    return message && *message ? std::string(message) : std::string(otherwise);
}

class Dataset {
public:
    explicit Dataset(const std::string& path) {
        register_gdal();
        CPLErrorReset();
        handle_ = GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR, nullptr,
                             nullptr, nullptr);
    }
    ~Dataset() {
        if (handle_) GDALClose(handle_);
    }
    Dataset(const Dataset&) = delete;
    Dataset& operator=(const Dataset&) = delete;

    GDALDatasetH get() const { return handle_; }
    explicit operator bool() const { return handle_ != nullptr; }

private:
    GDALDatasetH handle_ = nullptr;
};

// "GDA94 / MGA zone 50 (EPSG:28350)", from the raster's spatial reference.
std::string crs_name(GDALDatasetH dataset) {
    const OGRSpatialReferenceH srs = GDALGetSpatialRef(dataset);
    if (!srs) return "";
    const char* name = OSRGetName(srs);
    std::string text = name ? name : "";
    const char* authority = OSRGetAuthorityName(srs, nullptr);
    const char* code = OSRGetAuthorityCode(srs, nullptr);
    if (authority && code) text += (text.empty() ? "" : " (") + std::string(authority) + ":" + code + (text.empty() ? "" : ")");
    return text;
}

// Which bands give red, green, blue and alpha: a grey band (with its
// palette's colours when it has one), grey and alpha, RGB, or RGBA.
struct Bands {
    int count = 0;
    GDALRasterBandH band[4] = {nullptr, nullptr, nullptr, nullptr};
    bool alpha = false;
    GDALColorTableH palette = nullptr;
    // Each band's values taken to 0-255: v' = (v - low) * 255 / (high - low).
    double low[4] = {0, 0, 0, 0}, high[4] = {255, 255, 255, 255};
};

std::string read_bands(GDALDatasetH dataset, Bands& bands) {
    const int count = GDALGetRasterCount(dataset);
    if (count < 1) return "holds no raster band";
    const GDALRasterBandH first = GDALGetRasterBand(dataset, 1);
    const auto interp = [&](int i) { return GDALGetRasterColorInterpretation(GDALGetRasterBand(dataset, i)); };
    if (count >= 3) {
        bands.count = count >= 4 && interp(4) == GCI_AlphaBand ? 4 : 3;
        for (int i = 0; i < bands.count; ++i) bands.band[i] = GDALGetRasterBand(dataset, i + 1);
        bands.alpha = bands.count == 4;
    } else {
        bands.count = count;
        bands.band[0] = first;
        if (count == 2) bands.band[1] = GDALGetRasterBand(dataset, 2);
        bands.alpha = count == 2 && interp(2) == GCI_AlphaBand;
        if (interp(1) == GCI_PaletteIndex) bands.palette = GDALGetRasterColorTable(first);
    }
    for (int i = 0; i < bands.count; ++i) {
        const GDALDataType type = GDALGetRasterDataType(bands.band[i]);
        if (GDALDataTypeIsComplex(type)) return "holds complex values, not an image";
        if (type == GDT_Byte || bands.palette) continue;
        // Wider values (a 16-bit orthophoto, a float raster) are stretched
        // from their least to their greatest, as GIS shows them by default.
        double range[2] = {0.0, 0.0};
        if (GDALComputeRasterMinMax(bands.band[i], TRUE, range) != CE_None || !std::isfinite(range[0]) ||
            !std::isfinite(range[1]))
            return "cannot be read: " + gdal_error("its values have no range");
        bands.low[i] = range[0];
        bands.high[i] = range[1] > range[0] ? range[1] : range[0] + 1.0;
    }
    return "";
}

std::uint8_t to_byte(double v, double low, double high) {
    if (!std::isfinite(v)) return 0;
    return static_cast<std::uint8_t>(std::clamp(std::lround((v - low) * 255.0 / (high - low)), 0L, 255L));
}

// The whole image reduced to `out`, strip by strip, into `sink` row by row.
template <typename Sink>
std::string decode_into(const Bands& bands, ImageSize image, ImageSize out, Sink&& sink) {
    constexpr int kStripRows = 64;
    std::vector<double> values;
    std::vector<std::uint8_t> row(static_cast<std::size_t>(out.width_px) * 4);
    const double sy = static_cast<double>(image.height_px) / out.height_px;
    for (int y0 = 0; y0 < out.height_px; y0 += kStripRows) {
        const int rows = std::min(kStripRows, out.height_px - y0);
        const std::size_t plane = static_cast<std::size_t>(out.width_px) * static_cast<std::size_t>(rows);
        values.assign(plane * static_cast<std::size_t>(bands.count), 0.0);
        // The strip's rectangle of the image, to the fraction of a pixel.
        GDALRasterIOExtraArg extra;
        INIT_RASTERIO_EXTRA_ARG(extra);
        extra.eResampleAlg = bands.palette ? GRIORA_NearestNeighbour : GRIORA_Average;
        extra.bFloatingPointWindowValidity = TRUE;
        extra.dfXOff = 0.0;
        extra.dfYOff = y0 * sy;
        extra.dfXSize = image.width_px;
        extra.dfYSize = rows * sy;
        const int top = static_cast<int>(std::floor(extra.dfYOff));
        const int bottom = std::min(image.height_px, static_cast<int>(std::ceil(extra.dfYOff + extra.dfYSize)));
        for (int b = 0; b < bands.count; ++b) {
            const CPLErr read = GDALRasterIOEx(bands.band[b], GF_Read, 0, top, image.width_px, std::max(1, bottom - top),
                                               values.data() + plane * static_cast<std::size_t>(b), out.width_px,
                                               rows, GDT_Float64, 0, 0, &extra);
            if (read != CE_None) return "cannot be decoded: " + gdal_error("GDAL could not read its pixels");
        }
        for (int r = 0; r < rows; ++r) {
            for (int x = 0; x < out.width_px; ++x) {
                const std::size_t at = static_cast<std::size_t>(r) * static_cast<std::size_t>(out.width_px) +
                                       static_cast<std::size_t>(x);
                std::uint8_t* px = &row[static_cast<std::size_t>(x) * 4];
                const auto value = [&](int b) { return values[plane * static_cast<std::size_t>(b) + at]; };
                if (bands.palette) {
                    const GDALColorEntry* entry =
                        GDALGetColorEntry(bands.palette, static_cast<int>(std::clamp(value(0), 0.0, 65535.0)));
                    px[0] = entry ? static_cast<std::uint8_t>(entry->c1) : 0;
                    px[1] = entry ? static_cast<std::uint8_t>(entry->c2) : 0;
                    px[2] = entry ? static_cast<std::uint8_t>(entry->c3) : 0;
                    px[3] = entry ? static_cast<std::uint8_t>(entry->c4) : 255;
                } else if (bands.count >= 3) {
                    for (int c = 0; c < 3; ++c) px[c] = to_byte(value(c), bands.low[c], bands.high[c]);
                    px[3] = bands.alpha ? to_byte(value(3), bands.low[3], bands.high[3]) : 255;
                } else {
                    const std::uint8_t grey = to_byte(value(0), bands.low[0], bands.high[0]);
                    px[0] = px[1] = px[2] = grey;
                    px[3] = bands.alpha ? to_byte(value(1), bands.low[1], bands.high[1]) : 255;
                }
            }
            sink(y0 + r, row.data());
        }
    }
    return "";
}

}  // namespace

std::optional<ImageCheck> check_raster_file(const std::string& path) {
    const Dataset dataset(path);
    if (!dataset) return std::nullopt;
    ImageCheck check;
    check.format = ImageFormat::Raster;
    const GDALDriverH driver = GDALGetDatasetDriver(dataset.get());
    check.raster_format = driver ? GDALGetDriverLongName(driver) : "raster";
    const int width_px = GDALGetRasterXSize(dataset.get()), height_px = GDALGetRasterYSize(dataset.get());
    if (width_px > kMaxImageSidePx || height_px > kMaxImageSidePx ||
        static_cast<std::int64_t>(width_px) * height_px > kMaxImagePixels) {
        check.problem = "is " + std::to_string(width_px) + " x " + std::to_string(height_px) + " pixels; at most " +
                        std::to_string(kMaxImageSidePx) + " a side and " + std::to_string(kMaxImagePixels) + " in all";
        return check;
    }
    if (width_px < 1 || height_px < 1) {
        check.problem = "holds no pixels";
        return check;
    }
    check.size = {width_px, height_px};
    Bands bands;
    check.problem = read_bands(dataset.get(), bands);
    check.crs = crs_name(dataset.get());
    if (const OGRSpatialReferenceH srs = GDALGetSpatialRef(dataset.get())) {
        const char* authority = OSRGetAuthorityName(srs, nullptr);
        const char* code = OSRGetAuthorityCode(srs, nullptr);
        if (authority && code) check.crs_code = std::string(authority) + ":" + code;
    }
    return check;
}

DecodedImage decode_raster_file(const std::string& path, int max_side_px, ImageRows* rows) {
    DecodedImage decoded;
    const Dataset dataset(path);
    if (!dataset) {
        decoded.check.problem = "cannot be read: " + gdal_error("GDAL cannot open it");
        return decoded;
    }
    const std::optional<ImageCheck> check = check_raster_file(path);
    if (!check) {
        decoded.check.problem = "cannot be read: " + gdal_error("GDAL cannot open it");
        return decoded;
    }
    decoded.check = *check;
    if (!decoded.check.ok()) return decoded;
    Bands bands;
    if (const std::string problem = read_bands(dataset.get(), bands); !problem.empty()) {
        decoded.check.problem = problem;
        return decoded;
    }
    const ImageSize out = fitted_size(decoded.check.size, max_side_px);
    const bool opaque = !bands.alpha && !bands.palette;
    if (rows) {
        if (!rows->begin(out, opaque)) {
            decoded.decode_error = "cannot be decoded: the rows were not taken";
            return decoded;
        }
        decoded.decode_error =
            decode_into(bands, decoded.check.size, out, [&](int y, const std::uint8_t* rgba) {
                rows->row(y, rgba);
            });
        return decoded;
    }
    RgbaImage& image = decoded.pixels;
    image.width_px = out.width_px;
    image.height_px = out.height_px;
    image.rgba.assign(static_cast<std::size_t>(out.width_px) * static_cast<std::size_t>(out.height_px) * 4, 0);
    decoded.decode_error =
        decode_into(bands, decoded.check.size, out, [&](int y, const std::uint8_t* rgba) {
            std::copy(rgba, rgba + static_cast<std::size_t>(out.width_px) * 4,
                      image.rgba.begin() + static_cast<std::ptrdiff_t>(y) * out.width_px * 4);
        });
    if (!decoded.decode_error.empty()) {
        image = RgbaImage{};
        return decoded;
    }
    image.opaque = true;
    for (std::size_t i = 3; i < image.rgba.size(); i += 4)
        if (image.rgba[i] != 255) {
            image.opaque = false;
            break;
        }
    return decoded;
}

std::optional<Geotransform> raster_geotransform(const std::string& path) {
    const Dataset dataset(path);
    if (!dataset) return std::nullopt;
    Geotransform transform;
    if (GDALGetGeoTransform(dataset.get(), transform.g) != CE_None) return std::nullopt;
    if (const OGRSpatialReferenceH srs = GDALGetSpatialRef(dataset.get())) {
        transform.crs = crs_name(dataset.get());
        transform.geographic = OSRIsGeographic(srs) != 0;
        if (OSRIsProjected(srs)) transform.metres_per_unit = OSRGetLinearUnits(srs, nullptr);
    }
    return transform;
}

}  // namespace haulpath::raster
