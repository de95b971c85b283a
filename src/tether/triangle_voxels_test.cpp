#include "tether/triangle_voxels.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "tava/core/random.hpp"
#include "tava/tether/contact_planner.hpp"

namespace tava::detail {
namespace {

const Vec3 kUnitCenter = Vec3::Constant(0.5);
const Vec3 kUnitHalf = Vec3::Constant(0.5);

using VoxelSet = std::set<std::tuple<int, int, int>>;

std::tuple<int, int, int> key(const Index3& voxel) { return {voxel.x(), voxel.y(), voxel.z()}; }

TEST(TriangleBox, TouchingACornerCountsAndAHairAwayDoesNot) {
  // The plane x + y + z = 3 touches the unit cube only at its corner (1, 1, 1).
  const Vec3 a(3, 0, 0), b(0, 3, 0), c(0, 0, 3);
  EXPECT_TRUE(triangle_overlaps_box(a, b, c, kUnitCenter, kUnitHalf));
  const Vec3 out = Vec3::Constant(1e-9);
  EXPECT_FALSE(triangle_overlaps_box(a + out, b + out, c + out, kUnitCenter, kUnitHalf));
  // Cutting a corner tetrahedron 1e-6 deep: far thinner than any sampling would find.
  EXPECT_TRUE(
      triangle_overlaps_box(a - out * 1e3, b - out * 1e3, c - out * 1e3, kUnitCenter, kUnitHalf));
}

TEST(TriangleBox, SamplingMissesAThinOverlapThatTheExactTestFinds) {
  VoxelMap map(GridGeometry{Vec3::Zero(), 1.0, Index3(2, 2, 2)});
  map.add_object({"cube", {1, 1, 1}, false});
  map.set(Index3(0, 0, 0), 1);
  const Vec3 in = Vec3::Constant(-1e-6);  // the plane x + y + z = 3 - 3e-6
  const Vec3 a = Vec3(3, 0, 0) + in, b = Vec3(0, 3, 0) + in, c = Vec3(0, 0, 3) + in;
  EXPECT_FALSE(reference::occupied_voxel_in_triangle(map, a, b, c, 0.0, 1.0 / 8.0));
  EXPECT_TRUE(obstacle_in_triangle(map, a, b, c));
}

TEST(TriangleBox, SegmentsAndPointsAreTrianglesToo) {
  // A segment past the cube's vertical edge (1, 1): only an edge-cross-axis separates it.
  const Vec3 p(1.6, 0.5, 0.5), q(0.5, 1.6, 0.5);
  EXPECT_FALSE(triangle_overlaps_box(p, q, q, kUnitCenter, kUnitHalf));
  const Vec3 nearer(-0.2, -0.2, 0.0);  // now x + y = 1.7 < 2: through the cube
  EXPECT_TRUE(triangle_overlaps_box(p + nearer, q + nearer, q + nearer, kUnitCenter, kUnitHalf));
  EXPECT_TRUE(triangle_overlaps_box(kUnitCenter, kUnitCenter, kUnitCenter, kUnitCenter, kUnitHalf));
  EXPECT_FALSE(triangle_overlaps_box(Vec3(1.1, 0.5, 0.5), Vec3(1.1, 0.5, 0.5), Vec3(1.1, 0.5, 0.5),
                                     kUnitCenter, kUnitHalf));
  // Lying in a face plane counts; just above it does not.
  EXPECT_TRUE(triangle_overlaps_box(Vec3(0.2, 0.2, 1), Vec3(3, 0.2, 1), Vec3(0.2, 3, 1),
                                    kUnitCenter, kUnitHalf));
  EXPECT_FALSE(triangle_overlaps_box(Vec3(0.2, 0.2, 1.01), Vec3(3, 0.2, 1.01), Vec3(0.2, 3, 1.01),
                                     kUnitCenter, kUnitHalf));
  // A big triangle through the cube's middle, every vertex far outside it.
  EXPECT_TRUE(triangle_overlaps_box(Vec3(-5, -5, 0.5), Vec3(5, -5, 0.5), Vec3(0, 5, 0.5),
                                    kUnitCenter, kUnitHalf));
}

// The rule of the IROS paper ([Xiao2018plan: contact-point planning, Algorithm 4]): an obstacle is
// confined when it is in the triangle in each of the three axis projections. Here per voxel, a
// square against a triangle in each plane, by the 2-D separating axis test.
bool confined_in_three_projections(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& center,
                                   const Vec3& half_size) {
  for (int dropped = 0; dropped < 3; ++dropped) {
    const int u = (dropped + 1) % 3;
    const int v = (dropped + 2) % 3;
    const Eigen::Vector2d corners[3] = {{a[u], a[v]}, {b[u], b[v]}, {c[u], c[v]}};
    const Eigen::Vector2d middle(center[u], center[v]);
    const Eigen::Vector2d half(half_size[u], half_size[v]);
    std::vector<Eigen::Vector2d> axes = {{1, 0}, {0, 1}};
    for (int n = 0; n < 3; ++n) {
      const Eigen::Vector2d edge = corners[(n + 1) % 3] - corners[n];
      axes.emplace_back(-edge.y(), edge.x());
    }
    for (const Eigen::Vector2d& axis : axes) {
      double low = 1e300, high = -1e300;
      for (const Eigen::Vector2d& corner : corners) {
        low = std::min(low, axis.dot(corner - middle));
        high = std::max(high, axis.dot(corner - middle));
      }
      const double radius = half.dot(axis.cwiseAbs());
      if (low > radius || high < -radius) return false;
    }
  }
  return true;
}

TEST(TriangleBox, ThreeProjectionsConfineWhatTheTriangleMisses) {
  // The plane x + y + z = 2 passes the cube [0, 0.5]^3 (whose largest x + y + z is 1.5), but
  // each projection of the triangle covers the cube's square: the IROS rule would keep a
  // contact that the exact test lets relax.
  VoxelMap map(GridGeometry{Vec3::Zero(), 0.5, Index3(4, 4, 4)});
  map.add_object({"crate", {1, 1, 1}, true});
  map.set(Index3(0, 0, 0), 1);
  const Vec3 a(2, 0, 0), b(0, 2, 0), c(0, 0, 2);
  const Vec3 center = Vec3::Constant(0.25);
  const Vec3 half = Vec3::Constant(0.25);
  EXPECT_TRUE(confined_in_three_projections(a, b, c, center, half));
  EXPECT_FALSE(triangle_overlaps_box(a, b, c, center, half));
  EXPECT_FALSE(obstacle_in_triangle(map, a, b, c));
}

// Random triangles on random small maps: every voxel dense sampling finds, the exact search
// finds too; and (without a margin) every voxel the exact search finds lies within the
// sampling spacing of a sample, so it finds nothing far from the triangle.
TEST(TriangleBox, AgreesWithDenseSamplingOnRandomMaps) {
  Rng rng = make_rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::bernoulli_distribution filled(0.08);
  int compared = 0;
  int found_by_sampling = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const double resolution = trial % 3 == 0 ? 0.25 : 0.1;
    const GridGeometry grid{Vec3(-0.3, 0.2, 0.1), resolution, Index3(8, 7, 6)};
    VoxelMap map(grid);
    map.add_object({"rubble", {1, 1, 1}, true});
    for (std::size_t index = 0; index < grid.voxel_count(); ++index) {
      if (filled(rng)) map.set(index, 1);
    }
    const Vec3 extent = grid.max_corner() - grid.origin;
    const auto random_point = [&] {
      // Some corners outside the grid, some triangles tiny.
      return Vec3(grid.origin +
                  Vec3(unit(rng) * 1.4 - 0.2, unit(rng) * 1.4 - 0.2, unit(rng) * 1.4 - 0.2)
                      .cwiseProduct(extent));
    };
    const Vec3 a = random_point();
    Vec3 b = random_point();
    Vec3 c = random_point();
    if (trial % 5 == 0) {
      b = a + 0.05 * (b - a);
      c = a + 0.05 * (c - a);
    }
    const double margin = trial % 2 == 0 ? 0.0 : 0.3 * resolution;
    const double spacing = resolution / 8.0;

    VoxelSet exact;
    find_voxel_overlapping_triangle(
        grid, a, b, c, margin, [&](std::size_t index) { return map.occupied(index); },
        [&](const Index3& voxel) {
          exact.insert(key(voxel));
          return false;
        });
    EXPECT_EQ(obstacle_in_triangle(map, a, b, c, margin), !exact.empty());

    // Every sample in an occupied voxel (outside the margins) must be in the exact set.
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int steps = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    std::vector<Vec3> samples;
    for (int i = 0; i <= steps; ++i) {
      for (int j = 0; i + j <= steps; ++j) {
        const Vec3 p = a + (static_cast<double>(i) / steps) * (b - a) +
                       (static_cast<double>(j) / steps) * (c - a);
        samples.push_back(p);
        if ((p - a).norm() <= margin || (p - b).norm() <= margin || (p - c).norm() <= margin) {
          continue;
        }
        const std::optional<Index3> voxel = grid.voxel_containing(p);
        if (voxel && map.occupied(*voxel)) {
          ++found_by_sampling;
          EXPECT_TRUE(exact.count(key(*voxel)))
              << "trial " << trial << ": sample " << p.transpose();
        }
      }
    }
    const std::optional<Index3> reference_hit =
        reference::occupied_voxel_in_triangle(map, a, b, c, margin, spacing);
    if (reference_hit) {
      EXPECT_TRUE(exact.count(key(*reference_hit)));
    }
    if (margin == 0.0) {
      for (const auto& [i, j, k] : exact) {
        const Vec3 low = grid.origin + Vec3(i, j, k) * resolution;
        const Vec3 high = low + Vec3::Constant(resolution);
        double nearest = 1e300;
        for (const Vec3& p : samples) {
          nearest = std::min(nearest, (p - p.cwiseMax(low).cwiseMin(high)).norm());
        }
        EXPECT_LE(nearest, spacing + 1e-12) << "trial " << trial;
      }
    }
    ++compared;
  }
  EXPECT_EQ(compared, 150);
  EXPECT_GT(found_by_sampling, 1000);
}

// The search skips rows, column stretches and boxes it proves cannot overlap (the plane
// filter); it must visit exactly what testing every voxel of the grid visits, in the same
// order. Corners on voxel centres, faces and corners and planes parallel to the axes put many
// boxes exactly at the plane's reach; thin and tiny triangles make the plane uncertain.
TEST(TriangleBox, SkippingBoxesChangesNothingThatIsVisited) {
  Rng rng = make_rng(4242);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> lattice(-2, 20);
  std::bernoulli_distribution filled(0.3);
  std::size_t visited = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double resolution = trial % 2 == 0 ? 0.1 : 1.0;
    const GridGeometry grid{Vec3(-0.35, 0.15, -0.1) * resolution * 10.0, resolution,
                            Index3(9, 8, 7)};
    VoxelMap map(grid);
    map.add_object({"rubble", {1, 1, 1}, true});
    for (std::size_t index = 0; index < grid.voxel_count(); ++index) {
      if (filled(rng)) map.set(index, 1);
    }
    const Vec3 extent = grid.max_corner() - grid.origin;
    const auto random_point = [&] {
      switch (trial % 4) {
        case 0:  // anywhere, some outside
          return Vec3(grid.origin +
                      Vec3(unit(rng) * 1.4 - 0.2, unit(rng) * 1.4 - 0.2, unit(rng) * 1.4 - 0.2)
                          .cwiseProduct(extent));
        default:  // on the half-voxel lattice: centres, faces, edges, corners
          return Vec3(grid.origin +
                      0.5 * resolution * Vec3(lattice(rng), lattice(rng), lattice(rng)));
      }
    };
    Vec3 a = random_point();
    Vec3 b = random_point();
    Vec3 c = random_point();
    if (trial % 7 == 1) b.z() = c.z() = a.z();                          // horizontal
    if (trial % 7 == 2) b.x() = c.x() = a.x();                          // vertical, across x
    if (trial % 7 == 3) b.y() = c.y() = a.y();                          // vertical, across y
    if (trial % 7 == 4) c = a + 1e-3 * (b - a) + Vec3(0.0, 0.0, 1e-7);  // a sliver
    if (trial % 7 == 5) c = b + 0.5 * (b - a);                          // a segment
    const double margin = trial % 3 == 0 ? 0.0 : 0.3 * resolution;

    std::vector<Index3> found;
    find_voxel_overlapping_triangle(
        grid, a, b, c, margin, [&](std::size_t index) { return map.occupied(index); },
        [&](const Index3& voxel) {
          found.push_back(voxel);
          return false;
        });
    std::vector<Index3> every;
    const Vec3 half_size = Vec3::Constant(0.5 * resolution);
    for (int i = 0; i < grid.dims.x(); ++i) {
      for (int j = 0; j < grid.dims.y(); ++j) {
        for (int k = 0; k < grid.dims.z(); ++k) {
          const Index3 voxel(i, j, k);
          if (map.occupied(voxel) && triangle_overlaps_box_beyond_corners(
                                         a, b, c, grid.center(voxel), half_size, margin)) {
            every.push_back(voxel);
          }
        }
      }
    }
    ASSERT_EQ(found.size(), every.size()) << "trial " << trial;
    for (std::size_t n = 0; n < found.size(); ++n) {
      EXPECT_EQ(found[n], every[n]) << "trial " << trial;
    }
    visited += every.size();
  }
  EXPECT_GT(visited, 2000U);
}

TEST(TriangleBox, TheMarginIgnoresOnlyBoxesMetNearACorner) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 2, 0);
  const Vec3 tiny = Vec3::Constant(0.01);
  // A small box at a corner: in the triangle, but only within 0.1 of corner a.
  EXPECT_TRUE(triangle_overlaps_box_beyond_corners(a, b, c, Vec3(0.03, 0.03, 0), tiny, 0.0));
  EXPECT_FALSE(triangle_overlaps_box_beyond_corners(a, b, c, Vec3(0.03, 0.03, 0), tiny, 0.1));
  // Reaching past the margin: counts.
  EXPECT_TRUE(triangle_overlaps_box_beyond_corners(a, b, c, Vec3(0.09, 0.0, 0), tiny, 0.1));
  // Mid-side and inside: count whatever the margin.
  EXPECT_TRUE(triangle_overlaps_box_beyond_corners(a, b, c, Vec3(0.5, 0.0, 0), tiny, 0.1));
  EXPECT_TRUE(triangle_overlaps_box_beyond_corners(a, b, c, Vec3(0.2, 0.5, 0), tiny, 0.1));
  // Near corner b, touching at a single point (0.99, 0.02) within the margin: ignored.
  EXPECT_FALSE(triangle_overlaps_box_beyond_corners(a, b, c, Vec3(1.0, 0.03, 0), tiny, 0.1));
  // Off the triangle: never.
  EXPECT_FALSE(triangle_overlaps_box_beyond_corners(a, b, c, Vec3(0.5, -0.1, 0), tiny, 0.0));
}

// The clipped polygon holds exactly the triangle's points in the box: its corners lie on the
// triangle and in the box, and every sample of the triangle in the box lies inside it.
TEST(TriangleBox, ClippingKeepsThePartInTheBox) {
  Rng rng = make_rng(5);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  int inside_samples = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a(coordinate(rng), coordinate(rng), coordinate(rng));
    const Vec3 b(coordinate(rng), coordinate(rng), coordinate(rng));
    const Vec3 c(coordinate(rng), coordinate(rng), coordinate(rng));
    const Vec3 box_min = Vec3(coordinate(rng), coordinate(rng), coordinate(rng)) * 0.5;
    const Vec3 box_max = box_min + Vec3::Constant(0.6);
    const ClippedPolygon polygon = clip_triangle_to_box(a, b, c, box_min, box_max);
    EXPECT_EQ(polygon.count > 0,
              triangle_overlaps_box(a, b, c, 0.5 * (box_min + box_max), 0.5 * (box_max - box_min)))
        << trial;
    const Vec3 normal = (b - a).cross(c - a);
    for (int n = 0; n < polygon.count; ++n) {
      const Vec3& p = polygon.corners[n];
      EXPECT_TRUE((p.array() >= box_min.array() - 1e-12).all() &&
                  (p.array() <= box_max.array() + 1e-12).all());
      EXPECT_NEAR(normal.dot(p - a), 0.0, 1e-12);
    }
    constexpr int kSteps = 40;
    for (int i = 0; i <= kSteps; ++i) {
      for (int j = 0; i + j <= kSteps; ++j) {
        const Vec3 p = a + (static_cast<double>(i) / kSteps) * (b - a) +
                       (static_cast<double>(j) / kSteps) * (c - a);
        if ((p.array() < box_min.array()).any() || (p.array() > box_max.array()).any()) continue;
        ++inside_samples;
        ASSERT_GE(polygon.count, 3) << trial;
        // On the inner side of every edge (the polygon keeps the triangle's orientation).
        for (int n = 0; n < polygon.count; ++n) {
          const Vec3& from = polygon.corners[n];
          const Vec3& to = polygon.corners[(n + 1) % polygon.count];
          EXPECT_GE((to - from).cross(p - from).dot(normal), -1e-12) << trial;
        }
      }
    }
  }
  EXPECT_GT(inside_samples, 1000);
}

TEST(SegmentBox, NearestPointsMatchDenseSampling) {
  Rng rng = make_rng(99);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  std::uniform_real_distribution<double> size(0.01, 1.0);
  constexpr int kSamples = 20000;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec3 box_min(coordinate(rng), coordinate(rng), coordinate(rng));
    const Vec3 box_max = box_min + Vec3(size(rng), size(rng), size(rng));
    const Vec3 p0(coordinate(rng), coordinate(rng), coordinate(rng));
    Vec3 p1(coordinate(rng), coordinate(rng), coordinate(rng));
    if (trial % 7 == 0) p1 = Vec3(p1.x(), p0.y(), p0.z());  // along an axis
    if (trial % 11 == 0) p1 = p0;                           // a point
    const SegmentBoxNearest nearest = nearest_segment_box(p0, p1, box_min, box_max);
    const double sampled = reference::segment_box_distance(p0, p1, box_min, box_max, kSamples);
    EXPECT_LE(nearest.distance, sampled + 1e-12);
    EXPECT_GE(nearest.distance, sampled - (p1 - p0).norm() / kSamples);
    EXPECT_GE(nearest.s, 0.0);
    EXPECT_LE(nearest.s, 1.0);
    EXPECT_TRUE(nearest.segment_point.isApprox(p0 + nearest.s * (p1 - p0), 1e-12) ||
                (nearest.segment_point - p0 - nearest.s * (p1 - p0)).norm() < 1e-12);
    EXPECT_TRUE((nearest.box_point.array() >= box_min.array()).all());
    EXPECT_TRUE((nearest.box_point.array() <= box_max.array()).all());
    EXPECT_NEAR((nearest.segment_point - nearest.box_point).norm(), nearest.distance, 1e-12);
  }
}

}  // namespace
}  // namespace tava::detail
