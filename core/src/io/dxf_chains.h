#pragma once
// Lines, arcs, splines and open polylines of one layer joined end to end
// into closed outlines, as CAD users draw a shed with four LINEs or a berm
// with an ARC and a LINE: an end is joined to the nearest free end within the
// snapping tolerance, and two ends a little apart meet half-way.
#include <cstddef>
#include <vector>

#include "haulpath/geom/geometry.h"
#include "haulpath/scene/barrier_import.h"

namespace haulpath::dxf {

// An open line of one entity, as points.
struct ChainPiece {
    CadSource source;
    std::vector<Vec2> points;
};

// Ends nearer than this are the same point: a join of them is not a snap.
inline constexpr double kSameEndM = 1e-6;

struct Chain {
    // The pieces, in the order joined, and whether each is walked from its
    // last point to its first.
    std::vector<std::size_t> pieces;
    std::vector<char> reversed;
    bool closed = false;
    std::vector<Vec2> points;  // a closed chain's outline
    double gap_m = 0.0;        // an open chain's: between its free ends
    std::size_t ends_snapped = 0;
    double largest_snap_m = 0.0;
};

// The chains of `pieces`, all on one layer, each piece in exactly one; in the
// order of their first pieces.
std::vector<Chain> join_pieces(const std::vector<ChainPiece>& pieces, double snap_m);

}  // namespace haulpath::dxf
