// The decision's sensitivity on the demo, against arithmetic done here: a
// price half as high again costs half the two turntables' price more in year
// 0; half the trips halve the savings and the energy but not the
// maintenance; a dearer litre adds its price times the litres saved (the
// demo's reverse points are pinned, so no path moves); and the NPV falls as
// the discount rate rises.
#include <doctest/doctest.h>

#include "haulpath/decision/capital_sensitivity.h"
#include "haulpath/decision/decision.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/solve.h"
#include "test_files.h"

using namespace haulpath;

namespace {

const CapitalSensitivityCase& find_case(const std::vector<CapitalSensitivityGroup>& groups, const std::string& group,
                                        const std::string& label) {
    for (const CapitalSensitivityGroup& g : groups)
        if (g.assumption == group)
            for (const CapitalSensitivityCase& c : g.cases)
                if (c.label == label) return c;
    FAIL("no case " << group << " / " << label);
    throw 0;
}

}  // namespace

TEST_CASE("the decision's sensitivity on the demo, against the arithmetic of each assumption") {
    const Scene scene = load_project(test::kDemo).scene;
    const Solution solution = solve(scene);
    const Decision project = decide(scene, solution);
    const std::vector<CapitalSensitivityGroup> groups = capital_sensitivity(scene, solution);
    REQUIRE(groups.size() == 4);
    for (const CapitalSensitivityGroup& g : groups) {
        int projects = 0;
        for (const CapitalSensitivityCase& c : g.cases) projects += c.project ? 1 : 0;
        CHECK(projects == 1);
    }
    // The project's own case in each group is the project.
    const CapitalSensitivityCase& same = find_case(groups, "Turntable price", "x 1");
    CHECK(same.project);
    CHECK(same.npv == doctest::Approx(project.site.npv));

    // Two turntables, each 1,800,000 x 0.5 dearer: 1,800,000 more in year 0.
    CHECK(find_case(groups, "Turntable price", "x 1.5").npv == doctest::Approx(project.site.npv - 1'800'000.0));
    CHECK(find_case(groups, "Turntable price", "x 0.5").npv == doctest::Approx(project.site.npv + 1'800'000.0));

    // Half the trips: half the operating saving and half the energy, the
    // same maintenance.
    const CapitalCase& site = project.site;
    CHECK(find_case(groups, "Trips a year", "x 0.5").net_saving_per_year ==
          doctest::Approx(0.5 * (site.operating_saving_per_year - site.energy_per_year) - site.maintenance_per_year));

    // A litre 50% dearer: the litres saved a year times half the price more.
    CHECK(find_case(groups, "Fuel price", "x 1.5").net_saving_per_year ==
          doctest::Approx(site.net_saving_per_year + 0.5 * scene.costs.per_litre_fuel * solution.annual.fuel_l));

    // The OBPR's rates: the NPV falls as the rate rises; 7% is the project's.
    const double at3 = find_case(groups, "Discount rate", "3%").npv, at7 = find_case(groups, "Discount rate", "7%").npv,
                 at10 = find_case(groups, "Discount rate", "10%").npv;
    CHECK(at3 > at7);
    CHECK(at7 > at10);
    CHECK(find_case(groups, "Discount rate", "7%").project);
    CHECK(at7 == doctest::Approx(project.site.npv));
    // The undiscounted payback does not hang on the rate.
    CHECK(*find_case(groups, "Discount rate", "10%").payback_years == doctest::Approx(*site.simple_payback_years));

    // A project rate that is none of the three is listed as its own case.
    Scene other = scene;
    other.capital.discount_rate_pct = 5.5;
    const std::vector<CapitalSensitivityGroup> with_own = capital_sensitivity(other, solution);
    CHECK(find_case(with_own, "Discount rate", "5.5%").project);
    CHECK(with_own[1].cases.size() == 4);
}

TEST_CASE("the fuel price's cases cost the trips again exactly as solving again does, and solve again when money picks the paths") {
    Scene scene = load_project(test::kDemo).scene;
    REQUIRE_FALSE(costs_choose_paths(scene));
    const Solution solution = solve(scene);
    Scene dearer = scene;
    dearer.costs.per_litre_fuel *= 1.5;
    const Solution again = solve(dearer), costed = recosted(dearer, solution);
    REQUIRE(again.routes.size() == costed.routes.size());
    for (std::size_t i = 0; i < again.routes.size(); ++i) {
        CHECK(costed.routes[i].turntable.cost == doctest::Approx(again.routes[i].turntable.cost).epsilon(1e-12));
        CHECK(costed.routes[i].reverse.cost == doctest::Approx(again.routes[i].reverse.cost).epsilon(1e-12));
        CHECK(costed.routes[i].saving.cost == doctest::Approx(again.routes[i].saving.cost).epsilon(1e-12));
    }
    CHECK(costed.annual.cost == doctest::Approx(again.annual.cost).epsilon(1e-12));
    const double npv_again = decide(dearer, again).site.npv;
    const std::vector<CapitalSensitivityGroup> groups = capital_sensitivity(scene, solution);
    CHECK(find_case(groups, "Fuel price", "x 1.5").npv == doctest::Approx(npv_again).epsilon(1e-12));

    // The cheapest reverse point weighs the litre: its cases are solved again.
    scene.solver.reverse_point = ReversePointRule::Cheapest;
    CHECK(costs_choose_paths(scene));
    const Solution cheapest = solve(scene);
    Scene cheaper = scene;
    cheaper.costs.per_litre_fuel *= 0.5;
    const double npv_cheaper = decide(cheaper, solve(cheaper)).site.npv;
    CHECK(find_case(capital_sensitivity(scene, cheapest), "Fuel price", "x 0.5").npv ==
          doctest::Approx(npv_cheaper).epsilon(1e-12));
}
