#pragma once
// Where a project's site image is: the project stores its path relative to the
// project file's folder when it can (so a copied folder keeps working), and
// every reader resolves it here, in one way.
#include <string>

namespace haulpath {

// The folder of a project file: "." for a bare file name, "" for no file.
std::string project_directory(const std::string& project_path);

// The image path as a program opens it: `image` itself when absolute or when
// there is no project folder, else joined to `project_dir`. "" stays "".
std::string resolve_image_path(const std::string& image, const std::string& project_dir);

// How a project in `project_dir` ("" when untitled) stores the image at
// `image_path`: relative to the folder when there is one, else absolute.
std::string image_path_for_project(const std::string& image_path, const std::string& project_dir);

}  // namespace haulpath
