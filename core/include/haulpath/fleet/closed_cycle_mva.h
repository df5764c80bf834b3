#pragma once
// The haul cycle as a closed queueing network: a fixed number of trucks go
// round and round, each station a single server they queue at first come
// first served (a loader, a dump) or a delay all pass through at once (the
// haul out and back). Exact Mean Value Analysis (Reiser and Lavenberg, "Mean
// value analysis of closed multichain queuing networks", J. ACM 27(2),
// 1980) gives, for every number of trucks from one up, the throughput, each
// station's utilisation and the mean wait in its queue. It is exact when the
// network has product form (exponential service at the single servers), and
// the model mining fleet tools start from; a simulation (to come) takes the
// variability the exponential assumes away.
#include <string>
#include <vector>

namespace haulpath {

enum class StationKind {
    Queue,  // one truck served at a time, the others wait
    Delay,  // every truck passes at once: no queue
};

struct CycleStation {
    std::string name;
    StationKind kind = StationKind::Queue;
    double service_s = 0.0;  // mean time a truck spends in service there, each cycle
};

struct StationLoad {
    double utilisation = 0.0;  // the share of time a single server is busy; for a delay, trucks there on average
    double wait_s = 0.0;       // mean time a truck waits before its service
    double trucks = 0.0;       // mean trucks there, waiting or served
};

struct CyclePoint {
    int trucks = 0;
    double cycle_s = 0.0;            // mean time of one cycle, queues included
    double cycles_per_h = 0.0;       // the fleet's throughput
    std::vector<StationLoad> stations;  // in the order given
};

struct CycleAnalysis {
    // One a number of trucks, 1 to the number asked; empty with `error`.
    std::vector<CyclePoint> points;
    // Why there are no points, naming the value and its allowed range:
    // "trucks: must be from 1 to 1000, got 0".
    std::string error;
    bool ok() const { return error.empty(); }
};

// The most trucks analysed: past any fleet a crusher serves.
inline constexpr int kMaxCycleTrucks = 1000;
inline constexpr int kMaxCycleStations = 1000;
inline constexpr double kMaxServiceS = 1e6;

CycleAnalysis mean_value_analysis(const std::vector<CycleStation>& stations, int trucks);

}  // namespace haulpath
