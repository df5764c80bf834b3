#pragma once
// The bytes of an image, in memory or in a file, read by position: the checks
// walk a file's structure without holding it, and the decoders stream it.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "haulpath/io/image_size.h"

namespace haulpath::image_io {

// What a file that is neither PNG nor JPEG, and that GDAL does not read as a
// raster, is said to be (bytes in memory are told "is not a PNG or JPEG image").
inline constexpr const char* kNotAnImageFile = "is not a PNG or JPEG image, nor a raster GDAL reads (a GeoTIFF...)";

class ByteSource {
public:
    virtual ~ByteSource() = default;
    virtual std::uint64_t size() const = 0;
    // Copies up to `n` bytes from `at`; returns how many (fewer only at the end).
    virtual std::size_t read(std::uint64_t at, std::size_t n, unsigned char* out) = 0;
};

class StringSource : public ByteSource {
public:
    explicit StringSource(const std::string& bytes) : bytes_(bytes) {}
    std::uint64_t size() const override { return bytes_.size(); }
    std::size_t read(std::uint64_t at, std::size_t n, unsigned char* out) override;

private:
    const std::string& bytes_;
};

// A file opened for reading; `error()` holds the reason when it cannot be.
class FileSource : public ByteSource {
public:
    explicit FileSource(const std::string& path);
    ~FileSource() override;
    FileSource(const FileSource&) = delete;
    FileSource& operator=(const FileSource&) = delete;

    const std::string& error() const { return error_; }
    std::uint64_t size() const override { return size_; }
    std::size_t read(std::uint64_t at, std::size_t n, unsigned char* out) override;

private:
    std::FILE* file_ = nullptr;
    std::uint64_t size_ = 0;
    std::uint64_t position_ = 0;  // where the stream stands, so a sequential read needs no seek
    std::string error_;
};

// Reads a source front to back, for the decoders' callbacks.
class Cursor {
public:
    explicit Cursor(ByteSource& source) : source_(source) {}
    std::size_t read(std::size_t n, unsigned char* out) {
        const std::size_t got = source_.read(at_, n, out);
        at_ += got;
        return got;
    }

private:
    ByteSource& source_;
    std::uint64_t at_ = 0;
};

// check_image's walk, on any source.
ImageCheck check(ByteSource& source);

}  // namespace haulpath::image_io
