#pragma once
// Everything a drawing for barriers goes through, for fuzzing: the DXF or
// GeoJSON reader (told by the content, as the CLI and the app tell it), the
// joining of ends, the import into a site, and the lines the CLI and the app
// write of it, with the promises a user relies on checked at each step.
#include <cmath>
#include <string>

#include "haulpath/io/dxf_outlines.h"
#include "haulpath/io/geojson_outlines.h"
#include "haulpath/scene/barrier_import.h"
#include "haulpath/scene/limits.h"
#include "haulpath/scene/site_grid.h"
#include "project_pipeline.h"

namespace haulpath::fuzz {

// A message a user reads: one line, of a bounded length.
inline void require_message(const std::string& message, const std::string& what) {
    require(message.find('\n') == std::string::npos, what + " over several lines: " + message);
    require(message.size() < 2000, what + " of " + std::to_string(message.size()) + " characters");
}

inline bool finite_in_grid(Vec2 v) {
    return limits::kGridCoordinateM.contains(v.x_m) && limits::kGridCoordinateM.contains(v.y_m);
}

// Returns whether the text was read as a drawing.
inline bool run_drawing_pipeline(const std::string& text, double snap_m = kDefaultSnapM) {
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    const bool geojson = first != std::string::npos && text[first] == '{';
    const std::string label = geojson ? "drawing.geojson" : "drawing.dxf";
    DxfReadOptions options;
    options.snap_m = snap_m;
    CadOutlines drawing;
    try {
        drawing = geojson ? parse_geojson_outlines(text, label, options) : parse_dxf_outlines(text, label, options);
    } catch (const DxfError& error) {
        const std::string message = error.what();
        require(message.rfind(label + ": ", 0) == 0, "an error that does not name the file: " + message);
        require_message(message, "an error");
        return false;
    }
    require(drawing.outlines.size() <= kMaxDxfOutlines, "more outlines than the reader keeps");
    for (const CadOutline& outline : drawing.outlines) {
        require(outline.vertices.size() >= 3, "an outline of fewer than three vertices: " + outline.source.text());
        for (Vec2 v : outline.vertices)
            require(finite_in_grid(v), "an outline vertex outside the grid: " + outline.source.text());
        require(outline.pieces >= 1 && std::isfinite(outline.largest_snap_m) && outline.largest_snap_m <= snap_m * (1.0 + 1e-12),
                "an outline joined by more than the tolerance: " + outline.source.text());
    }
    for (const CadProblem& problem : drawing.problems) require_message(problem.text(), "a problem");
    require_message(joining_text(joined_outlines(drawing)), "the joining's line");
    require_message(expanded_text(drawing), "the expanded blocks' line");

    // Into a site near the grid's zero, as the demo is, and every barrier the
    // import made lies where a project may hold one.
    Scene scene;
    scene.pairs.push_back({"West", {-100.0, -80.0, 0.9}, {-110.0, -90.0, 4.0}});
    scene.dumps.push_back({"Front", {0.0, -18.0, -1.5}});
    try {
        const BarrierImportSummary summary = import_barriers(scene, drawing, {});
        for (const Barrier& barrier : scene.barriers) {
            require(barrier.vertices.size() >= 3, "an imported barrier of fewer than three vertices: " + barrier.name);
            for (Vec2 v : barrier.vertices)
                require(limits::kCoordinateM.contains(v.x_m) && limits::kCoordinateM.contains(v.y_m),
                        "an imported barrier beyond the site's range: " + barrier.name);
        }
        require(scene.barriers.size() <= limits::kMaxBarriers, "more barriers than a project holds");
        for (const std::string& note : summary.notes) require_message(note, "a note");
    } catch (const BarrierImportError& error) {
        require_message(error.what(), "an import's refusal");
    }
    return true;
}

}  // namespace haulpath::fuzz
