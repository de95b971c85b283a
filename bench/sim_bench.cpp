// The simulator's speed: simulated seconds per wall second (the real-time factor), which the
// assist and demo runs depend on. Names are those scripts/bench_report.py reads.
//
//   BM_SimHover60s    take-off, then 60 s of hover without commands, on iros-column (default
//                     SimConfig: wander, sensor noise; 5 ms physics steps, 20 Hz telemetry)
//   BM_SimTransit     take-off, flight behind the cardboard shaft (the tether wraps two edges,
//                     contacts slide), back beside it and landing, on iros-column
//
// Counter real_time_factor: simulated seconds / wall seconds. The simulator's construction
// (the map's distance field) is left out of the timing.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "sim/sim_test_support.hpp"
#include "tava/scenario/scenario.hpp"
#include "tava/sim/tethered_uav_sim.hpp"

namespace tava {
namespace {

constexpr double kHoverSeconds = 60.0;
constexpr double kAcceptanceRadius =
    0.3;                              // metres, below the 0.4 m of [Xiao2018loc: reported results]
constexpr double kLegTimeout = 60.0;  // simulated seconds per waypoint

const Scenario& iros_column() {
  static const Scenario scenario =
      load_scenario(std::string(TAVA_SOURCE_DIR) + "/scenarios/iros-column.yaml");
  return scenario;
}

const VoxelMap& iros_column_map() {
  static const VoxelMap map = build_map(iros_column());
  return map;
}

TetheredUavSim make_sim() {
  const Scenario& scenario = iros_column();
  return TetheredUavSim(iros_column_map(), scenario.ugv.reel_position(), scenario.uav.radius,
                        scenario.uav.max_tether_length, RateLimits{}, SimConfig{});
}

void report(benchmark::State& state, double simulated_seconds) {
  state.counters["real_time_factor"] =
      benchmark::Counter(simulated_seconds, benchmark::Counter::kIsRate);
  state.counters["simulated_s"] =
      benchmark::Counter(simulated_seconds, benchmark::Counter::kAvgIterations);
}

void BM_SimHover60s(benchmark::State& state) {
  double simulated = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    TetheredUavSim sim = make_sim();
    state.ResumeTiming();
    test_support::take_off(sim);
    const double end = sim.time() + kHoverSeconds;
    while (sim.time() < end) {
      sim.advance();
      benchmark::DoNotOptimize(sim.latest_telemetry());
    }
    simulated += sim.time();
  }
  report(state, simulated);
}
BENCHMARK(BM_SimHover60s)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SimTransit(benchmark::State& state) {
  const std::vector<Vec3> path = {{1.0, 2.5, 1.2},  {1.65, 2.55, 1.2}, {2.5, 2.5, 1.2},
                                  {2.8, 1.65, 1.2}, {2.5, 2.5, 1.2},   {1.65, 2.55, 1.2},
                                  {1.0, 2.5, 1.2}};
  double simulated = 0.0;
  std::size_t events = 0;
  for (auto _ : state) {
    state.PauseTiming();
    TetheredUavSim sim = make_sim();
    state.ResumeTiming();
    test_support::take_off(sim);
    for (const Vec3& waypoint : path) {
      test_support::fly_to(sim, waypoint, kAcceptanceRadius, kLegTimeout);
    }
    sim.land();
    while (sim.state() == FlightState::kLanding) {
      sim.advance();
      benchmark::DoNotOptimize(sim.latest_telemetry());
    }
    simulated += sim.time();
    events += sim.events().size();
  }
  report(state, simulated);
  state.counters["events"] =
      benchmark::Counter(static_cast<double>(events), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SimTransit)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace tava
