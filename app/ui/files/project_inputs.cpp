#include "files/project_inputs.h"

#include "haulpath/io/atomic_file.h"
#include "haulpath/io/image_path.h"

namespace haulpath::ui {

std::vector<KeptFile> projectInputs(const AppState& state, BrowsePurpose purpose) {
    std::vector<KeptFile> inputs;
    if (!state.doc.path.empty() && purpose != BrowsePurpose::SaveProject)
        inputs.push_back({state.doc.path, "the project file"});
    const std::string image = resolve_image_path(state.doc.scene().site.image, project_directory(state.doc.path));
    if (!image.empty()) inputs.push_back({image, "the project's site image"});
    for (const std::string& drawing : state.files.imported_drawings)
        inputs.push_back({drawing, "a drawing imported into the project"});
    return inputs;
}

std::string inputAt(const AppState& state, BrowsePurpose purpose, const std::string& path) {
    for (const KeptFile& input : projectInputs(state, purpose))
        if (same_file(path, input.path)) return input.what;
    return "";
}

}  // namespace haulpath::ui
