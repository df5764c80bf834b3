#pragma once
// Closed outlines from a CAD drawing (an ASCII DXF, its $INSUNITS read as
// metres), as CAD users draw them: closed LWPOLYLINEs and POLYLINEs (their
// arcs, or bulges, drawn as chords within kArcSagittaM), CIRCLEs and
// ELLIPSEs; LINEs, ARCs, SPLINEs and open polylines joined end to end within
// a snapping tolerance; block references (INSERTs) expanded with their
// scale, rotation and nesting. Polylines and circles are read with Debian's
// dxflib. Every outline that cannot be a barrier, and every chain of lines
// that does not close, is reported with its layer and handles rather than
// left out unsaid, and every other entity of the layers read (a HATCH, a
// TEXT...) is tallied as not read (CadOutlines::ignored).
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

// Ends of lines and arcs this near are joined by default: a hand's slip
// in CAD, well inside what a truck's clearance can tell apart.
constexpr double kDefaultSnapM = 0.05;

struct DxfReadOptions {
    // Only entities on these layers (any case) are read; empty: every layer.
    std::vector<std::string> layers;
    // Ends within this are joined (limits::kSnapM); two ends apart meet half-way.
    double snap_m = kDefaultSnapM;
};

// `file_label` names the file in messages.
CadOutlines parse_dxf_outlines(const std::string& text, const std::string& file_label, const DxfReadOptions& options = {});
CadOutlines read_dxf_outlines(const std::string& path, const DxfReadOptions& options = {});

// How many chords draw an arc of `radius_m` turning `sweep_rad` so that none
// lies further than kArcSagittaM from it; at least 1, and never more than
// `most` (a huge radius or a degenerate arc cannot ask for unbounded work).
std::size_t arc_chord_count(double radius_m, double sweep_rad, std::size_t most);

}  // namespace haulpath
