// Mean Value Analysis of the haul cycle, against a case worked by hand, the
// machine-repairman formula, and the product-form solution itself: every
// way the trucks can stand among the stations enumerated, each weighted by
// its product-form probability, and the throughput, utilisations and mean
// trucks at each station summed from them. Bad input is refused with its
// range.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "haulpath/fleet/closed_cycle_mva.h"

using namespace haulpath;

namespace {

struct ProductForm {
    double per_s = 0.0;
    std::vector<double> trucks;       // mean at each station
    std::vector<double> busy;         // share of time a queue station's server is busy
};

// Every composition of `n` trucks over the stations, weighted by
// prod over queues D^k, over delays Z^k / k!.
ProductForm enumerate(const std::vector<CycleStation>& stations, int n) {
    const std::size_t k = stations.size();
    const auto weight_sum = [&](int trucks, std::vector<double>* mean, std::vector<double>* busy) {
        std::vector<int> at(k, 0);
        double g = 0.0;
        std::function<void(std::size_t, int)> place = [&](std::size_t i, int left) {
            if (i + 1 == k) {
                at[i] = left;
                double w = 1.0;
                for (std::size_t j = 0; j < k; ++j) {
                    w *= std::pow(stations[j].service_s, at[j]);
                    if (stations[j].kind == StationKind::Delay) w /= std::tgamma(at[j] + 1.0);
                }
                g += w;
                for (std::size_t j = 0; mean && j < k; ++j) {
                    (*mean)[j] += w * at[j];
                    (*busy)[j] += at[j] > 0 ? w : 0.0;
                }
                return;
            }
            for (int c = 0; c <= left; ++c) {
                at[i] = c;
                place(i + 1, left - c);
            }
        };
        place(0, trucks);
        return g;
    };
    ProductForm out;
    out.trucks.assign(k, 0.0);
    out.busy.assign(k, 0.0);
    const double g = weight_sum(n, &out.trucks, &out.busy);
    for (std::size_t j = 0; j < k; ++j) {
        out.trucks[j] /= g;
        out.busy[j] /= g;
    }
    // Throughput through a queue station of demand D: its busy share over D.
    out.per_s = weight_sum(n - 1, nullptr, nullptr) / g;
    return out;
}

}  // namespace

TEST_CASE("one loader and a haul, worked by hand: 60 s loading, 120 s out and back") {
    const std::vector<CycleStation> cycle = {{"loader", StationKind::Queue, 60.0}, {"haul", StationKind::Delay, 120.0}};
    const CycleAnalysis a = mean_value_analysis(cycle, 3);
    REQUIRE(a.ok());
    REQUIRE(a.points.size() == 3);
    // One truck: never waits; a cycle of 180 s, 20 an hour.
    CHECK(a.points[0].cycle_s == doctest::Approx(180.0));
    CHECK(a.points[0].cycles_per_h == doctest::Approx(20.0));
    CHECK(a.points[0].stations[0].wait_s == doctest::Approx(0.0));
    // Two: it finds 1/3 of a truck at the loader, R = 60 x 4/3 = 80 s; a cycle
    // of 200 s each, 36 an hour; the loader busy 0.6 of the time.
    CHECK(a.points[1].cycle_s == doctest::Approx(200.0));
    CHECK(a.points[1].cycles_per_h == doctest::Approx(36.0));
    CHECK(a.points[1].stations[0].wait_s == doctest::Approx(20.0));
    CHECK(a.points[1].stations[0].utilisation == doctest::Approx(0.6));
    // The machine-repairman formula (one server, n sources thinking Z):
    // X = (1 - p0) / D, p0 = 1 / sum_k n!/(n-k)! (D/Z)^k.
    for (int n = 1; n <= 3; ++n) {
        double sum = 0.0, falling = 1.0;
        for (int j = 0; j <= n; ++j) {
            sum += falling * std::pow(0.5, j);
            falling *= n - j;
        }
        CHECK(a.points[static_cast<std::size_t>(n) - 1].cycles_per_h == doctest::Approx(3600.0 * (1.0 - 1.0 / sum) / 60.0));
    }
}

TEST_CASE("a loader, a crusher dump and the haul: MVA equals the product form, enumerated, for 1 to 8 trucks") {
    const std::vector<CycleStation> cycle = {{"loader", StationKind::Queue, 150.0},
                                             {"dump", StationKind::Queue, 95.0},
                                             {"haul out", StationKind::Delay, 420.0},
                                             {"haul back", StationKind::Delay, 300.0}};
    const CycleAnalysis a = mean_value_analysis(cycle, 8);
    REQUIRE(a.ok());
    for (int n = 1; n <= 8; ++n) {
        CAPTURE(n);
        const CyclePoint& p = a.points[static_cast<std::size_t>(n) - 1];
        const ProductForm exact = enumerate(cycle, n);
        CHECK(p.cycles_per_h == doctest::Approx(3600.0 * exact.per_s).epsilon(1e-10));
        double trucks = 0.0;
        for (std::size_t j = 0; j < cycle.size(); ++j) {
            CHECK(p.stations[j].trucks == doctest::Approx(exact.trucks[j]).epsilon(1e-10));
            trucks += p.stations[j].trucks;
            if (cycle[j].kind == StationKind::Queue) {
                CHECK(p.stations[j].utilisation == doctest::Approx(exact.busy[j]).epsilon(1e-10));
                // Little's law at the station: trucks there = throughput x time there.
                CHECK(p.stations[j].wait_s + cycle[j].service_s ==
                      doctest::Approx(exact.trucks[j] / exact.per_s).epsilon(1e-10));
            } else {
                CHECK(p.stations[j].wait_s == 0.0);
            }
        }
        CHECK(trucks == doctest::Approx(n));
        // Never above the bounds: n trucks over the bare cycle, or the busiest server flat out.
        CHECK(p.cycles_per_h <= 3600.0 * n / (150.0 + 95.0 + 720.0) + 1e-9);
        CHECK(p.cycles_per_h <= 3600.0 / 150.0 + 1e-9);
    }
    // Many trucks: the loader is the bottleneck, busy all the time.
    const CycleAnalysis many = mean_value_analysis(cycle, 60);
    CHECK(many.points.back().stations[0].utilisation == doctest::Approx(1.0).epsilon(1e-6));
    CHECK(many.points.back().cycles_per_h == doctest::Approx(24.0).epsilon(1e-6));
}

TEST_CASE("a cycle MVA cannot analyse is refused with the value and its range") {
    const std::vector<CycleStation> cycle = {{"loader", StationKind::Queue, 60.0}, {"haul", StationKind::Delay, 120.0}};
    CHECK(mean_value_analysis(cycle, 0).error == "trucks: must be from 1 to 1000, got 0");
    CHECK(mean_value_analysis(cycle, 1001).error == "trucks: must be from 1 to 1000, got 1001");
    CHECK(mean_value_analysis({}, 3).error == "stations: the cycle has none");
    CHECK(mean_value_analysis({{"loader", StationKind::Queue, -5.0}}, 3).error ==
          "station loader: service time must be from 0 to 1e+06 s, got -5");
    CHECK(mean_value_analysis({{"loader", StationKind::Queue, NAN}}, 3).error ==
          "station loader: service time must be from 0 to 1e+06 s, got nan");
    CHECK(mean_value_analysis({{"loader", StationKind::Queue, 0.0}, {"haul", StationKind::Delay, 0.0}}, 3).error ==
          "stations: a cycle of no time at all (every service time is 0)");
    CHECK(mean_value_analysis(cycle, 0).points.empty());
}
