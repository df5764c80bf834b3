#pragma once
// Writing a file so that a crash, a full disk or a failed write never leaves it
// half-written: a temporary file beside it, flushed to disk, renamed over it.
#include <stdexcept>
#include <string>

namespace haulpath {

class FileWriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Replaces `path` with `text`. On failure nothing at `path` changes, no
// temporary file is left behind, and the error reads "PATH: cannot VERB: reason"
// (VERB "save" for projects, "write" for exports). The file keeps the mode it
// had, or gets what the umask grants when it is new.
void write_file_atomically(const std::string& path, const std::string& text, const std::string& verb);

}  // namespace haulpath
