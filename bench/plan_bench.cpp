// The min-risk field beside the plain 26-connected Dijkstra on the same grid
// (docs/architecture.md). Names are those scripts/bench_report.py reads.
//
//   BM_MinRiskFieldIndoor     indoor-mockup at 0.1 m from the hover point above the reel: 27
//                             direction components per voxel, all seven risk elements, the
//                             tether label (contacts, static length) in the search; one thread.
//   BM_PlainDijkstraIndoor    the same grid and moves, one state per voxel, additive cost.
//   BM_MinRiskFieldIndoorReference  the first, straightforward version of the min-risk field
//                             (src/plan/risk_search_reference.hpp), on the same inputs.

#include <benchmark/benchmark.h>

#include <string>

#include "plan/risk_search_reference.hpp"
#include "tava/map/distance_field.hpp"
#include "tava/map/inflation.hpp"
#include "tava/map/visibility_field.hpp"
#include "tava/plan/plain_search.hpp"
#include "tava/plan/risk_costs.hpp"
#include "tava/plan/risk_search.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava {
namespace {

struct IndoorWorld {
  Scenario scenario;
  VoxelMap map;
  ScalarField distance;
  ScalarField visibility;
  InflatedMask free;
  Vec3 start;
};

const IndoorWorld& indoor() {
  static const IndoorWorld world = [] {
    IndoorWorld built;
    built.scenario = load_scenario(std::string(TAVA_SOURCE_DIR) + "/scenarios/indoor-mockup.yaml");
    built.map = build_map(built.scenario);
    built.distance = compute_distance_field(built.map);
    built.visibility = compute_visibility_field(built.map, built.scenario.map.visibility);
    built.free = inflate_obstacles(built.map, built.distance, built.scenario.uav.radius);
    built.start =
        built.scenario.ugv.reel_position() + Vec3(0.0, 0.0, built.scenario.uav.hover_height);
    return built;
  }();
  return world;
}

// Times one min-risk search over the indoor world with all elements; `search` runs it and
// returns the number of components it expanded.
template <typename Search>
void time_min_risk_field(benchmark::State& state, const Search& search) {
  const IndoorWorld& world = indoor();
  const RiskModel model(world.scenario.risk);
  const RiskStepCosts costs(model, world.distance, world.visibility, world.scenario.uav.radius);
  RiskSearchConfig config;
  config.max_risk = model.max_risk();  // the cap plan_task searches with
  config.contacts.max_tether_length = world.scenario.uav.max_tether_length;
  std::size_t expanded = 0;
  for (auto _ : state) {
    expanded = search(world, costs, config);
    benchmark::DoNotOptimize(expanded);
  }
  state.counters["expanded_states"] = static_cast<double>(expanded);
}

void BM_MinRiskFieldIndoor(benchmark::State& state) {
  time_min_risk_field(state, [](const IndoorWorld& world, const RiskStepCosts& costs,
                                const RiskSearchConfig& config) {
    return compute_risk_field(world.map, world.free, world.scenario.ugv.reel_position(),
                              world.start, costs, config)
        .expanded_count();
  });
}
BENCHMARK(BM_MinRiskFieldIndoor)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_MinRiskFieldIndoorReference(benchmark::State& state) {
  time_min_risk_field(state, [](const IndoorWorld& world, const RiskStepCosts& costs,
                                const RiskSearchConfig& config) {
    return plan_detail::reference::reference_risk_field(world.map, world.free,
                                                        world.scenario.ugv.reel_position(),
                                                        world.start, costs, config)
        .expanded;
  });
}
BENCHMARK(BM_MinRiskFieldIndoorReference)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_PlainDijkstraIndoor(benchmark::State& state) {
  const IndoorWorld& world = indoor();
  const std::vector<double> state_cost(world.free.blocked.size(), 0.01);
  for (auto _ : state) {
    benchmark::DoNotOptimize(plain_dijkstra(world.free, world.start, state_cost, 1.0));
  }
}
BENCHMARK(BM_PlainDijkstraIndoor)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tava
