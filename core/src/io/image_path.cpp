#include "haulpath/io/image_path.h"

#include <filesystem>

namespace haulpath {

namespace fs = std::filesystem;

std::string project_directory(const std::string& project_path) {
    if (project_path.empty()) return "";
    const std::string dir = fs::path(project_path).parent_path().string();
    return dir.empty() ? "." : dir;
}

std::string resolve_image_path(const std::string& image, const std::string& project_dir) {
    if (image.empty()) return "";
    if (fs::path(image).is_absolute() || project_dir.empty()) return image;
    return (fs::path(project_dir) / image).string();
}

std::string image_path_for_project(const std::string& image_path, const std::string& project_dir) {
    const fs::path image = fs::absolute(image_path).lexically_normal();
    if (project_dir.empty()) return image.string();
    const fs::path relative = image.lexically_relative(fs::absolute(project_dir).lexically_normal());
    return relative.empty() ? image.string() : relative.string();
}

}  // namespace haulpath
