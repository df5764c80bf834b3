#pragma once
// A whole file read into memory, refused as soon as it passes the most its
// kind may be, so that no input costs more than that to read. The project
// reader and the drawing reader share it, and so say the same of the same
// problem.
#include <cstddef>
#include <optional>
#include <string>

namespace haulpath {

// "PATH: larger than 64 MiB, the most a project file may be", for `what` "a
// project file".
std::string too_large_message(const std::string& label, std::size_t max_bytes, const std::string& what);

// The text of `path`, or, in `error`, why not: "PATH: cannot open file:
// REASON", the too-large message, or "PATH: cannot read file: REASON".
std::optional<std::string> read_bounded_file(const std::string& path, std::size_t max_bytes, const std::string& what,
                                             std::string& error);

}  // namespace haulpath
