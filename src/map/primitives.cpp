#include "tava/map/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tava {
namespace {

// Overlaps thinner than this count as touching: it absorbs the rounding of voxel faces
// (0.1 * 3 != 0.3) so a face that lies on a voxel face does not fill the neighbour.
constexpr double kTouchTolerance = 1e-9;

// True when the open intervals (a_lo, a_hi) and (b_lo, b_hi) share more than a touch.
bool intervals_overlap(double a_lo, double a_hi, double b_lo, double b_hi) {
  return std::min(a_hi, b_hi) - std::max(a_lo, b_lo) > kTouchTolerance;
}

// Distance from a point to the nearest point of the axis-aligned box [lo, hi] (0 inside).
template <int Dims>
double distance_to_box(const Eigen::Matrix<double, Dims, 1>& point,
                       const Eigen::Matrix<double, Dims, 1>& lo,
                       const Eigen::Matrix<double, Dims, 1>& hi) {
  const Eigen::Matrix<double, Dims, 1> closest = point.cwiseMax(lo).cwiseMin(hi);
  return (point - closest).norm();
}

// A yawed box and an axis-aligned cube overlap with positive area in xy when no separating
// axis exists. For two rectangles the candidates are the four edge normals: the world x and y
// axes and the box's own axes.
bool box_overlaps(const BoxPrimitive& box, const Vec3& lo, const Vec3& hi) {
  const Vec3 half = 0.5 * box.size;
  if (!intervals_overlap(box.center.z() - half.z(), box.center.z() + half.z(), lo.z(), hi.z())) {
    return false;
  }
  const double c = std::cos(box.yaw);
  const double s = std::sin(box.yaw);
  const Eigen::Vector2d box_axes[2] = {{c, s}, {-s, c}};
  const Eigen::Vector2d centre = box.center.head<2>();
  const Eigen::Vector2d cube_centre = 0.5 * (lo + hi).head<2>();
  const Eigen::Vector2d cube_half = 0.5 * (hi - lo).head<2>();
  const Eigen::Vector2d candidate_axes[4] = {{1.0, 0.0}, {0.0, 1.0}, box_axes[0], box_axes[1]};
  for (const Eigen::Vector2d& axis : candidate_axes) {
    // Half-widths of both shapes projected on the axis.
    const double box_radius =
        half.x() * std::abs(axis.dot(box_axes[0])) + half.y() * std::abs(axis.dot(box_axes[1]));
    const double cube_radius =
        cube_half.x() * std::abs(axis.x()) + cube_half.y() * std::abs(axis.y());
    const double box_mid = axis.dot(centre);
    const double cube_mid = axis.dot(cube_centre);
    if (!intervals_overlap(box_mid - box_radius, box_mid + box_radius, cube_mid - cube_radius,
                           cube_mid + cube_radius)) {
      return false;
    }
  }
  return true;
}

// A vertical cylinder is a disc in xy times an interval in z; the disc meets the cube's
// rectangle with positive area exactly when its centre lies closer than the radius.
bool cylinder_overlaps(const CylinderPrimitive& cylinder, const Vec3& lo, const Vec3& hi) {
  const double bottom = cylinder.base_center.z();
  if (!intervals_overlap(bottom, bottom + cylinder.height, lo.z(), hi.z())) {
    return false;
  }
  const Eigen::Vector2d centre = cylinder.base_center.head<2>();
  const Eigen::Vector2d lo_xy = lo.head<2>();
  const Eigen::Vector2d hi_xy = hi.head<2>();
  return distance_to_box<2>(centre, lo_xy, hi_xy) < cylinder.radius - kTouchTolerance;
}

bool sphere_overlaps(const SpherePrimitive& sphere, const Vec3& lo, const Vec3& hi) {
  return distance_to_box<3>(sphere.center, lo, hi) < sphere.radius - kTouchTolerance;
}

bool ground_overlaps(const GroundPrimitive& ground, const Vec3& lo) {
  return lo.z() < ground.height - kTouchTolerance;
}

// The world-frame axis-aligned bounding box of a primitive (unbounded axes are infinite).
struct Bounds {
  Vec3 lo;
  Vec3 hi;
};

Bounds bounding_box(const BoxPrimitive& box) {
  const double c = std::abs(std::cos(box.yaw));
  const double s = std::abs(std::sin(box.yaw));
  const Vec3 half = 0.5 * box.size;
  const Vec3 extent(c * half.x() + s * half.y(), s * half.x() + c * half.y(), half.z());
  return {box.center - extent, box.center + extent};
}

Bounds bounding_box(const CylinderPrimitive& cylinder) {
  const Vec3 radial(cylinder.radius, cylinder.radius, 0.0);
  return {cylinder.base_center - radial,
          cylinder.base_center + radial + Vec3(0.0, 0.0, cylinder.height)};
}

Bounds bounding_box(const SpherePrimitive& sphere) {
  return {sphere.center - Vec3::Constant(sphere.radius),
          sphere.center + Vec3::Constant(sphere.radius)};
}

Bounds bounding_box(const GroundPrimitive& ground) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  return {Vec3::Constant(-kInfinity), Vec3(kInfinity, kInfinity, ground.height)};
}

// The voxel index range [first, last] along one axis that covers [lo, hi], clipped to the
// grid; empty (first > last) when the range misses the grid. Clamping happens in doubles so
// huge or infinite bounds never overflow the integer conversion.
struct IndexRange {
  int first = 0;
  int last = -1;
};

IndexRange covering_range(double lo, double hi, double origin, double resolution, int count) {
  const double first = std::floor((lo - origin) / resolution);
  const double last = std::ceil((hi - origin) / resolution) - 1.0;
  if (!(first <= last) || last < 0.0 || first > count - 1.0) {
    return {};  // also catches NaN bounds
  }
  return {static_cast<int>(std::max(first, 0.0)),
          static_cast<int>(std::min(last, static_cast<double>(count - 1)))};
}

}  // namespace

bool overlaps_cube(const Primitive& primitive, const Vec3& lo, const Vec3& hi) {
  struct Visitor {
    const Vec3& lo;
    const Vec3& hi;
    bool operator()(const BoxPrimitive& box) const { return box_overlaps(box, lo, hi); }
    bool operator()(const CylinderPrimitive& cyl) const { return cylinder_overlaps(cyl, lo, hi); }
    bool operator()(const SpherePrimitive& sphere) const { return sphere_overlaps(sphere, lo, hi); }
    bool operator()(const GroundPrimitive& ground) const { return ground_overlaps(ground, lo); }
  };
  return std::visit(Visitor{lo, hi}, primitive);
}

std::size_t rasterize(const Primitive& primitive, ObjectId id, VoxelMap& map) {
  const GridGeometry& grid = map.geometry();
  const Bounds bounds =
      std::visit([](const auto& shape) { return bounding_box(shape); }, primitive);
  IndexRange ranges[3];
  for (int axis = 0; axis < 3; ++axis) {
    ranges[axis] = covering_range(bounds.lo[axis], bounds.hi[axis], grid.origin[axis],
                                  grid.resolution, grid.dims[axis]);
    if (ranges[axis].first > ranges[axis].last) {
      return 0;
    }
  }
  std::size_t filled = 0;
  for (int i = ranges[0].first; i <= ranges[0].last; ++i) {
    for (int j = ranges[1].first; j <= ranges[1].last; ++j) {
      for (int k = ranges[2].first; k <= ranges[2].last; ++k) {
        const Index3 voxel(i, j, k);
        const Vec3 lo = grid.origin + voxel.cast<double>() * grid.resolution;
        const Vec3 hi = lo + Vec3::Constant(grid.resolution);
        if (overlaps_cube(primitive, lo, hi)) {
          map.set(voxel, id);
          ++filled;
        }
      }
    }
  }
  return filled;
}

}  // namespace tava
