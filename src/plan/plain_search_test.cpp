#include "tava/plan/plain_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tava/core/error.hpp"
#include "tava/core/random.hpp"
#include "tava/plan/moves.hpp"

namespace tava {
namespace {

InflatedMask random_mask(const Index3& dims, double blocked_fraction, Rng& rng) {
  InflatedMask mask;
  mask.geometry = make_grid_geometry(Vec3::Zero(), dims.cast<double>() * 0.5, 0.5);
  std::bernoulli_distribution blocked(blocked_fraction);
  mask.blocked.resize(mask.geometry.voxel_count());
  for (auto& value : mask.blocked) value = blocked(rng) ? 1 : 0;
  mask.blocked[0] = 0;
  return mask;
}

// Bellman-Ford relaxation to a fixed point: slow, obviously correct.
std::vector<double> relaxed_costs(const InflatedMask& mask, const std::vector<double>& state,
                                  double weight) {
  const GridGeometry& geometry = mask.geometry;
  std::vector<double> cost(geometry.voxel_count(), std::numeric_limits<double>::infinity());
  cost[0] = 0.0;
  const auto is_free = [&](const Index3& v) {
    return geometry.contains(v) && mask.blocked[geometry.index(v)] == 0;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t u = 0; u < cost.size(); ++u) {
      if (std::isinf(cost[u])) continue;
      const Index3 here = geometry.voxel_of_index(u);
      for (const Index3& offset : move_offsets()) {
        // Corner rule: every voxel of the move's box free.
        bool clear = true;
        for (int di = 0; di <= std::abs(offset.x()); ++di) {
          for (int dj = 0; dj <= std::abs(offset.y()); ++dj) {
            for (int dk = 0; dk <= std::abs(offset.z()); ++dk) {
              clear = clear &&
                      is_free(here + Index3(di * offset.x(), dj * offset.y(), dk * offset.z()));
            }
          }
        }
        if (!clear) continue;
        const std::size_t v = geometry.index(here + offset);
        const double total =
            cost[u] + state[v] + weight * geometry.resolution * offset.cast<double>().norm();
        if (total < cost[v] - 1e-15) {
          cost[v] = total;
          changed = true;
        }
      }
    }
  }
  return cost;
}

TEST(PlainDijkstra, MatchesBellmanFordOnRandomGrids) {
  auto rng = make_rng(3);
  std::uniform_real_distribution<double> risk(0.0, 0.1);
  for (int trial = 0; trial < 8; ++trial) {
    const InflatedMask mask = random_mask(Index3(6, 5, 4), 0.25, rng);
    std::vector<double> state(mask.geometry.voxel_count());
    for (double& value : state) value = risk(rng);
    const double weight = trial % 2 == 0 ? 1.0 : 0.0;
    const PlainField field =
        plain_dijkstra(mask, mask.geometry.center(Index3::Zero()), state, weight);
    const std::vector<double> expected = relaxed_costs(mask, state, weight);
    for (std::size_t n = 0; n < expected.size(); ++n) {
      if (std::isinf(expected[n])) {
        EXPECT_TRUE(std::isinf(field.cost[n]));
      } else {
        EXPECT_NEAR(field.cost[n], expected[n], 1e-12);
        const std::vector<Index3> path = field.path_to(mask.geometry.voxel_of_index(n));
        ASSERT_FALSE(path.empty());
        EXPECT_EQ(path.front(), Index3::Zero());
      }
    }
  }
}

TEST(PlainDijkstra, ShortestPathOnAnOpenGridIsTheOctileDistance) {
  InflatedMask mask;
  mask.geometry = make_grid_geometry(Vec3::Zero(), Vec3(5, 5, 5), 1.0);
  mask.blocked.assign(mask.geometry.voxel_count(), 0);
  const PlainField field = plain_dijkstra(
      mask, Vec3(0.5, 0.5, 0.5), std::vector<double>(mask.geometry.voxel_count(), 0.0), 1.0);
  // (4, 2, 1): one 3-axis diagonal, one 2-axis diagonal, two straight moves.
  EXPECT_NEAR(field.cost[mask.geometry.index(Index3(4, 2, 1))],
              std::sqrt(3.0) + std::sqrt(2.0) + 2.0, 1e-12);
  EXPECT_EQ(field.path_to(Index3(4, 2, 1)).size(), 5U);
}

TEST(PlainDijkstra, RejectsABlockedStart) {
  auto rng = make_rng(1);
  InflatedMask mask = random_mask(Index3(3, 3, 3), 0.0, rng);
  mask.blocked[0] = 1;
  EXPECT_THROW(
      plain_dijkstra(mask, mask.geometry.center(Index3::Zero()), std::vector<double>(27, 0.0), 1.0),
      InfeasibleError);
  EXPECT_THROW(plain_dijkstra(mask, Vec3(0.2, 0.2, 0.2), std::vector<double>(3, 0.0), 1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace tava
