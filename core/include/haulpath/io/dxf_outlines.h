#pragma once
// Closed outlines from a CAD drawing (an ASCII DXF, its $INSUNITS read as
// metres), read with
// Debian's dxflib: LWPOLYLINE and POLYLINE entities, their arcs (bulges) drawn
// as chords within kArcSagittaM, and CIRCLEs. Every outline that cannot be a
// barrier is reported with its layer and handle rather than left out unsaid,
// and every other entity of the layers read (a LINE, an INSERT...) is tallied
// as not read (CadOutlines::ignored).
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "haulpath/scene/barrier_import.h"

namespace haulpath {

// A drawing is at most this large: a site plan with its contours fits many
// times over, while a runaway file is refused before it is read.
constexpr std::size_t kMaxDxfFileBytes = 64u << 20;

// An arc becomes chords none of which lies further than this from the arc:
// well inside what a survey or a truck's clearance can tell apart.
constexpr double kArcSagittaM = 0.05;

// At most this many closed outlines are checked; the rest are reported as not
// read. Twice the barriers a project holds, so any real import fits, while the
// work of checking each outline for crossings stays bounded.
constexpr std::size_t kMaxDxfOutlines = 1000;

// A file that is not a DXF drawing, or cannot be read: "FILE: problem".
class DxfError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct DxfReadOptions {
    // Only entities on these layers (any case) are read; empty: every layer.
    std::vector<std::string> layers;
};

// `file_label` names the file in messages.
CadOutlines parse_dxf_outlines(const std::string& text, const std::string& file_label, const DxfReadOptions& options = {});
CadOutlines read_dxf_outlines(const std::string& path, const DxfReadOptions& options = {});

// How many chords draw an arc of `radius_m` turning `sweep_rad` so that none
// lies further than kArcSagittaM from it; at least 1, and never more than
// `most` (a huge radius or a degenerate arc cannot ask for unbounded work).
std::size_t arc_chord_count(double radius_m, double sweep_rad, std::size_t most);

}  // namespace haulpath
