// haulpath-cli export: the results as CSV and JSON, the layout as DXF, each written atomically.
#include "cli/commands.h"

#include <string>
#include <vector>

#include "haulpath/io/atomic_file.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/dxf_export.h"
#include "haulpath/report/results_csv.h"
#include "haulpath/report/results_json.h"
#include "haulpath/scene/solve.h"

namespace haulpath::cli {

int run_export(const Args& args, Streams io) {
    const ParsedArgs parsed = parse_args(args, {{"--csv", true}, {"--dxf", true}, {"--json", true}});
    if (print_command_help(parsed, "export", io)) return kExitOk;
    const std::string& file = single_positional(parsed, "export", "FILE");
    if (parsed.options.empty()) throw UsageError("export: give at least one of --csv, --dxf, --json");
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
    // All the outputs or none of them: a failure leaves every file as it was.
    std::vector<haulpath::FileToWrite> outputs;
    for (const auto& [option, path] : parsed.options) {
        std::string text;
        if (option == "--csv") text = haulpath::report_csv(solution);
        if (option == "--json") text = haulpath::report_json(solution);
        if (option == "--dxf") text = haulpath::export_dxf(project.scene, solution);
        outputs.push_back({path, std::move(text)});
    }
    haulpath::write_files_atomically(outputs, "write");
    for (const haulpath::FileToWrite& output : outputs) io.err << "wrote " << output.path << '\n';
    return kExitOk;
}

}  // namespace haulpath::cli
