#include "tava/map/grid_geometry.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "tava/core/random.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava {
namespace {

TEST(GridGeometry, WholeVoxelExtentsDoNotGainAVoxelByRounding) {
  const GridGeometry geometry = make_grid_geometry({0, 0, -0.1}, {8, 6, 3}, 0.1);
  EXPECT_EQ(geometry.dims, Index3(80, 60, 31));
  EXPECT_TRUE(geometry.max_corner().isApprox(Vec3(8, 6, 3)));
  // A partial voxel is rounded up so the grid covers the box.
  EXPECT_EQ(make_grid_geometry({0, 0, 0}, {1.05, 1, 1}, 0.1).dims.x(), 11);
}

TEST(GridGeometry, RefusesBadBoxesAndHugeGrids) {
  EXPECT_THROW(make_grid_geometry({0, 0, 0}, {0, 1, 1}, 0.1), std::invalid_argument);
  EXPECT_THROW(make_grid_geometry({0, 0, 0}, {1, -1, 1}, 0.1), std::invalid_argument);
  EXPECT_THROW(make_grid_geometry({0, 0, 0}, {1, 1, 1}, 0.0), std::invalid_argument);
  EXPECT_THROW(make_grid_geometry({0, 0, 0}, {1, 1, 1}, -0.1), std::invalid_argument);
  EXPECT_THROW(make_grid_geometry({0, 0, 0}, {1, 1, 1}, std::nan("")), std::invalid_argument);
  EXPECT_THROW(make_grid_geometry({0, 0, 0}, {1e6, 1e6, 1e6}, 0.01), std::invalid_argument);
  EXPECT_THROW(make_grid_geometry({0, 0, 0}, {1, 1, 1}, 1e-9), std::invalid_argument);
}

TEST(GridGeometry, IndexRoundTripIsCOrder) {
  const GridGeometry geometry = make_grid_geometry({-1, -2, 0}, {1, 1, 0.5}, 0.25);
  EXPECT_EQ(geometry.index(0, 0, 1), 1U);  // k is the fastest axis
  EXPECT_EQ(geometry.index(0, 1, 0), std::size_t(geometry.dims.z()));
  for (std::size_t index = 0; index < geometry.voxel_count(); ++index) {
    EXPECT_EQ(geometry.index(geometry.voxel_of_index(index)), index);
  }
}

TEST(GridGeometry, PointsFindTheirVoxels) {
  const GridGeometry geometry = make_grid_geometry({-1, -2, 0}, {1, 1, 0.5}, 0.25);
  Rng rng = make_rng(4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec3 point =
        geometry.origin +
        Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(geometry.max_corner() - geometry.origin);
    const std::optional<Index3> voxel = geometry.voxel_containing(point);
    ASSERT_TRUE(voxel);
    EXPECT_LE((geometry.center(*voxel) - point).cwiseAbs().maxCoeff(),
              0.5 * geometry.resolution + 1e-12);
  }
  EXPECT_EQ(*geometry.voxel_containing(geometry.max_corner()), geometry.dims - Index3::Ones());
  EXPECT_FALSE(geometry.voxel_containing({1.01, 0, 0}));
  EXPECT_FALSE(geometry.voxel_containing({0, 0, std::nan("")}));
}

TEST(VoxelMap, ObjectsAndOccupancy) {
  VoxelMap map(make_grid_geometry({0, 0, 0}, {1, 1, 1}, 0.5));
  const ObjectId column = map.add_object({"column", {0, 0, 255}, true});
  EXPECT_EQ(column, 1);
  EXPECT_EQ(map.object(column).name, "column");
  map.set(Index3(1, 0, 1), column);
  EXPECT_TRUE(map.occupied(Index3(1, 0, 1)));
  EXPECT_EQ(map.occupied_count(), 1U);
  EXPECT_FALSE(map.occupied_or_outside_free(Index3(2, 0, 1)));
  // By point: the voxel [0.5, 1) x [0, 0.5) x [0.5, 1) is the column's; outside the grid is free.
  EXPECT_TRUE(map.occupied_at({0.75, 0.25, 0.75}));
  EXPECT_FALSE(map.occupied_at({0.25, 0.25, 0.75}));
  EXPECT_FALSE(map.occupied_at({1.5, 0.25, 0.75}));
  const std::vector<std::uint8_t> occupancy = map.occupancy();
  EXPECT_EQ(occupancy[map.geometry().index(1, 0, 1)], 1);
  EXPECT_EQ(std::count(occupancy.begin(), occupancy.end(), 1), 1);
}

}  // namespace
}  // namespace tava
