#include "document/settings.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "haulpath/io/atomic_file.h"

namespace haulpath::ui {

namespace {

constexpr const char* kFileName = "settings.txt";

bool parseBool(const std::string& text) { return text == "1" || text == "true"; }

}  // namespace

std::string configDirectory() {
    std::string base;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) {
        base = xdg;
    } else if (const char* home = std::getenv("HOME"); home && *home) {
        base = std::string(home) + "/.config";
    } else {
        return "";
    }
    const std::string dir = base + "/haulpath";
    std::error_code ignored;
    std::filesystem::create_directories(dir, ignored);
    return dir;
}

Settings loadSettings(const std::string& config_dir) {
    Settings settings;
    if (config_dir.empty()) return settings;
    std::ifstream in(config_dir + "/" + kFileName);
    std::string line;
    while (std::getline(in, line)) {
        const auto eq = line.find('=');
        if (eq == std::string::npos) continue;
        const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
        try {
            if (key == "window_width_px") settings.window_width_px = std::max(400, std::stoi(value));
            if (key == "window_height_px") settings.window_height_px = std::max(300, std::stoi(value));
            if (key == "variant_shown") settings.variant_shown = std::clamp(std::stoi(value), 0, 2);
            // Any size is clamped to the window when used; here only to something sane.
            const auto panel_px = [&] { return std::clamp(std::stoi(value), 0, 100000); };
            if (key == "side_panel_width_px") settings.side_panel_width_px = panel_px();
            if (key == "bottom_panel_height_px") settings.bottom_panel_height_px = panel_px();
            if (key == "results_width_px") settings.results_width_px = panel_px();
        } catch (const std::exception&) {
            // A damaged line keeps its default: settings must never stop the app.
        }
        if (key == "show_grid") settings.show_grid = parseBool(value);
        if (key == "show_arrows") settings.show_arrows = parseBool(value);
        if (key == "show_route_numbers") settings.show_route_numbers = parseBool(value);
        // Lists from before canonical paths may name one file twice.
        if (key == "recent" && !value.empty() && settings.recent_files.size() < kMaxRecentFiles) {
            const std::string file = canonicalRecentPath(value);
            if (std::find(settings.recent_files.begin(), settings.recent_files.end(), file) ==
                settings.recent_files.end())
                settings.recent_files.push_back(file);
        }
    }
    return settings;
}

bool saveSettings(const Settings& settings, const std::string& config_dir, std::string* error) {
    if (config_dir.empty()) {
        if (error) *error = "no config folder ($XDG_CONFIG_HOME or $HOME)";
        return false;
    }
    std::ostringstream text;
    text << "window_width_px=" << settings.window_width_px << "\n"
         << "window_height_px=" << settings.window_height_px << "\n"
         << "variant_shown=" << settings.variant_shown << "\n"
         << "show_grid=" << (settings.show_grid ? 1 : 0) << "\n"
         << "show_arrows=" << (settings.show_arrows ? 1 : 0) << "\n"
         << "show_route_numbers=" << (settings.show_route_numbers ? 1 : 0) << "\n"
         << "side_panel_width_px=" << settings.side_panel_width_px << "\n"
         << "bottom_panel_height_px=" << settings.bottom_panel_height_px << "\n"
         << "results_width_px=" << settings.results_width_px << "\n";
    for (const auto& file : settings.recent_files) text << "recent=" << file << "\n";
    try {
        write_file_atomically(config_dir + "/" + kFileName, text.str(), "write");
    } catch (const std::exception& failure) {
        if (error) *error = failure.what();
        return false;
    }
    return true;
}

std::string canonicalRecentPath(const std::string& path) {
    std::error_code error;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
    return error || canonical.empty() ? path : canonical.string();
}

void addRecentFile(Settings& settings, const std::string& path) {
    const std::string canonical = canonicalRecentPath(path);
    auto& files = settings.recent_files;
    files.erase(std::remove(files.begin(), files.end(), canonical), files.end());
    files.insert(files.begin(), canonical);
    if (files.size() > kMaxRecentFiles) files.resize(kMaxRecentFiles);
}

std::size_t removeMissingRecentFiles(Settings& settings) {
    auto& files = settings.recent_files;
    const std::size_t before = files.size();
    files.erase(std::remove_if(files.begin(), files.end(),
                               [](const std::string& file) {
                                   std::error_code error;
                                   return !std::filesystem::is_regular_file(file, error);
                               }),
                files.end());
    return before - files.size();
}

}  // namespace haulpath::ui
