// haulpath-cli: solve a project file and print the report, without a window.
//
// Each command is a row in kCommands: a name, its usage and help text, and a
// function of its arguments. A new command (render, export, ...) is a new row
// and a new run_* function; parsing, help and error handling stay shared.
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstddef>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iterator>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "haulpath/io/atomic_file.h"
#include "haulpath/io/dxf_outlines.h"
#include "haulpath/io/image_path.h"
#include "haulpath/io/image_size.h"
#include "haulpath/report/dxf_export.h"
#include "haulpath/report/html_report.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/results_csv.h"
#include "haulpath/report/results_json.h"
#include "haulpath/report/results_table.h"
#include "haulpath/report/reduction_report.h"
#include "haulpath/report/sensitivity_report.h"
#include "haulpath/scene/barrier_import.h"
#include "haulpath/scene/ignored_entities.h"
#include "haulpath/scene/limits.h"
#include "haulpath/scene/reduce_crossings.h"
#include "haulpath/scene/sensitivity.h"
#include "haulpath/scene/solve.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitInternalError = 1;
constexpr int kExitBadInput = 2;

constexpr const char* kProgram = "haulpath-cli";

using Args = std::vector<std::string>;

// A mistake in the command line itself; reported with a hint to --help.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Streams {
    std::ostream& out;
    std::ostream& err;
};

// ---------------------------------------------------------------- arguments

struct OptionSpec {
    std::string name;  // "--format"
    bool takes_value = false;
};

struct ParsedArgs {
    Args positionals;
    std::map<std::string, std::string> options;  // flags map to ""
    bool help = false;

    std::string option_or(const std::string& name, const std::string& fallback) const {
        const auto found = options.find(name);
        return found == options.end() ? fallback : found->second;
    }
};

const OptionSpec* find_option(const std::vector<OptionSpec>& specs, const std::string& name) {
    for (const OptionSpec& spec : specs)
        if (spec.name == name) return &spec;
    return nullptr;
}

// GNU style: "--name value" or "--name=value"; "--" ends the options, so a file
// named "-x" can still be given; "-h" and "--help" work in every command.
ParsedArgs parse_args(const Args& args, const std::vector<OptionSpec>& specs) {
    ParsedArgs parsed;
    bool options_ended = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (options_ended || arg.size() < 2 || arg[0] != '-') {
            parsed.positionals.push_back(arg);
        } else if (arg == "--") {
            options_ended = true;
        } else if (arg == "--help" || arg == "-h") {
            parsed.help = true;
        } else {
            const std::size_t equals = arg.find('=');
            const std::string name = arg.substr(0, equals);
            const OptionSpec* spec = find_option(specs, name);
            if (!spec) throw UsageError("unknown option '" + name + "'");
            if (!spec->takes_value) {
                if (equals != std::string::npos) throw UsageError("option '" + name + "' takes no value");
                parsed.options[name] = "";
            } else if (equals != std::string::npos) {
                parsed.options[name] = arg.substr(equals + 1);
            } else if (i + 1 < args.size()) {
                parsed.options[name] = args[++i];
            } else {
                throw UsageError("option '" + name + "' needs a value");
            }
        }
    }
    return parsed;
}

// The one positional a command takes, named as in its usage line.
const std::string& single_positional(const ParsedArgs& parsed, const std::string& command,
                                     const std::string& label) {
    if (parsed.positionals.empty()) throw UsageError(command + ": missing " + label);
    if (parsed.positionals.size() > 1)
        throw UsageError(command + ": unexpected argument '" + parsed.positionals[1] + "'");
    return parsed.positionals.front();
}

// ---------------------------------------------------------------- solve

enum class ReportFormat { Table, Json, Csv };

ReportFormat parse_format(const std::string& text) {
    if (text == "table") return ReportFormat::Table;
    if (text == "json") return ReportFormat::Json;
    if (text == "csv") return ReportFormat::Csv;
    throw UsageError("--format: expected table, json or csv, got '" + text + "'");
}

std::string render_report(ReportFormat format, const haulpath::Solution& solution) {
    switch (format) {
        case ReportFormat::Table: return haulpath::report_table(solution);
        case ReportFormat::Json: return haulpath::report_json(solution);
        case ReportFormat::Csv: return haulpath::report_csv(solution);
    }
    throw std::logic_error("unhandled report format");
}

// Prints this command's usage when asked; true when it did.
bool print_command_help(const ParsedArgs& parsed, const std::string& command, Streams io);

std::string render_sensitivity(ReportFormat format, const haulpath::Scene& scene) {
    const std::vector<haulpath::SensitivityGroup> groups = haulpath::sensitivity(scene);
    switch (format) {
        case ReportFormat::Table: return haulpath::sensitivity_table(groups, scene.costs.currency);
        case ReportFormat::Json: return haulpath::sensitivity_json(groups, scene.costs.currency);
        case ReportFormat::Csv: return haulpath::sensitivity_csv(groups, scene.costs.currency);
    }
    throw std::logic_error("unhandled report format");
}

int run_solve(const Args& args, Streams io) {
    const ParsedArgs parsed =
        parse_args(args, {{"--format", true}, {"--sensitivity", false}, {"--reduce-crossings", false}});
    if (print_command_help(parsed, "solve", io)) return kExitOk;
    const std::string& file = single_positional(parsed, "solve", "FILE");
    // Check the whole command line before the (slower) load, so a typo fails fast.
    const ReportFormat format = parse_format(parsed.option_or("--format", "table"));

    const haulpath::LoadedProject project = haulpath::load_project(file);
    for (const std::string& warning : project.warnings) io.err << "warning: " << warning << '\n';
    const bool reduce = parsed.options.count("--reduce-crossings") > 0;
    if (reduce && parsed.options.count("--sensitivity"))
        throw UsageError("solve: --sensitivity and --reduce-crossings cannot be used together");
    if (reduce) {
        // The reduced layout's results, with what the reduction did: in the
        // table above it, in JSON as "reduction", beside CSV on standard error.
        const haulpath::CrossingReduction reduction = haulpath::reduce_crossings(project.scene);
        switch (format) {
            case ReportFormat::Table:
                io.out << haulpath::reduction_text(reduction) << '\n' << haulpath::report_table(reduction.after);
                break;
            case ReportFormat::Json: io.out << haulpath::reduced_solution_json(reduction); break;
            case ReportFormat::Csv:
                io.out << haulpath::report_csv(reduction.after);
                io.err << haulpath::reduction_text(reduction);
                break;
        }
        return kExitOk;
    }
    if (parsed.options.count("--sensitivity")) {
        io.out << render_sensitivity(format, project.scene);
    } else {
        io.out << render_report(format, haulpath::solve(project.scene));
    }
    return kExitOk;
}

// ---------------------------------------------------------------- export

// An output that is the project itself would replace the project with a
// report of it; refused whatever the spelling (./, .., a link of either kind).
void check_not_project(const std::string& output, const std::string& project) {
    if (haulpath::same_file(output, project))
        throw haulpath::FileWriteError(output + ": cannot write: it is the project file");
}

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

// ---------------------------------------------------------------- report

// The site image as the report embeds it, or none when the project has none
// or it cannot be used. The loader has warned of what its check finds; only a
// file that passes and still cannot be decoded is news here.
haulpath::ReportImage site_image(const std::string& project_file, const haulpath::Scene& scene, Streams io) {
    const std::string image = haulpath::resolve_image_path(scene.site.image, haulpath::project_directory(project_file));
    if (image.empty()) return {};
    haulpath::ReportImage embedded = haulpath::report_image(image);
    if (!embedded.decode_error.empty())
        io.err << "warning: site image " << haulpath::image_problem_message(image, embedded.decode_error)
               << "; the report shows none\n";
    return embedded;
}

int run_report(const Args& args, Streams io) {
    const ParsedArgs parsed = parse_args(args, {{"-o", true}, {"--output", true}});
    if (print_command_help(parsed, "report", io)) return kExitOk;
    const std::string& file = single_positional(parsed, "report", "FILE");
    const std::string out = parsed.option_or("-o", parsed.option_or("--output", ""));
    if (out.empty()) throw UsageError("report: missing -o OUT.html");
    check_not_project(out, file);

    const haulpath::LoadedProject project = haulpath::load_project(file);
    for (const std::string& warning : project.warnings) io.err << "warning: " << warning << '\n';
    const haulpath::Solution solution = haulpath::solve(project.scene);
    haulpath::HtmlReportInput input;
    input.title = std::filesystem::path(file).stem().string();
    input.date = haulpath::report_date_today();
    input.site_image = site_image(file, project.scene, io);
    haulpath::write_file_atomically(out, haulpath::report_html(project.scene, solution, input), "write");
    io.err << "wrote " << out << '\n';
    return kExitOk;
}

// ---------------------------------------------------------------- render

struct FrameSize {
    int width_px = 1600;
    int height_px = 1000;
};

// Sides the off-screen shell accepts (app/shell_osmesa/osmesa_context.h).
constexpr int kMinSidePx = 64;
constexpr int kMaxSidePx = 8192;

FrameSize parse_size(const std::string& text) {
    const std::string expected = "--size: expected WIDTHxHEIGHT in pixels, each " + std::to_string(kMinSidePx) +
                                 " to " + std::to_string(kMaxSidePx) + ", got '" + text + "'";
    const std::size_t x = text.find('x');
    const auto side = [&](const std::string& digits) {
        if (digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos)
            throw UsageError(expected);
        const int value = std::stoi(digits);
        if (value < kMinSidePx || value > kMaxSidePx) throw UsageError(expected);
        return value;
    };
    if (x == std::string::npos) throw UsageError(expected);
    return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

std::string parse_choice(const ParsedArgs& parsed, const std::string& option, const std::vector<std::string>& choices) {
    const std::string value = parsed.option_or(option, choices.front());
    for (const std::string& choice : choices)
        if (value == choice) return value;
    std::string list;
    for (std::size_t i = 0; i < choices.size(); ++i)
        list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
    throw UsageError(option + ": expected " + list + ", got '" + value + "'");
}

// A number in full: digits, a sign, a point and an exponent, and nothing after.
bool parse_number(const std::string& text, double& value) {
    if (text.empty() || text.size() > 40) return false;
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && std::isfinite(value);
}

// --centre X,Y in metres, within the coordinates a project may hold; checked
// here, passed on as given.
std::string parse_centre(const std::string& text) {
    const std::string expected =
        "--centre: expected X,Y in metres, each from -1000000 to 1000000, got '" + text + "'";
    const std::size_t comma = text.find(',');
    double x = 0.0, y = 0.0;
    if (comma == std::string::npos || !parse_number(text.substr(0, comma), x) ||
        !parse_number(text.substr(comma + 1), y) || !haulpath::limits::kCoordinateM.contains(x) ||
        !haulpath::limits::kCoordinateM.contains(y))
        throw UsageError(expected);
    return text;
}

// --scale in pixels per metre, as far as the app zooms either way
// (app/ui/canvas/view.h, kMinPixelsPerMetre and kMaxPixelsPerMetre).
std::string parse_scale(const std::string& text) {
    double value = 0.0;
    if (!parse_number(text, value) || value < 0.01 || value > 200.0)
        throw UsageError("--scale: expected pixels per metre, from 0.01 to 200, got '" + text + "'");
    return text;
}

// haulpath-render, built beside this program from app/shell_osmesa/.
std::string renderer_path() {
    char self[4096];
    const ssize_t length = readlink("/proc/self/exe", self, sizeof self - 1);
    if (length <= 0) throw std::runtime_error("cannot find this program's own path");
    std::string dir(self, static_cast<std::size_t>(length));
    return dir.substr(0, dir.rfind('/') + 1) + "haulpath-render";
}

int run_render(const Args& args, Streams io) {
    const ParsedArgs parsed = parse_args(
        args, {{"-o", true}, {"--output", true}, {"--size", true}, {"--variant", true}, {"--view", true}, {"--select", true},
               {"--centre", true}, {"--scale", true}});
    if (print_command_help(parsed, "render", io)) return kExitOk;
    const std::string& file = single_positional(parsed, "render", "PROJECT");
    const std::string output = parsed.option_or("-o", parsed.option_or("--output", ""));
    if (output.empty()) throw UsageError("render: give the image file with -o OUT.png");
    const FrameSize size = parse_size(parsed.option_or("--size", "1600x1000"));
    const std::string variant = parse_choice(parsed, "--variant", {"both", "turntable", "reverse"});
    const std::string view = parse_choice(parsed, "--view", {"app", "canvas"});
    const std::string select = parsed.option_or("--select", "");
    // The view as the user had it: both, or neither (the site fitted).
    const std::string centre = parsed.option_or("--centre", "");
    const std::string scale = parsed.option_or("--scale", "");
    if (centre.empty() != scale.empty()) throw UsageError("render: give --centre and --scale together, or neither");
    if (!centre.empty()) {
        parse_centre(centre);
        parse_scale(scale);
    }
    check_not_project(output, file);

    const std::string renderer = renderer_path();
    if (access(renderer.c_str(), X_OK) != 0)
        throw std::runtime_error(renderer + " is missing: build haulpath with the app (HAULPATH_BUILD_APP=ON)");
    const std::string width = std::to_string(size.width_px), height = std::to_string(size.height_px);
    // argv[0] is our name, so the renderer's messages read as ours.
    const char* argv[] = {kProgram,       file.c_str(), output.c_str(), width.c_str(), height.c_str(), variant.c_str(),
                          view.c_str(),   select.c_str(), centre.c_str(), scale.c_str(), nullptr};
    io.out.flush();
    io.err.flush();
    // A child, not an exec: if the renderer dies (a bug, or the system's GL),
    // this program still ends with an exit status docs/command-line.md lists.
    const pid_t child = fork();
    if (child < 0) throw std::runtime_error(std::string("cannot start the renderer: ") + std::strerror(errno));
    if (child == 0) {
        execv(renderer.c_str(), const_cast<char* const*>(argv));
        std::fprintf(stderr, "%s: cannot run %s: %s\n", kProgram, renderer.c_str(), std::strerror(errno));
        _exit(kExitInternalError);
    }
    int status = 0;
    while (waitpid(child, &status, 0) < 0) {
        if (errno != EINTR) throw std::runtime_error(std::string("cannot wait for the renderer: ") + std::strerror(errno));
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    throw std::runtime_error("the renderer stopped on signal " + std::to_string(WTERMSIG(status)) + " (" +
                             strsignal(WTERMSIG(status)) + ")");
}

// ---------------------------------------------------------------- import-barriers

// The non-empty value of an option, if given.
std::optional<std::string> named_option(const ParsedArgs& parsed, const std::string& option) {
    const auto found = parsed.options.find(option);
    if (found == parsed.options.end()) return std::nullopt;
    if (found->second.empty()) throw UsageError("option '" + option + "' needs a layer name");
    return found->second;
}

// The project as it reads from `out`'s folder: a relative image path is
// rewritten so that it still finds the image.
haulpath::Scene moved_to(haulpath::Scene scene, const std::string& project, const std::string& out) {
    if (scene.site.image.empty()) return scene;
    namespace fs = std::filesystem;
    const std::string from = fs::absolute(haulpath::project_directory(project)).lexically_normal().string();
    const std::string to = fs::absolute(haulpath::project_directory(out)).lexically_normal().string();
    scene.site.image = haulpath::image_path_for_project(haulpath::resolve_image_path(scene.site.image, from), to);
    return scene;
}

int run_import_barriers(const Args& args, Streams io) {
    const ParsedArgs parsed = parse_args(
        args, {{"-o", true}, {"--output", true}, {"--layer", true}, {"--boundary-layer", true}});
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
    if (to_file) {
        check_not_project(out, file);
        if (haulpath::same_file(out, drawing))
            throw haulpath::FileWriteError(out + ": cannot write: it is the drawing");
    }

    const haulpath::LoadedProject project = haulpath::load_project(file);
    for (const std::string& warning : project.warnings) io.err << "warning: " << warning << '\n';
    haulpath::DxfReadOptions reading;
    // With a layer named, the others are not read, nor their problems told.
    if (options.barrier_layer) {
        reading.layers.push_back(*options.barrier_layer);
        if (options.boundary_layer) reading.layers.push_back(*options.boundary_layer);
    }
    const haulpath::CadOutlines outlines = haulpath::read_dxf_outlines(drawing, reading);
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
    if (summary.boundary_set) said += " and the boundary";
    said += " from " + drawing;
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

// ---------------------------------------------------------------- reduce-crossings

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

// ---------------------------------------------------------------- commands

int run_help(const Args& args, Streams io);

struct Command {
    const char* name;
    const char* usage;  // arguments after the name
    const char* help;   // indented description lines, each ending in '\n'
    int (*run)(const Args& args, Streams io);
};

const Command kCommands[] = {
    {"solve", "FILE [--format table|json|csv] [--sensitivity | --reduce-crossings]",
     "    Solve the project FILE: for every entry/exit pair and dump point, the\n"
     "    path with a turntable and the path reversing in, their time, fuel, tyre\n"
     "    wear and cost, and what the turntable saves per trip and per year.\n"
     "    --format FORMAT  table (default, for a terminal), json or csv\n"
     "    --sensitivity    instead, how the saving moves with the assumptions that\n"
     "                     decide it: the rule set, the minimum reverse straight, a\n"
     "                     stop to change gear, the reverse and turntable speeds\n"
     "    --reduce-crossings  the results of the layout with fewer crossings\n"
     "                     (see reduce-crossings), with what changed and its cost\n",
     run_solve},
    {"export", "FILE [--csv OUT.csv] [--dxf OUT.dxf] [--json OUT.json]",
     "    Solve the project FILE and write the results table as CSV (for Excel\n"
     "    and LibreOffice), the full report as JSON, and/or the layout as DXF for\n"
     "    CAD (a layer per route and variant, arcs as arcs, in metres).\n",
     run_export},
    {"report", "FILE -o OUT.html",
     "    Write the client report: one self-contained HTML page with the site and\n"
     "    paths for both variants, the results, the savings per trip and per year,\n"
     "    each route's speed profile, the parameters and the assumptions. It\n"
     "    prints to A4 from any browser.\n",
     run_report},
    {"render", "PROJECT -o OUT.png [--size 1600x1000] [--variant both|turntable|reverse] [--view app|canvas] [--select PAIR->DUMP] [--centre X,Y --scale PX_PER_M]",
     "    Draw the project PROJECT off-screen (no display needed) and write a PNG.\n"
     "    --view app       the whole window as the app shows it (default)\n"
     "    --view canvas    the site and paths alone, with legend and scale bar\n"
     "    --size WxH       pixels, each side 64 to 8192 (default 1600x1000)\n"
     "    --variant V      the paths with a turntable, reversing in, or both\n"
     "    --select R       highlight the route R, as PAIR->DUMP (e.g. West->Front)\n"
     "    --centre X,Y     with --scale: the view centred on (X, Y) m at PX_PER_M\n"
     "    --scale PX_PER_M pixels a metre (0.01 to 200), instead of the site fitted\n",
     run_render},
    {"import-barriers", "PROJECT DRAWING.dxf [--layer NAME] [--boundary-layer NAME] [-o OUT.json]",
     "    Take barriers (and the site's boundary) from a CAD drawing in metres:\n"
     "    closed LWPOLYLINEs and POLYLINEs, their arcs drawn as chords within\n"
     "    0.05 m, and CIRCLEs. Each is named after its layer and added to the\n"
     "    project's barriers, replacing those an earlier import of the layer made.\n"
     "    Outlines that are not closed or cross themselves are listed, with their\n"
     "    layer and handle, and left out; so are the first few of the other\n"
     "    entities of each type (lines, arcs, block references...), the rest\n"
     "    counted. The new project is printed, or written to OUT.json; never over\n"
     "    PROJECT.\n"
     "    --layer NAME           barriers from this layer only (default: every\n"
     "                           layer but the boundary's)\n"
     "    --boundary-layer NAME  the layer whose one closed outline is the boundary\n"
     "    -o OUT.json            write the project here instead of printing it\n",
     run_import_barriers},
    {"reduce-crossings", "PROJECT [-o OUT.json]",
     "    Change the layout to remove crossings between routes below\n"
     "    solver.min_crossing_angle_deg, and shared stretches, or to raise their\n"
     "    angles, at the least added cost: other Dubins words, square crossings\n"
     "    and steps aside held by new waypoints, automatic reverse points moved and\n"
     "    pinned. Entries, exits, dumps, their waypoints and pinned reverse points\n"
     "    never move. Says what changed, what it costs per trip and per year, and\n"
     "    what is left, with why. The new project is printed, or written to\n"
     "    OUT.json; never over PROJECT.\n"
     "    -o OUT.json      write the project here (the report then goes to\n"
     "                     standard output)\n",
     run_reduce_crossings},
    {"help", "[COMMAND]", "    Show this help, or the help of one command.\n", run_help},
};

const Command* find_command(const std::string& name) {
    for (const Command& command : kCommands)
        if (name == command.name) return &command;
    return nullptr;
}

void print_command_usage(const Command& command, std::ostream& out) {
    out << "  " << kProgram << ' ' << command.name << ' ' << command.usage << '\n' << command.help;
}

void print_usage(std::ostream& out) {
    out << "Usage: " << kProgram << " COMMAND [ARGS]\n"
        << "Design truck haulage paths near a crusher, with and without a turntable,\n"
        << "and report what the turntable saves.\n\n"
        << "Commands:\n";
    for (const Command& command : kCommands) print_command_usage(command, out);
    out << "\nOptions:\n"
        << "  -h, --help  Show this help (also after a command).\n\n"
        << "Exit status: 0 success; 1 internal error; 2 bad input (an unreadable or\n"
        << "invalid project file or drawing, a drawing with no usable outline, an\n"
        << "output that cannot be written, or a mistake in the command line).\n";
}

bool print_command_help(const ParsedArgs& parsed, const std::string& command, Streams io) {
    if (!parsed.help) return false;
    io.out << "Usage:\n";
    print_command_usage(*find_command(command), io.out);
    return true;
}

int run_help(const Args& args, Streams io) {
    const ParsedArgs parsed = parse_args(args, {});
    if (parsed.positionals.empty() || parsed.help) {
        print_usage(io.out);
        return kExitOk;
    }
    const std::string& name = single_positional(parsed, "help", "COMMAND");
    const Command* command = find_command(name);
    if (!command) throw UsageError("help: unknown command '" + name + "'");
    io.out << "Usage:\n";
    print_command_usage(*command, io.out);
    return kExitOk;
}

int dispatch(const Args& args, Streams io) {
    if (args.empty()) throw UsageError("missing command");
    const std::string& name = args.front();
    if (name == "--help" || name == "-h") return run_help({}, io);
    const Command* command = find_command(name);
    if (!command) {
        if (name.size() > 1 && name[0] == '-') throw UsageError("unknown option '" + name + "'");
        throw UsageError("unknown command '" + name + "'");
    }
    return command->run(Args(args.begin() + 1, args.end()), io);
}

// Every failure becomes a message and an exit status here, and nowhere else.
int run_cli(const Args& args, Streams io) {
    try {
        return dispatch(args, io);
    } catch (const UsageError& e) {
        io.err << kProgram << ": " << e.what() << "\nTry '" << kProgram << " --help'.\n";
        return kExitBadInput;
    } catch (const haulpath::ProjectError& e) {
        // what() is already the whole user-facing message: FILE: /pointer: problem.
        io.err << kProgram << ": " << e.what() << '\n';
        return kExitBadInput;
    } catch (const haulpath::FileWriteError& e) {
        io.err << kProgram << ": " << e.what() << '\n';
        return kExitBadInput;
    } catch (const haulpath::DxfError& e) {
        io.err << kProgram << ": " << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::exception& e) {
        io.err << kProgram << ": internal error: " << e.what() << '\n';
        return kExitInternalError;
    } catch (...) {
        io.err << kProgram << ": internal error: unknown exception\n";
        return kExitInternalError;
    }
}

// A report cut short (disk full, closed pipe) must not exit 0.
int finish_output(int status, Streams io) {
    io.out.flush();
    if (!io.out && status == kExitOk) {
        io.err << kProgram << ": cannot write the output\n";
        return kExitInternalError;
    }
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    const Streams io{std::cout, std::cerr};
    const int status = run_cli(Args(argv + 1, argv + argc), io);
    return finish_output(status, io);
}
