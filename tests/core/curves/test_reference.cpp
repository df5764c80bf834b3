// Against a peer's answers: OMPL 1.5.2's shortest Dubins and Reeds-Shepp lengths
// for 1,500 pose pairs, traps included (tests/data/README.md).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "haulpath/curves/dubins.h"
#include "haulpath/curves/one_cusp.h"
#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

struct Row {
    std::string kind;
    Pose from, to;
    double turning_radius_m;
    double dubins_length_m;
    double reeds_shepp_length_m;
};

std::vector<Row> load_rows() {
    std::ifstream in(std::string(HAULPATH_TEST_DATA_DIR) + "/dubins_reeds_shepp_ompl.csv");
    REQUIRE(in.good());
    std::vector<Row> rows;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string cell;
        std::vector<std::string> cells;
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        REQUIRE(cells.size() == 10);
        auto num = [&](int i) { return std::stod(cells[i]); };
        rows.push_back({cells[0],
                        {num(1), num(2), heading_from_bearing_rad(num(3))},
                        {num(4), num(5), heading_from_bearing_rad(num(6))},
                        num(7), num(8), num(9)});
    }
    return rows;
}

}  // namespace

TEST_CASE("shortest Dubins lengths match the reference on all 1,500 rows, traps included") {
    const std::vector<Row> rows = load_rows();
    REQUIRE(rows.size() == 1500);
    int traps = 0;
    for (const Row& row : rows) {
        CAPTURE(row.kind);
        const Path path = dubins_shortest_path(row.from, row.to, row.turning_radius_m, WordSet::All);
        // The reference prints to 1e-9 m.
        CHECK(std::fabs(path.length_m() - row.dubins_length_m) < 1e-6);
        CHECK_POSE_REACHED(path.end_pose(), row.to);
        CHECK(dubins_shortest_length_m(row.from, row.to, row.turning_radius_m, WordSet::Paper) >=
              row.dubins_length_m - 1e-6);
        if (row.kind != "random") ++traps;
    }
    CHECK(traps == 300);
}

TEST_CASE("no one-cusp approach is shorter than the reference Reeds-Shepp length") {
    Rng rng(21);
    for (const Row& row : load_rows()) {
        const double r = row.turning_radius_m;
        for (WordSet set : {WordSet::All, WordSet::Paper}) {
            const ReverseApproach a = reverse_approach_paper(row.from, row.to, r, set);
            CHECK(a.forward.length_m() + a.reverse.length_m() >= row.reeds_shepp_length_m - 1e-6);
            CHECK_POSE_REACHED(a.reverse.end_pose(), row.to);
        }
        const Pose pinned{row.to.x_m + rng.uniform(-60.0, 60.0), row.to.y_m + rng.uniform(-60.0, 60.0),
                          rng.uniform(0.0, kTwoPi)};
        const ReverseApproach p = reverse_approach_pinned(row.from, pinned, row.to, r, WordSet::All);
        CHECK(p.forward.length_m() + p.reverse.length_m() >= row.reeds_shepp_length_m - 1e-6);
    }
}
