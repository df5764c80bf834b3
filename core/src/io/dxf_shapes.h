#pragma once
// Polylines and circles, read with Debian's dxflib from the groups the
// reader checked and wrote afresh (dxf_outlines.cpp), made curves.
#include <string>

#include "dxf_entities.h"

namespace haulpath::dxf {

// `groups`: one LWPOLYLINE, CIRCLE, or POLYLINE with its VERTEX entities and
// SEQEND, as group text; `problem`, when not empty, is what the reader
// already found wrong with it.
Drawn shape_drawn(const CadSource& source, const std::string& problem, const std::string& groups);

}  // namespace haulpath::dxf
