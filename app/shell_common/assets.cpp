#include "assets.h"

#include <filesystem>

namespace haulpath::shell {

std::string demoProjectPath() {
    namespace fs = std::filesystem;
    const fs::path relative = fs::path("assets") / "demo" / "demo.json";
    std::error_code error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", error);
    if (!error) {
        // build-dir/app/haulpath: the checkout is two levels above the build dir's app/.
        for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path()) {
            if (fs::exists(dir / relative, error)) return (dir / relative).string();
        }
    }
    const fs::path source = fs::path(HAULPATH_SOURCE_DIR) / relative;
    if (fs::exists(source, error)) return source.string();
    return "";
}

std::string cliPath() {
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", error);
    if (error) return "";
    const fs::path cli = exe.parent_path() / "haulpath-cli";
    return fs::exists(cli, error) ? cli.string() : "";
}

}  // namespace haulpath::shell
