// Map kernels beside their slow references, measured in the same run (docs/architecture.md). Names
// are those scripts/bench_report.py reads.
//
//   BM_DistanceField128/threads:N   exact EDT, 128^3, 2 % random obstacles (N = 0: OpenMP's
//                                   default). TAVA_BENCH_EDT_GRID=FILE.npy writes the grid, so
//                                   that SciPy can be timed on the very same input.
//   BM_DistanceField24, ...BruteForce24   the same at 24^3, where brute force still fits.
//   BM_RayCast[Room], ...Reference   random rays of at most 100 cells through that 128^3 grid
//                                   (4 MiB of object ids, beyond L2) and through the indoor
//                                   scenario: items/s = rays/s. BM_LineOfSight[Room] likewise.
//   BM_VisibilityField[Parallel], BM_VisibilityFieldNaive   the indoor-mockup scenario
//                                   (80 x 60 x 31 at 0.1 m), 64 rays of 10 m per voxel; one
//                                   thread, except ...Parallel (OpenMP's default).

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <map>
#include <random>
#include <vector>

#include "map/map_reference.hpp"
#include "map/map_test_support.hpp"
#include "tava/core/random.hpp"
#include "tava/io/npy.hpp"
#include "tava/map/distance_field.hpp"
#include "tava/map/ray_cast.hpp"
#include "tava/map/visibility_field.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava {
namespace {

constexpr double kObstacleDensity = 0.02;
constexpr std::uint64_t kGridSeed = 2024;
constexpr int kRayGrid = 128;
constexpr double kRayCells = 100.0;
constexpr int kRayCount = 100000;

// An n^3 grid with 2 % random obstacles; the same for every benchmark and run.
const std::vector<std::uint8_t>& random_grid(int n) {
  static std::map<int, std::vector<std::uint8_t>> grids;
  auto [slot, added] = grids.try_emplace(n);
  if (added) {
    Rng rng = make_rng(kGridSeed);
    slot->second = test_support::random_occupancy(Index3(n, n, n), kObstacleDensity, rng);
  }
  return slot->second;
}

void run_edt(benchmark::State& state, int n, int threads) {
  const std::vector<std::uint8_t>& grid = random_grid(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        squared_distance_transform(grid, Index3(n, n, n), {.threads = threads}));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(grid.size()));
}

void BM_DistanceField128(benchmark::State& state) {
  constexpr int kSide = 128;
  static const bool exported = [] {
    const char* path = std::getenv("TAVA_BENCH_EDT_GRID");
    if (path != nullptr) {
      write_npy(path, random_grid(kSide), {kSide, kSide, kSide});
    }
    return path != nullptr;
  }();
  benchmark::DoNotOptimize(exported);
  run_edt(state, kSide, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_DistanceField128)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_DistanceField24(benchmark::State& state) { run_edt(state, 24, 1); }
BENCHMARK(BM_DistanceField24)->Unit(benchmark::kMillisecond);

void BM_DistanceFieldBruteForce24(benchmark::State& state) {
  const std::vector<std::uint8_t>& grid = random_grid(24);
  for (auto _ : state) {
    benchmark::DoNotOptimize(reference::squared_distance_transform(grid, Index3(24, 24, 24)));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(grid.size()));
}
BENCHMARK(BM_DistanceFieldBruteForce24)->Unit(benchmark::kMillisecond);

// Rays from random points of a map, in random directions, of at most 100 cells.
struct RaySet {
  const VoxelMap* map = nullptr;
  std::vector<Vec3> origins;
  std::vector<Vec3> directions;
  std::vector<Vec3> targets;  // 100 cells along each ray, for line of sight
  double range = 0.0;
};

RaySet make_rays(const VoxelMap& map) {
  RaySet set;
  set.map = &map;
  const GridGeometry& grid = map.geometry();
  Rng rng = make_rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;
  set.range = kRayCells * grid.resolution;
  const Vec3 extent = grid.max_corner() - grid.origin;
  for (int ray = 0; ray < kRayCount; ++ray) {
    set.origins.emplace_back(grid.origin +
                             extent.cwiseProduct(Vec3(unit(rng), unit(rng), unit(rng))));
    set.directions.emplace_back(normal(rng), normal(rng), normal(rng));
    set.targets.emplace_back(set.origins.back() + set.directions.back().normalized() * set.range);
  }
  return set;
}

// The 128^3 grid with 2 % obstacles as a map at 0.1 m: 4 MiB of object ids, beyond L2.
const RaySet& clutter_rays() {
  static const VoxelMap map = [] {
    VoxelMap clutter(
        GridGeometry{Vec3(-3.0, -3.0, 0.0), 0.1, Index3(kRayGrid, kRayGrid, kRayGrid)});
    const ObjectId id = clutter.add_object({"clutter", {90, 90, 90}, false});
    const std::vector<std::uint8_t>& occupancy = random_grid(kRayGrid);
    for (std::size_t index = 0; index < occupancy.size(); ++index) {
      if (occupancy[index] != 0) {
        clutter.set(index, id);
      }
    }
    return clutter;
  }();
  static const RaySet rays = make_rays(map);
  return rays;
}

// The shipped indoor scenario, as `tava` loads it: 80 x 60 x 31 voxels at 0.1 m.
const VoxelMap& room() {
  static const VoxelMap map =
      build_map(load_scenario(std::string(TAVA_SOURCE_DIR) + "/scenarios/indoor-mockup.yaml"));
  return map;
}

const RaySet& room_rays() {
  static const RaySet rays = make_rays(room());
  return rays;
}

using Caster = RayHit (*)(const VoxelMap&, const Vec3&, const Vec3&, double);

void run_rays(benchmark::State& state, const RaySet& rays, Caster cast) {
  std::int64_t hits = 0;
  for (auto _ : state) {
    for (std::size_t ray = 0; ray < rays.origins.size(); ++ray) {
      hits += cast(*rays.map, rays.origins[ray], rays.directions[ray], rays.range).hit ? 1 : 0;
    }
  }
  const auto cast_count = state.iterations() * static_cast<std::int64_t>(rays.origins.size());
  state.SetItemsProcessed(cast_count);
  state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(cast_count);
}

// Line of sight from the same origins to points 100 cells along the directions.
void run_line_of_sight(benchmark::State& state, const RaySet& rays) {
  std::int64_t clear = 0;
  for (auto _ : state) {
    for (std::size_t ray = 0; ray < rays.origins.size(); ++ray) {
      clear += line_of_sight(*rays.map, rays.origins[ray], rays.targets[ray]).clear ? 1 : 0;
    }
  }
  const auto tested = state.iterations() * static_cast<std::int64_t>(rays.origins.size());
  state.SetItemsProcessed(tested);
  state.counters["clear_fraction"] = static_cast<double>(clear) / static_cast<double>(tested);
}

void BM_RayCast(benchmark::State& state) { run_rays(state, clutter_rays(), &cast_ray); }
void BM_RayCastReference(benchmark::State& state) {
  run_rays(state, clutter_rays(), &reference::cast_ray);
}
void BM_RayCastRoom(benchmark::State& state) { run_rays(state, room_rays(), &cast_ray); }
void BM_RayCastRoomReference(benchmark::State& state) {
  run_rays(state, room_rays(), &reference::cast_ray);
}
void BM_LineOfSight(benchmark::State& state) { run_line_of_sight(state, clutter_rays()); }
void BM_LineOfSightRoom(benchmark::State& state) { run_line_of_sight(state, room_rays()); }
BENCHMARK(BM_RayCast)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RayCastReference)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RayCastRoom)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RayCastRoomReference)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LineOfSight)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LineOfSightRoom)->Unit(benchmark::kMillisecond);

void run_visibility(benchmark::State& state, int threads) {
  const VisibilityConfig config{.ray_count = 64, .max_range = 10.0, .threads = threads};
  for (auto _ : state) {
    benchmark::DoNotOptimize(compute_visibility_field(room(), config));
  }
}
void BM_VisibilityField(benchmark::State& state) { run_visibility(state, 1); }
void BM_VisibilityFieldParallel(benchmark::State& state) { run_visibility(state, 0); }
BENCHMARK(BM_VisibilityField)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VisibilityFieldParallel)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VisibilityFieldNaive(benchmark::State& state) {
  const VisibilityConfig config{.ray_count = 64, .max_range = 10.0, .threads = 1};
  for (auto _ : state) {
    benchmark::DoNotOptimize(reference::visibility_field(room(), config));
  }
}
BENCHMARK(BM_VisibilityFieldNaive)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace tava
