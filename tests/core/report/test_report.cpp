// The three report formats of a hand-built Solution: every expected line below
// was worked out by hand from the numbers, not captured from the program.
#include <doctest/doctest.h>

#include <algorithm>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "haulpath/trip/speed_profile.h"
#include "haulpath/report/results_csv.h"
#include "haulpath/report/results_json.h"
#include "haulpath/report/results_table.h"
#include "haulpath/scene/solve.h"
#include "test_files.h"

using haulpath::test::lines_of;

using namespace haulpath;

namespace {

VariantResult variant(const std::string& form, double length_m, double time_s, double fuel_l, double tyre_mm,
                      double cost) {
    VariantResult v;
    v.form = form;
    v.length_m = length_m;
    v.time_s = time_s;
    v.fuel_l = fuel_l;
    v.tyre_mm = tyre_mm;
    v.cost = cost;
    return v;
}

// A section driving `length_m` straight from (x, 0) facing east (bearing 90).
Section straight_section(SectionKind kind, double x_m, double length_m, Gear gear) {
    Section section;
    section.kind = kind;
    section.form = "S";
    section.gear = gear;
    section.path.start = {x_m, 0.0, 0.0};
    section.path.turning_radius_m = 28.4;
    section.path.push(Steer::Straight, gear, length_m);
    return section;
}

Phase phase(PhaseKind kind, Gear gear, double duration_s, double distance_m) {
    Phase p;
    p.kind = kind;
    p.gear = gear;
    p.loaded = true;
    p.duration_s = duration_s;
    p.distance_m = distance_m;
    p.start_speed_mps = 0.0;
    p.end_speed_mps = 2.0;
    p.fuel_l = 0.25;
    p.tyre_mm = 0.00002;
    return p;
}

RouteResult west_front() {
    RouteResult route;
    route.pair = "West";
    route.dump = "Front";
    route.turntable = variant("LS / LSR", 123.44, 98.66, 2.3449, 0.00012345, 12.3456);
    route.turntable.rule = "paper: direct";
    route.turntable.rotation_s = 45.5;
    route.turntable.rotation_rad = kPi;
    route.turntable.sections.push_back(straight_section(SectionKind::Inbound, 0.0, 10.0, Gear::Forward));
    route.turntable.phases.push_back(phase(PhaseKind::Accelerate, Gear::Forward, 4.0, 4.0));
    route.turntable.phases.push_back(phase(PhaseKind::Rotate, Gear::Forward, 45.5, 0.0));

    route.reverse = variant("RS / LSR|R", 150.21, 140.04, 3.1, 0.00016, 16.0);
    route.reverse.rule = "one cusp";
    route.reverse.reverse_point = {5.0, -7.5, kHalfPi};  // facing north
    route.reverse.reverse_point_pinned = true;
    route.reverse.sections.push_back(straight_section(SectionKind::Inbound, 0.0, 10.0, Gear::Forward));
    route.reverse.sections.push_back(straight_section(SectionKind::Reverse, 10.0, 4.0, Gear::Reverse));
    route.reverse.phases.push_back(phase(PhaseKind::Decelerate, Gear::Reverse, 3.0, 2.5));

    route.saving = {41.38, 0.7551, 0.00003655, 3.6544};
    return route;
}

// A name with a comma and quotes, and an error with a comma: the CSV must quote both.
RouteResult failed_route() {
    RouteResult route;
    route.pair = "North, \"old\"";
    route.dump = "Rear";
    route.trip_share = 0.5;
    route.error = "waypoint 2 unreachable, too close";
    return route;
}

// The turntable loses here: negative savings, and a cost saving that rounds to zero.
RouteResult west_rear() {
    RouteResult route;
    route.pair = "West";
    route.dump = "Rear";
    route.turntable = variant("LSL+LS / RS", 80.0, 60.0, 1.5, 0.0001, 10.0);
    route.reverse = variant("LS / RS|L", 75.06, 57.5, 1.4, 0.00009, 9.996);
    route.saving = {-2.5, -0.1, -0.00001, -0.004};
    return route;
}

Solution sample_solution() {
    Solution solution;
    solution.currency = "AUD";
    solution.routes = {west_front(), failed_route(), west_rear()};
    // Shares 1, 0.5 and 1: the failed route's 0.5 of 2.5 is 23871 of the trips.
    solution.annual = {119355.0, 95484.0, 23871.0, 1234.5625, 12345.6, 1.234, 98765.4, 2, 3,
                       {"North, \"old\" -> Rear: waypoint 2 unreachable, too close"}};
    return solution;
}

}  // namespace

TEST_CASE("the table aligns its columns and rounds to the stated precision") {
    const std::string table = report_table(sample_solution());
    const std::vector<std::string> expected = {
        "Per trip; saving = reverse - turntable",
        "",
        "route        form         length m  time s  fuel L    tyre mm  cost AUD",
        "West -> Front",
        "  turntable  LS / LSR        123.4    98.7    2.34   0.000123     12.35",
        "  reverse    RS / LSR|R      150.2   140.0    3.10   0.000160     16.00",
        "  saving                              41.4    0.76   0.000037      3.65",
        "  rules: turntable paper: direct; reverse one cusp",
        "",
        "North, \"old\" -> Rear",
        "  error: waypoint 2 unreachable, too close",
        "",
        "West -> Rear",
        "  turntable  LSL+LS / RS      80.0    60.0    1.50   0.000100     10.00",
        "  reverse    LS / RS|L        75.1    57.5    1.40   0.000090     10.00",
        "  saving                              -2.5   -0.10  -0.000010      0.00",
        "",
        "Annual saving over 119355 trips a year",
        "  time  1234.6  h",
        "  fuel   12346  L",
        "  tyre     1.2  mm",
        "  cost   98765  AUD",
        "  over 2 of 3 routes (1 left out: its 23871 trips a year are not counted)",
        "    left out: North, \"old\" -> Rear: waypoint 2 unreachable, too close",
    };
    const std::vector<std::string> actual = lines_of(table);
    REQUIRE(actual.size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        CAPTURE(i);
        CHECK(actual[i] == expected[i]);
    }
    CHECK(table.back() == '\n');
}

TEST_CASE("the table says so when there are no routes") {
    Solution solution;
    solution.currency = "EUR";
    const std::vector<std::string> lines = lines_of(report_table(solution));
    REQUIRE(lines.size() == 10);
    CHECK(lines[2] == "No routes: the project needs at least one entry/exit pair and one dump point.");
    CHECK(lines[4] == "Annual saving over 0 trips a year");
    CHECK(lines[8] == "  cost    0  EUR");
    CHECK(lines[9] == "  over no route: the project has none");
}

TEST_CASE("JSON carries every field, with poses as bearings") {
    const std::string text = report_json(sample_solution());
    CHECK(text.rfind("{\n  \"currency\": \"AUD\",\n", 0) == 0);  // 2-space indent, currency first
    CHECK(text.back() == '\n');
    const nlohmann::json doc = nlohmann::json::parse(text);

    CHECK(doc["currency"] == "AUD");
    REQUIRE(doc["routes"].size() == 3);

    const nlohmann::json& route = doc["routes"][0];
    CHECK(route["pair"] == "West");
    CHECK(route["dump"] == "Front");
    CHECK(route["trip_share"] == 1.0);
    CHECK_FALSE(route.contains("error"));

    const nlohmann::json& turntable = route["turntable"];
    CHECK(turntable["time_s"] == 98.66);
    CHECK(turntable["fuel_l"] == 2.3449);
    CHECK(turntable["tyre_mm"] == 0.00012345);
    CHECK(turntable["cost"] == 12.3456);
    CHECK(turntable["length_m"] == 123.44);
    CHECK(turntable["form"] == "LS / LSR");
    CHECK(turntable["rule"] == "paper: direct");
    CHECK(turntable["rotation_s"] == 45.5);
    CHECK(turntable["rotation_deg"].get<double>() == doctest::Approx(180.0));
    CHECK_FALSE(turntable.contains("reverse_point"));

    REQUIRE(turntable["sections"].size() == 1);
    const nlohmann::json& section = turntable["sections"][0];
    CHECK(section["name"] == "inbound");
    CHECK(section["form"] == "S");
    CHECK(section["length_m"] == 10.0);
    CHECK(section["direction"] == "forward");
    CHECK(section["start"]["x_m"] == 0.0);
    CHECK(section["start"]["y_m"] == 0.0);
    CHECK(section["start"]["bearing_deg"].get<double>() == doctest::Approx(90.0));  // east
    CHECK(section["end"]["x_m"].get<double>() == doctest::Approx(10.0));
    CHECK_FALSE(section["start"].contains("heading_rad"));

    REQUIRE(turntable["phases"].size() == 2);
    const nlohmann::json& first_phase = turntable["phases"][0];
    CHECK(first_phase["kind"] == phase_name(PhaseKind::Accelerate));
    CHECK(first_phase["gear"] == "forward");
    CHECK(first_phase["loaded"] == true);
    CHECK(first_phase["duration_s"] == 4.0);
    CHECK(first_phase["distance_m"] == 4.0);
    CHECK(first_phase["start_speed_mps"] == 0.0);
    CHECK(first_phase["end_speed_mps"] == 2.0);
    CHECK(first_phase["fuel_l"] == 0.25);
    CHECK(first_phase["tyre_mm"] == 0.00002);
    CHECK(turntable["phases"][1]["kind"] == phase_name(PhaseKind::Rotate));

    const nlohmann::json& reverse = route["reverse"];
    CHECK(reverse["form"] == "RS / LSR|R");
    CHECK(reverse["rule"] == "one cusp");
    CHECK(reverse["reverse_point"]["x_m"] == 5.0);
    CHECK(reverse["reverse_point"]["y_m"] == -7.5);
    CHECK(reverse["reverse_point"]["bearing_deg"].get<double>() == doctest::Approx(0.0));  // north
    CHECK(reverse["reverse_point_pinned"] == true);
    CHECK_FALSE(reverse.contains("rotation_s"));
    REQUIRE(reverse["sections"].size() == 2);
    CHECK(reverse["sections"][1]["direction"] == "reverse");
    CHECK(reverse["sections"][1]["end"]["x_m"].get<double>() == doctest::Approx(6.0));
    CHECK(reverse["phases"][0]["gear"] == "reverse");

    CHECK(route["saving"] == nlohmann::json({{"time_s", 41.38}, {"fuel_l", 0.7551}, {"tyre_mm", 0.00003655},
                                             {"cost", 3.6544}}));

    // A failed route carries its error and no variants, whose zeros would mislead.
    const nlohmann::json& failed = doc["routes"][1];
    CHECK(failed["pair"] == "North, \"old\"");
    CHECK(failed["trip_share"] == 0.5);
    CHECK(failed["error"] == "waypoint 2 unreachable, too close");
    CHECK_FALSE(failed.contains("turntable"));
    CHECK_FALSE(failed.contains("reverse"));
    CHECK_FALSE(failed.contains("saving"));

    CHECK(doc["routes"][2]["saving"]["cost"] == -0.004);
    CHECK(doc["annual"] == nlohmann::json({{"trips", 119355.0},
                                           {"trips_counted", 95484.0},
                                           {"trips_not_counted", 23871.0},
                                           {"time_h", 1234.5625},
                                           {"fuel_l", 12345.6},
                                           {"tyre_mm", 1.234},
                                           {"cost", 98765.4},
                                           {"routes_counted", 2},
                                           {"routes_total", 3},
                                           {"left_out", {"North, \"old\" -> Rear: waypoint 2 unreachable, too close"}}}));
}

TEST_CASE("a route with one variant unsolved: the other's figures, the reason, and no saving") {
    Solution solution;
    solution.currency = "AUD";
    RouteResult route = west_front();
    route.reverse = {};
    route.reverse.error = "no clear path from West entry to a reverse point for Front: walled in";
    route.error = "reversing, " + route.reverse.error;
    solution.routes = {route};
    solution.annual = annual_saving(solution.routes, OperationsParams{}, CostRates{});
    CHECK(solution.annual.routes_counted == 0);
    CHECK(solution.annual.routes_total == 1);

    const std::vector<std::string> lines = lines_of(report_table(solution));
    const auto has = [&](const std::string& line) { return std::find(lines.begin(), lines.end(), line) != lines.end(); };
    // The turntable's row, its figures rounded as any other's.
    const auto row = std::find_if(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("  turntable ", 0) == 0; });
    REQUIRE(row != lines.end());
    for (const char* cell : {"LS / LSR", "123.4", "98.7", "2.34", "0.000123", "12.35"})
        CHECK(row->find(cell) != std::string::npos);
    CHECK(has("  reverse: no clear path from West entry to a reverse point for Front: walled in"));
    CHECK(has("  saving: none, as one variant has no figures"));
    CHECK(has("  over no route: none has a saving"));
    CHECK(has("    left out: West -> Front: reversing, no clear path from West entry to a reverse point for Front: walled in"));

    const nlohmann::json doc = nlohmann::json::parse(report_json(solution));
    const nlohmann::json& r = doc["routes"][0];
    CHECK(r["error"] == route.error);
    CHECK(r["turntable"]["time_s"] == 98.66);
    CHECK(r["reverse"] == nlohmann::json({{"error", route.reverse.error}}));
    CHECK_FALSE(r.contains("saving"));

    const std::vector<std::string> rows = lines_of(report_csv(solution));
    REQUIRE(rows.size() == 4);  // header, turntable, the reverse's reason, annual
    CHECK(rows[1].rfind("West,Front,turntable,LS / LSR,paper: direct,123.44,98.7,", 0) == 0);
    CHECK(rows[2].rfind("West,Front,reverse error,no clear path from West entry to a reverse point for Front: walled in", 0) == 0);
}

TEST_CASE("CSV quotes per RFC 4180 and gives each figure the precision a sheet needs") {
    // Metres and litres to 0.01, seconds to 0.1, tyre to 1e-6 mm, money to
    // 0.01, hours to 0.1; rounded by hand from sample_solution's figures.
    const std::string expected =
        "pair,dump,variant,form,rule,length_m,time_s,fuel_l,tyre_mm,cost_AUD,annual_time_h\n"
        "West,Front,turntable,LS / LSR,paper: direct,123.44,98.7,2.34,0.000123,12.35,\n"
        "West,Front,reverse,RS / LSR|R,one cusp,150.21,140.0,3.10,0.000160,16.00,\n"
        "West,Front,saving,,,,41.4,0.76,0.000037,3.65,\n"
        "\"North, \"\"old\"\"\",Rear,error,\"waypoint 2 unreachable, too close\",,,,,,,\n"
        "West,Rear,turntable,LSL+LS / RS,,80.00,60.0,1.50,0.000100,10.00,\n"
        "West,Rear,reverse,LS / RS|L,,75.06,57.5,1.40,0.000090,10.00,\n"
        // -0.004 is a cent's rounding of nothing: no minus sign.
        "West,Rear,saving,,,,-2.5,-0.10,-0.000010,0.00,\n"
        // 1234.5625 h is 4444425 s.
        ",,annual,,,,4444425.0,12345.60,1.234000,98765.40,1234.6\n";
    CHECK(report_csv(sample_solution()) == expected);
}

TEST_CASE("CSV header without a currency, and a name with a line break") {
    Solution solution;
    RouteResult route = west_rear();
    route.dump = "Rear\nlower bench";
    solution.routes = {route};
    const std::vector<std::string> lines = lines_of(report_csv(solution));
    REQUIRE(lines.size() >= 3);
    CHECK(lines[0] == "pair,dump,variant,form,rule,length_m,time_s,fuel_l,tyre_mm,cost,annual_time_h");
    CHECK(lines[1] == "West,\"Rear");
    CHECK(lines[2] == "lower bench\",turntable,LSL+LS / RS,,80.00,60.0,1.50,0.000100,10.00,");
}

TEST_CASE("negative zero never shows as a minus sign") {
    Solution solution;
    solution.currency = "AUD";
    solution.annual.cost = -0.0;
    solution.annual.time_h = -0.03125;  // exact in binary: -112.5 s
    const std::string table = report_table(solution);
    CHECK(table.find("-0") == std::string::npos);
    CHECK(report_csv(solution).find(",,annual,,,,-112.5,0.00,0.000000,0.00,0.0\n") != std::string::npos);
}
