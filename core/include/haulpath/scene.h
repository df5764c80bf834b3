#pragma once
// Everything a project describes: the site, the truck and turntable, operations,
// money rates, and the directed points the paths join. Poses here are in the
// core's convention (radians counter-clockwise from +x); the project file
// converts bearings at its boundary.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "haulpath/dubins.h"
#include "haulpath/geometry.h"

namespace haulpath {

// Table 1 of the paper supplies every default.
struct TruckParams {
    double max_forward_speed_kmh = 10.0;
    double max_reverse_speed_kmh = 2.5;
    double acceleration_mps2 = 0.5;
    double deceleration_mps2 = 1.8;
    double tipping_duration_s = 40.0;
    double turning_radius_m = 28.4;
    double fuel_forward_lph = 150.0;              // forward at maximum speed
    double fuel_reverse_lph = 205.0;              // reverse at maximum speed
    double fuel_accelerating_forward_empty_lph = 361.0;
    double fuel_accelerating_reverse_loaded_lph = 395.0;
    double fuel_decelerating_idling_lph = 53.7;
    double fuel_tipping_lph = 211.7;
    double tyre_wear_loaded_mmph = 0.0231;
    double tyre_wear_empty_mmph = 0.0119;
};

struct TurntableParams {
    double max_angular_speed_degps = 6.0;
    double angular_acceleration_degps2 = 1.2;
    double diameter_m = 15.0;
};

// The paper's case: 109 trips per eight-hour shift, three shifts, every day.
struct OperationsParams {
    double trips_per_shift = 109.0;
    double shifts_per_day = 3.0;
    double days_per_year = 365.0;
};

// Illustrative money rates; users set their own.
struct CostRates {
    std::string currency = "AUD";
    double per_truck_hour = 300.0;
    double per_litre_fuel = 1.60;
    double per_mm_tyre = 3600.0;
};

// How the path enters a turntable: `Exact`, the shortest over every allowed
// arrival heading; `Paper`, the paper's two cases (direct LS/RS, else right-angle).
enum class TurntableEntryRule { Exact, Paper };

// Where a truck without a turntable stops and starts reversing: `Paper`, the
// shortest one-cusp path; `Fastest` and `Cheapest`, the reverse point that
// minimises the trip's time or its money cost.
enum class ReversePointRule { Paper, Fastest, Cheapest };

// The default straight reverse into the dump for `Fastest` and `Cheapest`: about
// a haul truck's length (Table 1's turntable, 15 m across, carries one), so the
// whole truck is lined up with the dump before it tips.
constexpr double kDefaultMinReverseStraightM = 15.0;

struct SolverSettings {
    WordSet dubins_words = WordSet::All;
    TurntableEntryRule turntable_entry = TurntableEntryRule::Exact;
    ReversePointRule reverse_point = ReversePointRule::Fastest;
    // Straight reversed into the dump; empty: the rule's default (0 for `Paper`,
    // kDefaultMinReverseStraightM otherwise).
    std::optional<double> min_reverse_straight_m;
    // Longest reverse (arc and straight); empty: no limit.
    std::optional<double> max_reverse_length_m;

    double effective_min_reverse_straight_m() const {
        if (min_reverse_straight_m) return *min_reverse_straight_m;
        return reverse_point == ReversePointRule::Paper ? 0.0 : kDefaultMinReverseStraightM;
    }
};

struct Calibration {
    // Two pixels on the image and the distance between them on the ground.
    double ax_px = 0.0, ay_px = 0.0;
    double bx_px = 100.0, by_px = 0.0;
    double distance_m = 100.0;
    // The pixel that sits at the world origin.
    double origin_x_px = 0.0, origin_y_px = 0.0;

    double metres_per_pixel() const;
};

struct Site {
    std::string image;  // path relative to the project file; may be empty
    Calibration calibration;
};

struct EntryExitPair {
    std::string name;
    Pose entry;  // heading: the direction the truck drives into the area
    Pose exit;   // heading: the direction it drives out
};

struct DumpPoint {
    std::string name;
    Pose pose;  // heading: the exit direction, the way the truck leaves the dump
};

// The sections a waypoint can belong to.
struct RouteWaypoints {
    std::vector<Pose> inbound_turntable;
    std::vector<Pose> inbound_reverse;
    std::vector<Pose> outbound;
};

// Per pair and dump, by name: waypoints and an optional pinned reverse point.
struct RouteSettings {
    std::string pair;
    std::string dump;
    RouteWaypoints waypoints;
    std::optional<Pose> reverse_point;
    double trip_share = 1.0;  // relative weight of this route in the annual mix
};

struct Scene {
    Site site;
    TruckParams truck;
    TurntableParams turntable;
    OperationsParams operations;
    CostRates costs;
    SolverSettings solver;
    std::vector<EntryExitPair> pairs;
    std::vector<DumpPoint> dumps;
    std::vector<RouteSettings> routes;

    // Keys the file had that this version does not know, by JSON pointer, as
    // JSON text: written back on save so nothing is lost.
    std::map<std::string, std::string> unknown_fields;

    // Settings for a pair and dump, or nullptr when the project has none.
    const RouteSettings* route_settings(const std::string& pair, const std::string& dump) const;
    RouteSettings& route_settings_for_edit(const std::string& pair, const std::string& dump);
};

}  // namespace haulpath
