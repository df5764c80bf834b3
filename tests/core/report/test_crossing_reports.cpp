// The demo's crossings in every output: the table, JSON, CSV, the client
// report and the DXF each carry what route_crossings found, read back from
// the text they write.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haulpath/io/project_file.h"
#include "haulpath/report/crossing_text.h"
#include "haulpath/report/dxf_export.h"
#include "haulpath/report/html_report.h"
#include "haulpath/report/results_csv.h"
#include "haulpath/report/results_json.h"
#include "haulpath/report/results_table.h"
#include "haulpath/scene/crossings.h"
#include "haulpath/scene/solve.h"
#include "test_files.h"

using haulpath::test::kDemo;

using haulpath::test::lines_of;

using namespace haulpath;

namespace {

}  // namespace

TEST_CASE("the demo's crossings in the table, JSON, CSV, report and DXF") {
    const Scene scene = load_project(kDemo).scene;
    const Solution solution = solve(scene);
    // solve() finds them as route_crossings does.
    for (const CrossingVariant v : {CrossingVariant::Turntable, CrossingVariant::Reverse}) {
        const RouteCrossings direct = route_crossings(scene, solution, v);
        CHECK(direct.crossings.size() == solution.crossings(v).crossings.size());
        CHECK(direct.flagged == solution.crossings(v).flagged);
    }
    REQUIRE(solution.turntable_crossings.crossings.size() == 2);

    const std::string table = report_table(solution);
    CHECK(table.find("Crossings between routes (flagged below 70 degrees)\n") != std::string::npos);
    for (const CrossingVariant v : {CrossingVariant::Turntable, CrossingVariant::Reverse})
        for (const RouteCrossing& c : solution.crossings(v).crossings)
            CHECK(table.find("    " + crossing_line(solution, v, c) + "\n") != std::string::npos);
    CHECK(table.find("West -> Front inbound x West -> Rear outbound: 35.8 degrees (below 70)") != std::string::npos);

    const nlohmann::json json = nlohmann::json::parse(report_json(solution));
    const auto& jt = json.at("crossings").at("turntable");
    CHECK(json.at("crossings").at("min_angle_deg") == 70.0);
    CHECK(jt.at("count") == 2);
    CHECK(jt.at("flagged") == 2);
    for (std::size_t k = 0; k < 2; ++k) {
        const RouteCrossing& c = solution.turntable_crossings.crossings[k];
        CHECK(jt.at("crossings")[k].at("angle_deg").get<double>() == c.angle_deg);
        CHECK(jt.at("crossings")[k].at("x_m").get<double>() == c.at.x_m);
        CHECK(jt.at("crossings")[k].at("a").at("pair") == solution.routes[c.route_a].pair);
        CHECK(jt.at("crossings")[k].at("b").at("dump") == solution.routes[c.route_b].dump);
    }
    for (std::size_t i = 0; i < solution.routes.size(); ++i)
        CHECK(json.at("routes")[i].at("turntable").at("crossings").at("crossings") ==
              solution.turntable_crossings.per_route[i]);

    const std::vector<std::string> csv = lines_of(report_csv(solution));
    REQUIRE(csv.size() >= 3);
    CHECK(csv[0].size() > 50);
    CHECK(csv[0].substr(csv[0].size() - 44) == "crossings,crossings_flagged,shared_stretches");
    CHECK(csv[csv.size() - 2].rfind(",,crossings turntable,", 0) == 0);
    CHECK(csv[csv.size() - 2].substr(csv[csv.size() - 2].size() - 6) == ",2,2,0");
    CHECK(csv.back().rfind(",,crossings reverse,", 0) == 0);

    const std::string html = report_html(scene, solution, {"demo", "", {}});
    CHECK(html.find("<h2>Crossings between routes</h2>") != std::string::npos);
    CHECK(html.find("35.8 degrees (below 70)") != std::string::npos);

    // The DXF's CROSSINGS layer: a circle at each crossing of both variants.
    const std::vector<std::string> dxf = lines_of(export_dxf(scene, solution));
    std::vector<Vec2> circles;
    for (std::size_t i = 0; i + 1 < dxf.size(); ++i) {
        if (dxf[i] != "0" || dxf[i + 1] != "CIRCLE") continue;
        std::string layer;
        double x = NAN, y = NAN;
        for (std::size_t j = i + 2; j + 1 < dxf.size() && dxf[j] != "0"; j += 2) {
            if (dxf[j] == "8") layer = dxf[j + 1];
            if (dxf[j] == "10") x = std::stod(dxf[j + 1]);
            if (dxf[j] == "20") y = std::stod(dxf[j + 1]);
        }
        if (layer == "CROSSINGS") circles.push_back({x, y});
    }
    CHECK(circles.size() == solution.turntable_crossings.crossings.size() + solution.reverse_crossings.crossings.size());
    for (const CrossingVariant v : {CrossingVariant::Turntable, CrossingVariant::Reverse}) {
        for (const RouteCrossing& c : solution.crossings(v).crossings) {
            bool found = false;
            for (Vec2 p : circles) found = found || std::hypot(p.x_m - c.at.x_m, p.y_m - c.at.y_m) < 1e-3;
            CHECK(found);
        }
    }
}

TEST_CASE("more routes than the limit: no crossings looked for, and every output says so") {
    Scene scene;
    for (int p = 0; p < 41; ++p)
        scene.pairs.push_back({"P" + std::to_string(p), {-300.0, 20.0 * p, 0.0}, {-300.0, 20.0 * p - 5.0, kPi}});
    for (int d = 0; d < 49; ++d) scene.dumps.push_back({"D" + std::to_string(d), {0.0, 30.0 * d, kPi}});
    const Solution solution = solve(scene);
    REQUIRE(solution.routes.size() == 2009);
    CHECK_FALSE(solution.turntable_crossings.found());
    CHECK(solution.turntable_crossings.not_found ==
          "not looked for: 2009 routes, more than the 2000 whose crossings are found");
    CHECK(report_table(solution).find("with a turntable: not looked for: 2009 routes") != std::string::npos);
    CHECK(nlohmann::json::parse(report_json(solution)).at("crossings").at("turntable").at("not_found") ==
          solution.turntable_crossings.not_found);
    CHECK(report_csv(solution).find(",,crossings turntable,\"not looked for: 2009 routes, more than the 2000") != std::string::npos);
}

TEST_CASE("more crossings than an output lists: the first are listed, the rest counted, and each output says so") {
    const Scene scene = load_project(kDemo).scene;
    Solution solution = solve(scene);
    // The demo's turntable crossings over and over, as a site of a thousand
    // routes through one pad has them: more than the JSON lists.
    RouteCrossings& c = solution.turntable_crossings;
    REQUIRE(c.crossings.size() == 2);
    const std::vector<RouteCrossing> two = c.crossings;
    while (c.crossings.size() < kCrossingsListedInJson + 5) c.crossings.insert(c.crossings.end(), two.begin(), two.end());
    const std::size_t total = c.crossings.size();
    CHECK(unlisted_words(c, kCrossingsListed) ==
          "2000 of " + std::to_string(total) + " crossings and 0 shared stretches are listed, the first by route");
    CHECK(unlisted_words(solution.reverse_crossings, kCrossingsListed) == "");

    const nlohmann::json json = nlohmann::json::parse(report_json(solution));
    const auto& jt = json.at("crossings").at("turntable");
    CHECK(jt.at("count") == total);
    CHECK(jt.at("crossings_listed") == kCrossingsListedInJson);
    CHECK(jt.at("crossings").size() == kCrossingsListedInJson);
    CHECK(jt.at("crossings").back().at("x_m").get<double>() == c.crossings[kCrossingsListedInJson - 1].at.x_m);
    const auto& jr = json.at("crossings").at("reverse");
    CHECK(jr.at("crossings").size() == solution.reverse_crossings.crossings.size());
    CHECK(jr.at("crossings_listed") == solution.reverse_crossings.crossings.size());

    const std::string html = report_html(scene, solution, {"demo", "", {}});
    const std::string said = "2000 of " + std::to_string(total) + " crossings and 0 shared stretches are listed";
    CHECK(html.find(said) != std::string::npos);
    std::size_t listed = 0;
    for (std::size_t at = html.find("(below 70) at ("); at != std::string::npos; at = html.find("(below 70) at (", at + 1))
        ++listed;
    CHECK(listed == kCrossingsListed + solution.reverse_crossings.flagged);

    const std::vector<std::string> dxf = lines_of(export_dxf(scene, solution));
    std::size_t rings = 0;
    bool note = false;
    for (std::size_t i = 0; i + 1 < dxf.size(); ++i) {
        if (dxf[i] != "0" || (dxf[i + 1] != "CIRCLE" && dxf[i + 1] != "TEXT")) continue;
        std::string layer, text;
        for (std::size_t j = i + 2; j + 1 < dxf.size() && dxf[j] != "0"; j += 2) {
            if (dxf[j] == "8") layer = dxf[j + 1];
            if (dxf[j] == "1") text = dxf[j + 1];
        }
        if (layer != "CROSSINGS") continue;
        rings += dxf[i + 1] == "CIRCLE";
        note = note || text == "turntable: " + said + ", the first by route";
    }
    CHECK(rings == kCrossingsListed + solution.reverse_crossings.crossings.size());
    CHECK(note);
}
