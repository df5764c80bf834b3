// haulpath-cli import-barriers: barriers and the boundary taken from a CAD drawing.
#include "cli/commands.h"

#include <optional>
#include <string>
#include <vector>

#include "haulpath/io/atomic_file.h"
#include "haulpath/io/dxf_outlines.h"
#include "haulpath/io/geojson_outlines.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/barrier_import.h"
#include "haulpath/scene/ignored_entities.h"
#include "haulpath/scene/limits.h"
#include "haulpath/scene/site_grid.h"

namespace haulpath::cli {

int run_import_barriers(const Args& args, Streams io) {
    const ParsedArgs parsed = parse_args(
        args, {{"-o", true}, {"--output", true}, {"--layer", true}, {"--boundary-layer", true}, {"--snap", true}});
    if (print_command_help(parsed, "import-barriers", io)) return kExitOk;
    if (parsed.positionals.empty()) throw UsageError("import-barriers: missing PROJECT");
    if (parsed.positionals.size() == 1) throw UsageError("import-barriers: missing DRAWING.dxf");
    if (parsed.positionals.size() > 2)
        throw UsageError("import-barriers: unexpected argument '" + parsed.positionals[2] + "'");
    const std::string& file = parsed.positionals[0];
    const std::string& drawing = parsed.positionals[1];
    const bool to_file = parsed.options.count("-o") || parsed.options.count("--output");
    const std::string out = parsed.option_or("-o", parsed.option_or("--output", ""));
    if (to_file && out.empty()) throw UsageError("option '-o' needs a file name");
    haulpath::BarrierImportOptions options;
    options.barrier_layer = named_option(parsed, "--layer");
    options.boundary_layer = named_option(parsed, "--boundary-layer");
    if (options.barrier_layer && options.boundary_layer &&
        haulpath::same_layer(*options.barrier_layer, *options.boundary_layer))
        throw UsageError("import-barriers: --layer and --boundary-layer name the same layer");
    haulpath::DxfReadOptions reading;
    if (parsed.options.count("--snap")) {
        const std::string snap = parsed.option_or("--snap", "");
        if (!parse_number(snap, reading.snap_m) || !haulpath::limits::kSnapM.contains(reading.snap_m))
            throw UsageError("--snap: expected metres, " + haulpath::limits::kSnapM.text() + ", got '" + snap + "'");
    }
    if (to_file) {
        check_not_project(out, file);
        if (haulpath::same_file(out, drawing))
            throw haulpath::FileWriteError(out + ": cannot write: it is the drawing");
    }

    const haulpath::LoadedProject project = haulpath::load_project(file);
    for (const std::string& warning : project.warnings) io.err << "warning: " << warning << '\n';
    // With a layer named, the others are not read, nor their problems told.
    if (options.barrier_layer) {
        reading.layers.push_back(*options.barrier_layer);
        if (options.boundary_layer) reading.layers.push_back(*options.boundary_layer);
    }
    const haulpath::CadOutlines outlines = haulpath::read_drawing_outlines(drawing, reading);
    haulpath::Scene scene = project.scene;
    haulpath::BarrierImportSummary summary;
    try {
        summary = haulpath::import_barriers(scene, outlines, options);
    } catch (const haulpath::BarrierImportError& error) {
        for (const haulpath::CadProblem& problem : outlines.problems)
            io.err << "warning: " << drawing << ": " << problem.text() << '\n';
        // What the layers held instead of outlines is often why there were none.
        for (const std::string& note : haulpath::ignored_entity_notes(outlines, options).lines)
            io.err << "warning: " << drawing << ": " << note << '\n';
        throw haulpath::DxfError(drawing + ": " + error.what());
    }
    for (const haulpath::CadProblem& problem : summary.problems)
        io.err << "warning: " << drawing << ": " << problem.text() << '\n';
    for (const std::string& note : summary.notes) io.err << "warning: " << drawing << ": " << note << '\n';

    if (to_file) {
        haulpath::write_file_atomically(out, haulpath::serialize_project(moved_to(scene, file, out)), "write");
    } else {
        // Never over the project: the new project goes to standard output.
        io.out << haulpath::serialize_project(scene);
    }
    const std::size_t added = summary.barriers_added;
    std::string said = "imported " + std::to_string(added) + (added == 1 ? " barrier" : " barriers");
    if (summary.barriers_replaced > 0)
        said += " (replacing " + std::to_string(summary.barriers_replaced) + " from an earlier import)";
    if (summary.barriers_already_there > 0)
        said += " (" + std::to_string(summary.barriers_already_there) + " more already in the project)";
    if (summary.boundary_set) said += " and the boundary";
    said += " from " + drawing;
    if (!outlines.units.empty()) said += " (" + outlines.units + ")";
    if (const std::string expanded = haulpath::expanded_text(outlines); !expanded.empty()) said += "; " + expanded;
    const std::string joined = haulpath::joining_text(summary);
    if (!joined.empty()) said += "; " + joined;
    if (summary.origin_set)
        said += "; the site is worked from an origin near it, " + haulpath::grid_text(*summary.origin_set);
    if (!summary.problems.empty())
        said += "; " + std::to_string(summary.problems.size()) +
                (summary.problems.size() == 1 ? " outline left out" : " outlines left out");
    if (summary.entities_not_read > 0)
        said += "; " + std::to_string(summary.entities_not_read) +
                (summary.entities_not_read == 1 ? " other entity not read" : " other entities not read");
    io.err << said << '\n';
    if (to_file) io.err << "wrote " << out << '\n';
    return kExitOk;
}

}  // namespace haulpath::cli
