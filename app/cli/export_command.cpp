// haulpath-cli export: the results as CSV and JSON, the layout as DXF and GeoJSON, each written atomically.
#include "cli/commands.h"

#include <filesystem>
#include <string>
#include <vector>

#include "haulpath/io/atomic_file.h"
#include "haulpath/io/image_path.h"
#include "haulpath/io/image_size.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/dxf_export.h"
#include "haulpath/report/geojson_export.h"
#include "haulpath/report/results_csv.h"
#include "haulpath/report/results_json.h"
#include "haulpath/decision/decision.h"
#include "haulpath/scene/solve.h"

namespace haulpath::cli {

namespace {

// The site's grid as its site image names it ("EPSG:7850"), for GIS; empty
// when the image names none or there is no image.
std::string grid_code(const haulpath::Scene& scene, const std::string& project_file) {
    const std::string image =
        haulpath::resolve_image_path(scene.site.image, std::filesystem::path(project_file).parent_path().string());
    if (image.empty()) return "";
    return haulpath::check_image_file(image).crs_code;
}

}  // namespace

int run_export(const Args& args, Streams io) {
    const ParsedArgs parsed =
        parse_args(args, {{"--csv", true}, {"--dxf", true}, {"--json", true}, {"--geojson", true}});
    if (print_command_help(parsed, "export", io)) return kExitOk;
    const std::string& file = single_positional(parsed, "export", "FILE");
    if (parsed.options.empty()) throw UsageError("export: give at least one of --csv, --dxf, --geojson, --json");
    for (const auto& [option, path] : parsed.options)
        if (path.empty()) throw UsageError("option '" + option + "' needs a file name");
    for (auto first = parsed.options.begin(); first != parsed.options.end(); ++first)
        for (auto second = std::next(first); second != parsed.options.end(); ++second)
            if (haulpath::same_file(first->second, second->second))
                throw UsageError("export: " + first->first + " " + first->second + " and " + second->first + " " +
                                 second->second + " are the same file");
    for (const auto& entry : parsed.options) check_not_project(entry.second, file);

    const haulpath::LoadedProject project = haulpath::load_project(file);
    for (const std::string& warning : project.warnings) io.err << "warning: " << warning << '\n';
    const haulpath::Solution solution = haulpath::solve(project.scene);
    // The envelopes once, for the decision's ground and the DXF.
    const std::vector<haulpath::RouteEnvelopes> envelopes = haulpath::route_envelopes(project.scene, solution);
    const haulpath::Decision decision = haulpath::decide(project.scene, solution, &envelopes);
    // All the outputs or none of them: a failure leaves every file as it was.
    std::vector<haulpath::FileToWrite> outputs;
    for (const auto& [option, path] : parsed.options) {
        std::string text;
        if (option == "--csv") text = haulpath::report_csv(solution, &decision);
        if (option == "--json") text = haulpath::report_json(solution, &decision);
        if (option == "--dxf") text = haulpath::export_dxf(project.scene, solution, &envelopes);
        if (option == "--geojson") text = haulpath::export_geojson(project.scene, solution, grid_code(project.scene, file));
        outputs.push_back({path, std::move(text)});
    }
    haulpath::write_files_atomically(outputs, "write");
    for (const haulpath::FileToWrite& output : outputs) io.err << "wrote " << output.path << '\n';
    return kExitOk;
}

}  // namespace haulpath::cli
