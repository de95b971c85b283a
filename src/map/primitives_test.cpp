#include "tava/map/primitives.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "tava/core/random.hpp"

namespace tava {
namespace {

// Obviously correct point-membership tests, the reference the overlap tests are checked by.
// `grow` enlarges the shape by that distance in every direction (a superset of the Minkowski
// sum with a ball of that radius).
bool contains_point(const Primitive& primitive, const Vec3& point, double grow = 0.0) {
  struct Visitor {
    const Vec3& p;
    double grow;
    bool operator()(const BoxPrimitive& box) const {
      const double c = std::cos(box.yaw);
      const double s = std::sin(box.yaw);
      const Vec3 d = p - box.center;
      const Vec3 local(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
      return (local.cwiseAbs().array() <= (0.5 * box.size).array() + grow).all();
    }
    bool operator()(const CylinderPrimitive& cylinder) const {
      const double z = p.z() - cylinder.base_center.z();
      return (p - cylinder.base_center).head<2>().norm() <= cylinder.radius + grow && z >= -grow &&
             z <= cylinder.height + grow;
    }
    bool operator()(const SpherePrimitive& sphere) const {
      return (p - sphere.center).norm() <= sphere.radius + grow;
    }
    bool operator()(const GroundPrimitive& ground) const { return p.z() <= ground.height + grow; }
  };
  return std::visit(Visitor{point, grow}, primitive);
}

Primitive random_primitive(int kind, Rng& rng) {
  std::uniform_real_distribution<double> position(-0.5, 0.5);
  std::uniform_real_distribution<double> extent(0.02, 0.6);  // thinner and thicker than a voxel
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  const Vec3 centre(position(rng), position(rng), position(rng));
  switch (kind) {
    case 0:
      return BoxPrimitive{centre, Vec3(extent(rng), extent(rng), extent(rng)), angle(rng)};
    case 1:
      return CylinderPrimitive{centre, extent(rng), extent(rng)};
    case 2:
      return SpherePrimitive{centre, extent(rng)};
    default:
      return GroundPrimitive{position(rng)};
  }
}

// Whether the cube [lo, hi] holds a sample point of a dense lattice inside the (grown)
// primitive. The lattice points are cell centres, strictly inside the cube.
bool any_sample_inside(const Primitive& primitive, const Vec3& lo, const Vec3& hi, int per_axis,
                       double grow) {
  const Vec3 step = (hi - lo) / per_axis;
  for (int a = 0; a < per_axis; ++a) {
    for (int b = 0; b < per_axis; ++b) {
      for (int c = 0; c < per_axis; ++c) {
        const Vec3 sample = lo + (Vec3(a, b, c) + Vec3::Constant(0.5)).cwiseProduct(step);
        if (contains_point(primitive, sample, grow)) {
          return true;
        }
      }
    }
  }
  return false;
}

VoxelMap unit_grid(const Vec3& origin, double resolution, int cells) {
  return VoxelMap(GridGeometry{origin, resolution, Index3::Constant(cells)});
}

std::vector<Index3> filled_voxels(const VoxelMap& map) {
  std::vector<Index3> filled;
  for (std::size_t index = 0; index < map.voxels().size(); ++index) {
    if (map.occupied(index)) {
      filled.push_back(map.geometry().voxel_of_index(index));
    }
  }
  return filled;
}

// Every voxel in [first, last] (inclusive, per axis), in the map's flat order.
std::vector<Index3> voxel_block(const Index3& first, const Index3& last) {
  std::vector<Index3> block;
  for (int i = first.x(); i <= last.x(); ++i) {
    for (int j = first.y(); j <= last.y(); ++j) {
      for (int k = first.z(); k <= last.z(); ++k) {
        block.emplace_back(i, j, k);
      }
    }
  }
  return block;
}

TEST(OverlapsCube, AgreesWithDenseSamplingOnRandomPrimitives) {
  constexpr int kSamplesPerAxis = 12;
  constexpr double kCubeEdge = 0.1;
  // A positive-volume overlap contains a point within half a lattice diagonal of a sample,
  // so a sample of the shape grown by one lattice step must be inside.
  constexpr double kGrow = kCubeEdge / kSamplesPerAxis;
  Rng rng = make_rng(20240611);
  std::uniform_real_distribution<double> corner(-0.45, 0.35);
  for (int kind = 0; kind < 4; ++kind) {
    int overlapping = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      const Primitive primitive = random_primitive(kind, rng);
      const Vec3 lo(corner(rng), corner(rng), corner(rng));
      const Vec3 hi = lo + Vec3::Constant(kCubeEdge);
      const bool overlaps = overlaps_cube(primitive, lo, hi);
      overlapping += overlaps ? 1 : 0;
      if (any_sample_inside(primitive, lo, hi, kSamplesPerAxis, 0.0)) {
        ASSERT_TRUE(overlaps) << "kind " << kind << " trial " << trial << ": missed an overlap";
      }
      if (overlaps) {
        ASSERT_TRUE(any_sample_inside(primitive, lo, hi, kSamplesPerAxis, kGrow))
            << "kind " << kind << " trial " << trial << ": overlap without any nearby sample";
      }
    }
    // The random cases must exercise both answers.
    EXPECT_GT(overlapping, 100) << "kind " << kind;
    EXPECT_LT(overlapping, 2900) << "kind " << kind;
  }
}

TEST(Rasterize, VisitsEveryOverlappedVoxelOfTheGrid) {
  // The bounding-box shortcut must find exactly the voxels a full scan finds.
  Rng rng = make_rng(7);
  for (int kind = 0; kind < 4; ++kind) {
    for (int trial = 0; trial < 40; ++trial) {
      const Primitive primitive = random_primitive(kind, rng);
      VoxelMap map = unit_grid({-0.43, -0.37, -0.41}, 0.07, 12);
      const std::size_t filled = rasterize(primitive, 1, map);
      const GridGeometry& grid = map.geometry();
      std::size_t expected = 0;
      for (std::size_t index = 0; index < grid.voxel_count(); ++index) {
        const Index3 voxel = grid.voxel_of_index(index);
        const Vec3 lo = grid.origin + voxel.cast<double>() * grid.resolution;
        const bool overlaps = overlaps_cube(primitive, lo, lo + Vec3::Constant(grid.resolution));
        ASSERT_EQ(map.occupied(index), overlaps) << "kind " << kind << " voxel " << index;
        expected += overlaps ? 1 : 0;
      }
      EXPECT_EQ(filled, expected);
    }
  }
}

TEST(Rasterize, BoxOnVoxelFacesFillsExactlyTheVoxelsInside) {
  // Origin and resolution whose multiples do not round exactly.
  VoxelMap map = unit_grid({-0.1, -0.1, -0.1}, 0.1, 12);
  // x in [0.2, 0.5], y in [0.1, 0.6], z in [0.0, 0.6]: voxels 3..5, 2..6, 1..6.
  const BoxPrimitive box{{0.35, 0.35, 0.3}, {0.3, 0.5, 0.6}, 0.0};
  EXPECT_EQ(rasterize(box, 1, map), 3U * 5U * 6U);
  EXPECT_EQ(filled_voxels(map), voxel_block({3, 2, 1}, {5, 6, 6}));
}

TEST(Rasterize, QuarterTurnBoxOnVoxelFacesFillsExactlyTheVoxelsInside) {
  VoxelMap map = unit_grid(Vec3::Zero(), 0.1, 10);
  // Yawed by 90 degrees, the 0.2 x 0.4 box covers x in [0.2, 0.6] and y in [0.3, 0.5].
  const BoxPrimitive box{{0.4, 0.4, 0.15}, {0.2, 0.4, 0.1}, std::numbers::pi / 2};
  rasterize(box, 1, map);
  EXPECT_EQ(filled_voxels(map), voxel_block({2, 3, 1}, {5, 4, 1}));
}

TEST(Rasterize, TouchingFacesDoNotFill) {
  VoxelMap map = unit_grid(Vec3::Zero(), 0.1, 10);
  // A cylinder whose disc touches the voxel x = [0.5, 0.6] only at x = 0.5.
  rasterize(CylinderPrimitive{{0.3, 0.25, 0.0}, 0.2, 0.1}, 1, map);
  for (const Index3& voxel : filled_voxels(map)) {
    EXPECT_LT(voxel.x(), 5);
    EXPECT_EQ(voxel.z(), 0);
  }
  // A sphere touching the plane z = 0.5 from below.
  VoxelMap sphere_map = unit_grid(Vec3::Zero(), 0.1, 10);
  rasterize(SpherePrimitive{{0.55, 0.55, 0.3}, 0.2}, 1, sphere_map);
  for (const Index3& voxel : filled_voxels(sphere_map)) {
    EXPECT_LT(voxel.z(), 5);
    EXPECT_GE(voxel.z(), 1);
  }
}

TEST(Rasterize, GroundFillsTheLayersThatReachBelowIt) {
  VoxelMap map = unit_grid({0.0, 0.0, -0.1}, 0.1, 4);
  EXPECT_EQ(rasterize(GroundPrimitive{0.0}, 1, map), 16U);  // only the layer [-0.1, 0]
  EXPECT_EQ(filled_voxels(map), voxel_block({0, 0, 0}, {3, 3, 0}));
  VoxelMap higher = unit_grid({0.0, 0.0, -0.1}, 0.1, 4);
  EXPECT_EQ(rasterize(GroundPrimitive{0.05}, 1, higher), 32U);  // the layer [0, 0.1] reaches below
}

TEST(Rasterize, ThinWallStillFillsALayer) {
  VoxelMap map = unit_grid(Vec3::Zero(), 0.1, 10);
  // 2 cm thick, inside the voxel layer x = [0.3, 0.4].
  rasterize(BoxPrimitive{{0.33, 0.5, 0.5}, {0.02, 1.0, 1.0}, 0.0}, 1, map);
  EXPECT_EQ(filled_voxels(map), voxel_block({3, 0, 0}, {3, 9, 9}));

  // A yawed thin wall leaves no gap: every point of its mid-plane lies in a filled voxel.
  VoxelMap yawed = unit_grid(Vec3::Zero(), 0.1, 10);
  const BoxPrimitive wall{{0.5, 0.5, 0.5}, {0.8, 0.01, 0.4}, 0.6};
  rasterize(wall, 1, yawed);
  const Vec3 along(std::cos(wall.yaw), std::sin(wall.yaw), 0.0);
  for (double t = -0.4; t <= 0.4; t += 0.005) {
    for (double z = 0.31; z <= 0.69; z += 0.02) {
      const Vec3 point = wall.center + t * along + Vec3(0.0, 0.0, z - 0.5);
      const auto voxel = yawed.geometry().voxel_containing(point);
      ASSERT_TRUE(voxel.has_value());
      EXPECT_TRUE(yawed.occupied(*voxel)) << point.transpose();
    }
  }
}

TEST(Rasterize, ClipsPrimitivesPartlyOutsideTheGrid) {
  VoxelMap map = unit_grid(Vec3::Zero(), 0.1, 10);
  // x in [-0.5, 0.25] and z in [0.85, 2.0]: inside the grid, voxels x 0..2, z 8..9.
  EXPECT_EQ(rasterize(BoxPrimitive{{-0.125, 0.5, 1.425}, {0.75, 0.2, 1.15}, 0.0}, 1, map),
            3U * 2U * 2U);
  EXPECT_EQ(filled_voxels(map), voxel_block({0, 4, 8}, {2, 5, 9}));

  VoxelMap far = unit_grid(Vec3::Zero(), 0.1, 10);
  EXPECT_EQ(rasterize(SpherePrimitive{{5.0, 0.5, 0.5}, 1.0}, 1, far), 0U);
  EXPECT_EQ(rasterize(GroundPrimitive{-1.0}, 1, far), 0U);
  EXPECT_EQ(rasterize(GroundPrimitive{1e300}, 1, far), 1000U);
  EXPECT_EQ(rasterize(SpherePrimitive{{0.5, 0.5, 0.5}, 1e300}, 1, far), 1000U);
  EXPECT_EQ(rasterize(CylinderPrimitive{{0.5, 0.5, -1e300}, 1e300, 1e301}, 2, far), 1000U);
}

TEST(Rasterize, IgnoresNonFinitePrimitives) {
  VoxelMap map = unit_grid(Vec3::Zero(), 0.1, 10);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rasterize(SpherePrimitive{{nan, 0.5, 0.5}, 0.2}, 1, map), 0U);
  EXPECT_EQ(rasterize(BoxPrimitive{{0.5, 0.5, 0.5}, {0.2, 0.2, 0.2}, nan}, 1, map), 0U);
  EXPECT_EQ(rasterize(GroundPrimitive{nan}, 1, map), 0U);
  EXPECT_EQ(map.occupied_count(), 0U);
}

TEST(Rasterize, LaterObjectsOverwriteEarlierOnes) {
  VoxelMap map = unit_grid(Vec3::Zero(), 0.1, 10);
  const ObjectId first = map.add_object({"first"});
  const ObjectId second = map.add_object({"second"});
  rasterize(BoxPrimitive{{0.5, 0.5, 0.5}, {1.0, 1.0, 1.0}, 0.0}, first, map);
  EXPECT_EQ(rasterize(SpherePrimitive{{0.5, 0.5, 0.5}, 0.1}, second, map), 8U);
  EXPECT_EQ(map.object_at(Index3(4, 4, 4)), second);
  EXPECT_EQ(map.object_at(Index3(0, 0, 0)), first);
}

}  // namespace
}  // namespace tava
