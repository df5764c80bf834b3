#pragma once
// What the app remembers between runs, as a plain struct, in
// $XDG_CONFIG_HOME/haulpath/settings.txt (or ~/.config/haulpath/).
#include <string>
#include <vector>

namespace haulpath::ui {

struct Settings {
    int window_width_px = 1600;
    int window_height_px = 1000;
    std::vector<std::string> recent_files;  // most recent first
    bool show_grid = true;
    bool show_arrows = true;
    bool show_route_numbers = false;        // also shown whenever two routes share a colour
    int variant_shown = 2;                  // VariantShown as a number
    // The panels' sizes as the user dragged their borders; 0: the default for
    // the window's size (computeLayout). Each is clamped to the window.
    int side_panel_width_px = 0;
    int bottom_panel_height_px = 0;
    int results_width_px = 0;
};

constexpr std::size_t kMaxRecentFiles = 8;

// The folder, created if missing; "" when neither variable is set.
std::string configDirectory();

Settings loadSettings(const std::string& config_dir);
// Written atomically. Returns false, with the reason in `error` when given,
// when the file cannot be written: settings are a convenience, so callers
// report it and carry on.
bool saveSettings(const Settings& settings, const std::string& config_dir, std::string* error = nullptr);

// Puts `path` first among the recent files, by its canonical path (the
// demo reached as ./assets/demo/demo.json or through a link is listed once).
void addRecentFile(Settings& settings, const std::string& path);
// The form recent files are kept in: absolute, links and ".." resolved as far
// as the file exists; `path` as given when even that fails.
std::string canonicalRecentPath(const std::string& path);
// Drops the recent files that are no longer there; returns how many.
std::size_t removeMissingRecentFiles(Settings& settings);

}  // namespace haulpath::ui
