#include "haulpath/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace haulpath {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& verb, int error_number) {
    throw FileWriteError(path + ": cannot " + verb + ": " + std::strerror(error_number));
}

// mkstemp creates the file private (0600). Give the saved project the mode the
// file already had, or, for a new file, what the umask grants.
mode_t saved_file_mode(const std::string& path) {
    struct stat existing {};
    if (::stat(path.c_str(), &existing) == 0) return existing.st_mode & 07777;
    const mode_t mask = ::umask(0);  // the only way to read the umask: set and restore at once
    ::umask(mask);
    return 0666 & ~mask;
}

// Owns the temporary file of a save until it has been renamed over the target,
// and removes it on every failure.
class TempFile {
public:
    TempFile(std::string target, std::string verb)
        : target_(std::move(target)), verb_(std::move(verb)), path_(target_ + ".tmp-XXXXXX") {
        fd_ = ::mkstemp(path_.data());
        if (fd_ < 0) fail(target_, verb_, errno);
    }

    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;

    ~TempFile() {
        if (fd_ >= 0) ::close(fd_);
        if (!renamed_) ::unlink(path_.c_str());
    }

    void write_all(const std::string& text) {
        std::size_t written = 0;
        while (written < text.size()) {
            const ssize_t count = ::write(fd_, text.data() + written, text.size() - written);
            if (count < 0 && errno == EINTR) continue;
            if (count < 0) fail(target_, verb_, errno);
            written += static_cast<std::size_t>(count);
        }
    }

    // Best effort: a file system without modes still gets the data.
    void set_mode(mode_t mode) { (void)::fchmod(fd_, mode); }

    // write() has no user-space buffer to flush; fsync puts the bytes on disk
    // before the rename makes them the project.
    void sync_and_close() {
        if (::fsync(fd_) != 0) fail(target_, verb_, errno);
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) fail(target_, verb_, errno);
    }

    void rename_over_target() {
        if (::rename(path_.c_str(), target_.c_str()) != 0) fail(target_, verb_, errno);
        renamed_ = true;
    }

private:
    std::string target_;
    std::string verb_;
    std::string path_;
    int fd_ = -1;
    bool renamed_ = false;
};

// Makes the rename itself durable. Best effort: the data is already on disk.
void sync_directory_of(const std::string& path) {
    std::string directory = std::filesystem::path(path).parent_path().string();
    if (directory.empty()) directory = ".";
    const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd < 0) return;
    (void)::fsync(fd);
    ::close(fd);
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text, const std::string& verb) {
    TempFile temp(path, verb);
    temp.write_all(text);
    temp.set_mode(saved_file_mode(path));
    temp.sync_and_close();
    temp.rename_over_target();
    sync_directory_of(path);
}

}  // namespace haulpath
