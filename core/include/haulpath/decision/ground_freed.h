#pragma once
// The ground a turntable frees: the paper's "a smaller area near the crushers
// dedicated to manoeuvring", measured. Each variant needs cleared, level
// ground wherever a truck's body passes near a dump: the union of the swept
// envelopes of every route serving it, and with a turntable the disc itself,
// within a radius of the dump (CapitalParams::ground_radius_m). The site's is
// the union of its dumps', so ground two dumps share counts once.
#include <string>
#include <vector>

#include "haulpath/scene/envelopes.h"
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"
#include "haulpath/site/region_union.h"

namespace haulpath {

struct VariantGround {
    // Outer outlines counter-clockwise, holes clockwise (as an Envelope's).
    std::vector<Polygon> outlines;
    double area_m2 = 0.0;
};

struct DumpGround {
    std::string dump;
    Disc within;     // the dump's position and the radius measured in
    int routes = 0;  // the routes counted: those with both variants solved
    VariantGround turntable, reverse;
    double freed_m2 = 0.0;  // reversing's less the turntable's; below 0 when the turntable needs more
    // How far the outlines may reach beyond the true regions (the envelopes'
    // tolerance and the grid's rounding).
    double excess_m = 0.0;
    // Empty when measured; else why not (e.g. "no route to Front has both
    // variants solved"), and the areas are 0.
    std::string why_not;
    bool measured() const { return why_not.empty(); }
};

struct GroundFreed {
    double radius_m = 0.0;
    std::vector<DumpGround> dumps;  // in the scene's order
    VariantGround site_turntable, site_reverse;
    double site_freed_m2 = 0.0;
    int dumps_measured = 0;
};

// From the routes' envelopes (route_envelopes(), one per solution route).
GroundFreed ground_freed(const Scene& scene, const Solution& solution, const std::vector<RouteEnvelopes>& envelopes);
// Working the envelopes out first.
GroundFreed ground_freed(const Scene& scene, const Solution& solution);

// "A turntable frees 1,234 m² of ground within 50 m of the dumps: 3,210 m²
// with it, 4,444 m² reversing."
std::string ground_line(const GroundFreed& ground);
// One dump's: "Front: 1,605 m² with a turntable, 2,222 m² reversing, 617 m² freed".
std::string dump_ground_text(const DumpGround& dump);

}  // namespace haulpath
