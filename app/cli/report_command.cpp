// haulpath-cli report: the client report as one HTML page.
#include "cli/commands.h"

#include <filesystem>
#include <string>

#include "haulpath/io/atomic_file.h"
#include "haulpath/io/image_path.h"
#include "haulpath/io/image_size.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/html_report.h"
#include "haulpath/scene/solve.h"

namespace haulpath::cli {

namespace {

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

}  // namespace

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

}  // namespace haulpath::cli
