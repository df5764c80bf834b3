#include "haulpath/io/bounded_file.h"

#include <cerrno>
#include <cstdio>
#include <memory>
#include <system_error>

namespace haulpath {

namespace {

struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};

std::string system_message(int error_number) { return std::generic_category().message(error_number); }

}  // namespace

std::string too_large_message(const std::string& label, std::size_t max_bytes, const std::string& what) {
    return label + ": larger than " + std::to_string(max_bytes >> 20) + " MiB, the most " + what + " may be";
}

std::optional<std::string> read_bounded_file(const std::string& path, std::size_t max_bytes, const std::string& what,
                                             std::string& error) {
    const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file) {
        error = path + ": cannot open file: " + system_message(errno);
        return std::nullopt;
    }
    std::string text;
    char buffer[1 << 16];
    std::size_t count = 0;
    while ((count = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        text.append(buffer, count);
        if (text.size() > max_bytes) {
            error = too_large_message(path, max_bytes, what);
            return std::nullopt;
        }
    }
    if (std::ferror(file.get())) {
        error = path + ": cannot read file: " + system_message(errno);
        return std::nullopt;
    }
    return text;
}

}  // namespace haulpath
