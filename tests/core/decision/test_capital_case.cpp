// The turntable's capital case per dump and for the site, against figures
// worked by hand from a solution whose routes' costs are set: each route's
// trips a year by its share, the operating saving, the energy of turning
// each truck, the net saving, NPV, IRR and payback, and what is said of a
// turntable that never pays back. And on the demo: the case's operating
// saving is the annual saving the table shows.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "haulpath/decision/decision.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/solve.h"
#include "test_files.h"

using namespace haulpath;

namespace {

RouteResult route(const std::string& pair, const std::string& dump, double share, double reverse_cost,
                  double turntable_cost, double rotation_s) {
    RouteResult r;
    r.pair = pair;
    r.dump = dump;
    r.trip_share = share;
    r.reverse.cost = reverse_cost;
    r.turntable.cost = turntable_cost;
    r.turntable.rotation_s = rotation_s;
    r.saving.cost = reverse_cost - turntable_cost;
    return r;
}

// Two dumps; 100,000 trips a year over shares 1 + 1 + 2 + 1 (the last route
// left out): 20,000 trips a share.
struct Worked {
    Scene scene;
    Solution solution;
    Worked() {
        scene.dumps = {{"Front", {}}, {"Rear", {}}};
        scene.costs.currency = "USD";
        CapitalParams& c = scene.capital;
        c.turntable_price = 1'000'000.0;
        c.installation_civil = 200'000.0;
        c.life_years = 10.0;
        c.maintenance_per_year = 20'000.0;
        c.motor_power_kw = 100.0;
        c.electricity_per_kwh = 0.30;
        c.discount_rate_pct = 8.0;
        c.price_basis = "Quote 7";
        solution.routes = {route("West", "Front", 1.0, 12.0, 4.0, 36.0), route("East", "Front", 1.0, 10.0, 5.0, 18.0),
                           route("West", "Rear", 2.0, 6.0, 5.5, 72.0), route("East", "Rear", 1.0, 0.0, 0.0, 0.0)};
        solution.routes[3].error = "reversing: no clear path";
        solution.annual.trips = 100'000.0;
        solution.annual.left_out = {"East -> Rear: reversing: no clear path"};
    }
};

}  // namespace

TEST_CASE("a dump that pays back: its saving, running costs, NPV, IRR and payback worked by hand") {
    const Worked w;
    const Decision d = decide(w.scene, w.solution);
    CHECK(d.currency == "USD");
    CHECK(d.price_basis == "Quote 7");
    REQUIRE(d.left_out.size() == 1);
    REQUIRE(d.dumps.size() == 2);
    const CapitalCase& front = d.dumps[0];
    CHECK(front.name == "Front");
    CHECK(front.capital == 1'200'000.0);
    // 20,000 trips on each route: 40,000.
    CHECK(front.trips_per_year == doctest::Approx(40'000.0));
    // 20,000 x 12 + 20,000 x 10; 20,000 x 4 + 20,000 x 5.
    CHECK(front.reverse_cost_per_year == doctest::Approx(440'000.0));
    CHECK(front.turntable_cost_per_year == doctest::Approx(180'000.0));
    CHECK(front.operating_saving_per_year == doctest::Approx(260'000.0));
    // 20,000 x (36 + 18) s = 300 h at 100 kW = 30,000 kWh, at 0.30 = 9,000.
    CHECK(front.rotation_h_per_year == doctest::Approx(300.0));
    CHECK(front.energy_kwh_per_year == doctest::Approx(30'000.0));
    CHECK(front.energy_per_year == doctest::Approx(9'000.0));
    // 260,000 - 20,000 - 9,000.
    CHECK(front.net_saving_per_year == doctest::Approx(231'000.0));
    REQUIRE(front.flows.size() == 11);
    CHECK(front.flows[0] == -1'200'000.0);
    CHECK(front.flows[10] == doctest::Approx(231'000.0));
    // -1,200,000 + 231,000 x (1 - 1.08^-10) / 0.08 = -1,200,000 + 231,000 x 6.7100814.
    CHECK(front.npv == doctest::Approx(-1'200'000.0 + 231'000.0 * 6.710081399).epsilon(1e-9));
    CHECK(front.cumulative_discounted.back() == doctest::Approx(front.npv));
    // 1,200,000 / 231,000 = 5.195 years.
    REQUIRE(front.simple_payback_years);
    CHECK(*front.simple_payback_years == doctest::Approx(1'200'000.0 / 231'000.0));
    REQUIRE(front.discounted_payback_years);
    REQUIRE(front.irr.rate);
    // 231,000 x annuity(r, 10) = 1,200,000 at r = 14.05%: the NPV there is zero.
    double at_irr = -1'200'000.0;
    for (int t = 1; t <= 10; ++t) at_irr += 231'000.0 / std::pow(1.0 + *front.irr.rate, t);
    CHECK(std::fabs(at_irr) < 1e-3);
    CHECK(*front.irr.rate == doctest::Approx(0.1405).epsilon(1e-3));
    CHECK(payback_text(front).rfind("pays back in 5.2 years (", 0) == 0);
    CHECK(payback_text(front).find(" discounted at 8%)") != std::string::npos);
    CHECK(return_text(front) == "IRR 14.1%");
    // The two variants' discounted costs cross where it pays back.
    const std::size_t year = static_cast<std::size_t>(std::ceil(*front.discounted_payback_years));
    CHECK(front.turntable_cost_discounted[year - 1] > front.reverse_cost_discounted[year - 1]);
    CHECK(front.turntable_cost_discounted[year] <= front.reverse_cost_discounted[year]);
    CHECK(front.reverse_cost_discounted[1] == doctest::Approx(440'000.0 / 1.08));
    CHECK(front.turntable_cost_discounted[1] == doctest::Approx(1'200'000.0 + (180'000.0 + 29'000.0) / 1.08));
}

TEST_CASE("a dump whose turntable costs more to run than it saves never pays back, and says why") {
    const Decision d = decide(Worked().scene, Worked().solution);
    const CapitalCase& rear = d.dumps[1];
    // Only West -> Rear counts: 40,000 trips saving 0.5 each; 40,000 x 72 s =
    // 800 h, 80,000 kWh, 24,000.
    CHECK(rear.trips_per_year == doctest::Approx(40'000.0));
    CHECK(rear.operating_saving_per_year == doctest::Approx(20'000.0));
    CHECK(rear.energy_per_year == doctest::Approx(24'000.0));
    CHECK(rear.net_saving_per_year == doctest::Approx(-24'000.0));
    CHECK_FALSE(rear.simple_payback_years);
    CHECK_FALSE(rear.irr.rate);
    CHECK(payback_text(rear) ==
          "never pays back: its running costs (44,000 a year) are not less than what it saves (20,000 a year), so "
          "the cash flow is at its best in year 0");
    CHECK(return_text(rear) == "no IRR: no year gains: the cash flow never turns positive");
}

TEST_CASE("the site: both turntables together, paid back undiscounted but not within the life once discounted") {
    const Decision d = decide(Worked().scene, Worked().solution);
    const CapitalCase& site = d.site;
    CHECK(site.name == "site");
    CHECK(site.turntables == 2);
    CHECK(site.capital == 2'400'000.0);
    // 231,000 - 24,000.
    CHECK(site.net_saving_per_year == doctest::Approx(207'000.0));
    CHECK(site.npv == doctest::Approx(-2'400'000.0 + 207'000.0 * 6.710081399).epsilon(1e-9));
    REQUIRE_FALSE(site.simple_payback_years);  // 2,400,000 / 207,000 = 11.6 years: past the life
    CHECK(payback_text(site).rfind("does not pay back within its 10-year life: the discounted cash flow is at its "
                                   "best at the end of its life, -1,011,013",
                                   0) == 0);
    // A life of 12: undiscounted it pays back in 11.6 years, discounted not.
    Worked longer;
    longer.scene.capital.life_years = 12.0;
    const CapitalCase twelve = decide(longer.scene, longer.solution).site;
    REQUIRE(twelve.simple_payback_years);
    CHECK(*twelve.simple_payback_years == doctest::Approx(2'400'000.0 / 207'000.0));
    CHECK_FALSE(twelve.discounted_payback_years);
    CHECK(payback_text(twelve).rfind("pays back in 11.6 years, but not within its 12-year life once discounted at 8%", 0) ==
          0);
}

TEST_CASE("on the demo, the case's operating saving is the annual saving the table shows") {
    const Scene scene = load_project(test::kDemo).scene;
    const Solution solution = solve(scene);
    const Decision d = decide(scene, solution);
    CHECK(d.price_basis == kExamplePriceBasis);
    CHECK(d.site.operating_saving_per_year == doctest::Approx(solution.annual.cost).epsilon(1e-9));
    double trips = 0.0;
    for (const CapitalCase& c : d.dumps) trips += c.trips_per_year;
    CHECK(trips == doctest::Approx(solution.annual.trips_counted));
    CHECK(d.site.capital == doctest::Approx(2.0 * (1'800'000.0 + 700'000.0)));
}

TEST_CASE("a dump with a turntable of its own: its price, life, maintenance and motor; the site adds the years up") {
    Worked w;
    // Front's turntable: 1,500,000 and 300,000 of works, 15 years, 30,000 a
    // year, a 200 kW motor; Rear keeps the project's.
    OwnTurntable front_own;
    front_own.dump = "Front";
    front_own.turntable_price = 1'500'000.0;
    front_own.installation_civil = 300'000.0;
    front_own.life_years = 15.0;
    front_own.maintenance_per_year = 30'000.0;
    front_own.motor_power_kw = 200.0;
    w.scene.capital.own = {front_own};
    const Decision d = decide(w.scene, w.solution);
    const CapitalCase& front = d.dumps[0];
    const CapitalCase& rear = d.dumps[1];
    CHECK(front.capital == 1'800'000.0);
    // 300 h at 200 kW = 60,000 kWh, at 0.30 = 18,000; 260,000 - 30,000 - 18,000.
    CHECK(front.energy_kwh_per_year == doctest::Approx(60'000.0));
    CHECK(front.net_saving_per_year == doctest::Approx(212'000.0));
    REQUIRE(front.flows.size() == 16);
    CHECK(front.npv == doctest::Approx(-1'800'000.0 + 212'000.0 * (1.0 - std::pow(1.08, -15.0)) / 0.08).epsilon(1e-9));
    // Rear as before: the project's figures.
    CHECK(rear.capital == 1'200'000.0);
    CHECK(rear.flows.size() == 11);
    CHECK(rear.net_saving_per_year == doctest::Approx(-24'000.0));
    // The site: both capitals in year 0; years 1 to 10 both flows, 11 to 15 Front's alone.
    const CapitalCase& site = d.site;
    CHECK(site.capital == 3'000'000.0);
    CHECK(site.life_years == 15.0);
    REQUIRE(site.flows.size() == 16);
    CHECK(site.flows[0] == -3'000'000.0);
    CHECK(site.flows[10] == doctest::Approx(212'000.0 - 24'000.0));
    CHECK(site.flows[11] == doctest::Approx(212'000.0));
    CHECK(site.npv == doctest::Approx(front.npv + rear.npv).epsilon(1e-12));
    // Its discounted costs: each dump's, the capitals once.
    CHECK(site.turntable_cost_discounted[0] == doctest::Approx(3'000'000.0));
    CHECK(site.reverse_cost_discounted[15] ==
          doctest::Approx(front.reverse_cost_discounted[15] + rear.reverse_cost_discounted[10]));
    CHECK(site.turntable_cost_discounted[15] - site.reverse_cost_discounted[15] ==
          doctest::Approx(-site.cumulative_discounted[15]).epsilon(1e-9));
    // The own figures that are not given are the project's.
    OwnTurntable price_only;
    price_only.dump = "Rear";
    price_only.turntable_price = 400'000.0;
    w.scene.capital.own = {price_only};
    const CapitalParams at = capital_at(w.scene.capital, "Rear");
    CHECK(at.turntable_price == 400'000.0);
    CHECK(at.installation_civil == 200'000.0);
    CHECK(at.life_years == 10.0);
    CHECK(decide(w.scene, w.solution).dumps[1].capital == 600'000.0);
    CHECK(decide(w.scene, w.solution).dumps[0].capital == 1'200'000.0);
}
