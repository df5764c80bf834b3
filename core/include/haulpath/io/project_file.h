#pragma once
// The project file (JSON, format version 1): read, validated and written by core.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "haulpath/scene/scene.h"

namespace haulpath {

constexpr int kProjectFormatVersion = 1;

// A project file is at most this large, and its JSON nested at most this deep:
// the largest project the other limits allow (scene/limits.h) fits many times
// over, while a runaway file is refused before it is parsed.
constexpr std::size_t kMaxProjectFileBytes = 16u << 20;
constexpr int kMaxJsonDepth = 64;

// Bad input, with a message of the form "FILE: /json/pointer: problem".
class ProjectError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct LoadedProject {
    Scene scene;
    std::vector<std::string> warnings;  // e.g. a missing site image, unknown keys
};

// `file_label` names the file in messages; `base_dir` resolves the image path.
LoadedProject parse_project(const std::string& json_text, const std::string& file_label,
                            const std::string& base_dir);
LoadedProject load_project(const std::string& path);

std::string serialize_project(const Scene& scene);
// Atomic: writes a temporary file beside `path`, flushes it, renames it over `path`.
void save_project(const Scene& scene, const std::string& path);

}  // namespace haulpath
