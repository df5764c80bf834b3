#include "files/exports.h"

#include <imgui.h>

#include <filesystem>

#include "files/project_files.h"
#include "files/project_inputs.h"
#include "haulpath/io/atomic_file.h"
#include "haulpath/io/image_path.h"
#include "haulpath/report/dxf_export.h"
#include "haulpath/report/geojson_export.h"
#include "haulpath/report/html_report.h"
#include "haulpath/report/results_csv.h"
#include "haulpath/report/results_json.h"
#include "haulpath/report/results_table.h"

namespace haulpath::ui {

namespace {

namespace fs = std::filesystem;


ReportImage siteImage(const AppState& state) {
    const std::string path = resolve_image_path(state.doc.scene().site.image, projectDirectory(state));
    return path.empty() ? ReportImage{} : report_image(path);
}

std::string exportText(AppState& state, BrowsePurpose purpose) {
    const Scene& scene = state.doc.scene();
    const Solution& solution = state.doc.completeSolution();
    // The files the CLI's export writes: the results with their decision.
    switch (purpose) {
        case BrowsePurpose::ExportCsv: {
            const Decision decision = decide(scene, solution);
            return report_csv(solution, &decision);
        }
        case BrowsePurpose::ExportJson: {
            const Decision decision = decide(scene, solution);
            return report_json(solution, &decision);
        }
        case BrowsePurpose::ExportDxf: return export_dxf(scene, solution);
        case BrowsePurpose::ExportGeoJson: return export_geojson(scene, solution, state.site_image.crs_code);
        case BrowsePurpose::ExportReport:
            return report_html(scene, solution, {projectStem(state), report_date_today(), siteImage(state)});
        default: return "";
    }
}

}  // namespace

std::string projectStem(const AppState& state) {
    return state.doc.path.empty() ? "site" : fs::path(state.doc.path).stem().string();
}

std::string exportedReport(AppState& state) { return exportText(state, BrowsePurpose::ExportReport); }

const std::vector<ExportKind>& exportKinds() {
    static const std::vector<ExportKind> kinds = {
        {BrowsePurpose::ExportCsv, "Results as CSV (Excel, LibreOffice)...", "-results.csv"},
        {BrowsePurpose::ExportJson, "Results as JSON...", "-results.json"},
        {BrowsePurpose::ExportDxf, "Layout as DXF (CAD)...", "-layout.dxf"},
        {BrowsePurpose::ExportGeoJson, "Layout as GeoJSON (GIS)...", "-layout.geojson"},
        {BrowsePurpose::ExportReport, "Client report (HTML, prints to A4)...", "-report.html"},
    };
    return kinds;
}

bool isExport(BrowsePurpose purpose) {
    for (const ExportKind& kind : exportKinds())
        if (kind.purpose == purpose) return true;
    return false;
}

bool exportTo(AppState& state, BrowsePurpose purpose, const std::string& path) {
    try {
        // Save As is the way to write the project; an export over it, its
        // image or a drawing it was made from would replace it with a report.
        if (const std::string input = inputAt(state, purpose, path); !input.empty()) {
            state.files.error = path + ": cannot write: it is " + input;
            return false;
        }
        write_file_atomically(path, exportText(state, purpose), "write");
    } catch (const FileWriteError& error) {
        state.files.error = error.what();
        return false;
    } catch (const std::exception& error) {
        state.files.error = path + ": cannot write: " + error.what();
        return false;
    }
    state.ui.status = "Exported " + path;
    return true;
}

}  // namespace haulpath::ui
