#include "haulpath/fleet/closed_cycle_mva.h"

#include <cmath>
#include <cstdio>

namespace haulpath {

namespace {

std::string shown(double value) {
    char text[48];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string problem(const std::vector<CycleStation>& stations, int trucks) {
    if (trucks < 1 || trucks > kMaxCycleTrucks)
        return "trucks: must be from 1 to " + std::to_string(kMaxCycleTrucks) + ", got " + std::to_string(trucks);
    if (stations.empty()) return "stations: the cycle has none";
    if (stations.size() > static_cast<std::size_t>(kMaxCycleStations))
        return "stations: at most " + std::to_string(kMaxCycleStations) + ", got " + std::to_string(stations.size());
    double total_s = 0.0;
    for (const CycleStation& s : stations) {
        if (!(s.service_s >= 0.0 && s.service_s <= kMaxServiceS))
            return "station " + s.name + ": service time must be from 0 to " + shown(kMaxServiceS) + " s, got " +
                   shown(s.service_s);
        total_s += s.service_s;
    }
    if (!(total_s > 0.0)) return "stations: a cycle of no time at all (every service time is 0)";
    return "";
}

}  // namespace

CycleAnalysis mean_value_analysis(const std::vector<CycleStation>& stations, int trucks) {
    CycleAnalysis analysis;
    analysis.error = problem(stations, trucks);
    if (!analysis.ok()) return analysis;
    const std::size_t k = stations.size();
    // Mean trucks at each station with one truck fewer: the arrival theorem
    // says an arriving truck finds the network as it is with itself away.
    std::vector<double> queue(k, 0.0), residence_s(k, 0.0);
    analysis.points.reserve(static_cast<std::size_t>(trucks));
    for (int n = 1; n <= trucks; ++n) {
        double cycle_s = 0.0;
        for (std::size_t i = 0; i < k; ++i) {
            const CycleStation& s = stations[i];
            residence_s[i] = s.kind == StationKind::Delay ? s.service_s : s.service_s * (1.0 + queue[i]);
            cycle_s += residence_s[i];
        }
        const double per_s = n / cycle_s;  // Little's law over the whole cycle
        CyclePoint point;
        point.trucks = n;
        point.cycle_s = cycle_s;
        point.cycles_per_h = 3600.0 * per_s;
        point.stations.resize(k);
        for (std::size_t i = 0; i < k; ++i) {
            queue[i] = per_s * residence_s[i];
            StationLoad& load = point.stations[i];
            load.utilisation = per_s * stations[i].service_s;
            load.wait_s = residence_s[i] - stations[i].service_s;
            load.trucks = queue[i];
        }
        analysis.points.push_back(std::move(point));
    }
    return analysis;
}

}  // namespace haulpath
