#pragma once
// What solving a scene returns: for every pair x dump, the path with a turntable
// and the path reversing in, timed and costed, and the savings.
#include <string>
#include <vector>

#include "haulpath/geom/path.h"
#include "haulpath/trip/cost_model.h"
#include "haulpath/trip/speed_profile.h"

namespace haulpath {

// A route's sections: to the dump (or to the reverse point), the reverse into
// the dump, and from the dump to the exit.
enum class SectionKind { Inbound, Reverse, Outbound };

// "inbound", "reverse" or "outbound", as reports and files name them.
const char* section_name(SectionKind kind);

struct Section {
    SectionKind kind = SectionKind::Inbound;
    // Forms of the pieces between waypoints joined by '+', e.g. "LSL+LS".
    std::string form;
    Path path;
    Gear gear = Gear::Forward;
};

struct VariantResult {
    std::vector<Section> sections;
    std::vector<Phase> phases;
    std::string form;  // section forms joined by " / ", e.g. "LS / LSR"
    std::string rule;  // which rule produced the approach, e.g. "paper: direct"
    double length_m = 0.0;
    double time_s = 0.0;
    double fuel_l = 0.0;
    double tyre_mm = 0.0;
    double cost = 0.0;
    // Turntable variant: rotation time and angle. Reverse variant: the cusp.
    double rotation_s = 0.0;
    double rotation_rad = 0.0;
    Pose reverse_point;
    bool reverse_point_pinned = false;
};

struct Saving {
    double time_s = 0.0;
    double fuel_l = 0.0;
    double tyre_mm = 0.0;
    double cost = 0.0;
};

struct RouteResult {
    std::string pair;
    std::string dump;
    double trip_share = 1.0;
    VariantResult turntable;
    VariantResult reverse;
    Saving saving;  // reverse minus turntable, per trip
    // Non-empty when the route could not be solved; the variants are then empty.
    std::string error;
};

struct AnnualSaving {
    double trips = 0.0;
    double time_h = 0.0;
    double fuel_l = 0.0;
    double tyre_mm = 0.0;
    double cost = 0.0;
};

struct Solution {
    std::vector<RouteResult> routes;  // pairs in order, dumps in order within each
    AnnualSaving annual;
    std::string currency;
};

}  // namespace haulpath
