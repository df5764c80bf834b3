// haulpath-cli reduce-crossings: the layout changed for fewer crossings, and what it costs.
#include "cli/commands.h"

#include <string>

#include "haulpath/io/atomic_file.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/reduction_report.h"
#include "haulpath/scene/reduce_crossings.h"

namespace haulpath::cli {

int run_reduce_crossings(const Args& args, Streams io) {
    const ParsedArgs parsed = parse_args(args, {{"-o", true}, {"--output", true}});
    if (print_command_help(parsed, "reduce-crossings", io)) return kExitOk;
    const std::string& file = single_positional(parsed, "reduce-crossings", "PROJECT");
    const bool to_file = parsed.options.count("-o") || parsed.options.count("--output");
    const std::string out = parsed.option_or("-o", parsed.option_or("--output", ""));
    if (to_file && out.empty()) throw UsageError("option '-o' needs a file name");
    if (to_file) check_not_project(out, file);

    const haulpath::LoadedProject project = haulpath::load_project(file);
    for (const std::string& warning : project.warnings) io.err << "warning: " << warning << '\n';
    const haulpath::CrossingReduction reduction = haulpath::reduce_crossings(project.scene);
    if (to_file) {
        haulpath::write_file_atomically(out, haulpath::serialize_project(moved_to(reduction.scene, file, out)), "write");
        io.out << haulpath::reduction_text(reduction);
        io.err << "wrote " << out << '\n';
    } else {
        // Never over the project: the new project goes to standard output.
        io.out << haulpath::serialize_project(reduction.scene);
        io.err << haulpath::reduction_text(reduction);
    }
    return kExitOk;
}

}  // namespace haulpath::cli
