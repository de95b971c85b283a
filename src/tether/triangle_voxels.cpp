#include "tether/triangle_voxels.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace tava::detail {
namespace {

// Whether the projections of the three (box-centred) vertices onto `axis` miss the box's
// projection [-r, r]. A zero axis projects everything to 0 and separates nothing.
bool separated_on(const Vec3& axis, const Vec3& v0, const Vec3& v1, const Vec3& v2,
                  const Vec3& half_size) {
  const double p0 = axis.dot(v0);
  const double p1 = axis.dot(v1);
  const double p2 = axis.dot(v2);
  const double radius = half_size.dot(axis.cwiseAbs());
  return std::min({p0, p1, p2}) > radius || std::max({p0, p1, p2}) < -radius;
}

// The plane filter: the least cross product, relative to the triangle's scale, for which the
// plane is trusted; and the slack, relative to that scale, far above any rounding of the
// exact test (about 1e-16 relative) or of the filter's own plane.
constexpr double kPlaneFilterMinArea = 1e-6;
constexpr double kPlaneFilterSlack = 1e-7;
constexpr double kPlaneFilterRounding = 1e-10;
// How far (in voxels) the slabs and rows of triangle_rows_in_slab are widened: far above
// rounding, so no cube that meets the triangle is missed.
constexpr double kSlabWidening = 0.01;

// How much (relative) the box is grown before the triangle is clipped to it, so that a
// triangle that only touches it leaves a polygon despite rounding.
constexpr double kClipGrowth = 1e-9;

// The voxel range along one axis whose closed cubes [v, v + 1] (grid units) meet [low, high].
void axis_range(double low, double high, int size, int& first, int& last) {
  // Clamped in double first, so that far-away or huge coordinates never overflow an int.
  const double lowest = std::clamp(std::ceil(low) - 1.0, -1.0, static_cast<double>(size));
  const double highest = std::clamp(std::floor(high), -1.0, static_cast<double>(size));
  first = std::max(static_cast<int>(lowest), 0);
  last = std::min(static_cast<int>(highest), size - 1);
}

}  // namespace

bool triangle_overlaps_box(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& center,
                           const Vec3& half_size) {
  const Vec3 v0 = a - center;
  const Vec3 v1 = b - center;
  const Vec3 v2 = c - center;
  // The box's face normals: the triangle's bounding box against the box.
  for (int axis = 0; axis < 3; ++axis) {
    if (std::min({v0[axis], v1[axis], v2[axis]}) > half_size[axis] ||
        std::max({v0[axis], v1[axis], v2[axis]}) < -half_size[axis]) {
      return false;
    }
  }
  // The nine cross products of a box axis with a triangle edge.
  const Vec3 edges[3] = {v1 - v0, v2 - v1, v0 - v2};
  for (const Vec3& edge : edges) {
    for (int axis = 0; axis < 3; ++axis) {
      if (separated_on(Vec3::Unit(axis).cross(edge), v0, v1, v2, half_size)) {
        return false;
      }
    }
  }
  // The triangle's plane.
  return !separated_on(edges[0].cross(edges[1]), v0, v1, v2, half_size);
}

ClippedPolygon clip_triangle_to_box(const Vec3& a, const Vec3& b, const Vec3& c,
                                    const Vec3& box_min, const Vec3& box_max) {
  ClippedPolygon polygon;
  polygon.corners[0] = a;
  polygon.corners[1] = b;
  polygon.corners[2] = c;
  polygon.count = 3;
  ClippedPolygon clipped;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      // Keep the half-space side * x[axis] <= side * bound.
      const double bound = side < 0.0 ? box_min[axis] : box_max[axis];
      const auto outside = [&](const Vec3& p) { return side * (p[axis] - bound) > 0.0; };
      clipped.count = 0;
      for (int n = 0; n < polygon.count; ++n) {
        const Vec3& current = polygon.corners[n];
        const Vec3& next = polygon.corners[(n + 1) % polygon.count];
        const bool current_out = outside(current);
        const bool next_out = outside(next);
        if (!current_out) clipped.corners[clipped.count++] = current;
        if (current_out != next_out) {
          const double t = (bound - current[axis]) / (next[axis] - current[axis]);
          Vec3 crossing = current + t * (next - current);
          crossing[axis] = bound;  // exactly on the plane, whatever the rounding
          clipped.corners[clipped.count++] = crossing;
        }
      }
      polygon = clipped;
      if (polygon.count == 0) return polygon;
    }
  }
  return polygon;
}

bool triangle_overlaps_box_beyond_corners(const Vec3& a, const Vec3& b, const Vec3& c,
                                          const Vec3& center, const Vec3& half_size,
                                          double margin) {
  if (!triangle_overlaps_box(a, b, c, center, half_size)) return false;
  if (!(margin > 0.0)) return true;
  // Clipping to a box grown by a hair keeps a polygon that only touches the box.
  const Vec3 grown = half_size * (1.0 + kClipGrowth);
  const ClippedPolygon inside = clip_triangle_to_box(a, b, c, center - grown, center + grown);
  if (inside.count == 0) return true;
  // The polygon is convex, so it lies in a corner's ball when all its corners do.
  for (const Vec3& corner : {a, b, c}) {
    bool within = true;
    for (int n = 0; n < inside.count && within; ++n) {
      within = (inside.corners[n] - corner).norm() <= margin;
    }
    if (within) return false;
  }
  return true;
}

TrianglePlaneFilter triangle_plane_filter(const Vec3& a, const Vec3& b, const Vec3& c,
                                          const Vec3& half_size) {
  TrianglePlaneFilter filter;
  const Vec3 first = b - a;
  const Vec3 second = c - a;
  const Vec3 cross = first.cross(second);
  // The scale of the problem: the box, the triangle's extent and where it lies.
  const double extent = (a.cwiseMax(b).cwiseMax(c) - a.cwiseMin(b).cwiseMin(c)).maxCoeff();
  const double size = 2.0 * half_size.maxCoeff() + extent;
  const double place = a.cwiseAbs().cwiseMax(b.cwiseAbs()).cwiseMax(c.cwiseAbs()).maxCoeff();
  // Usable when the cross product is far above its rounding (of order 1e-16 * place * size),
  // so the plane found is within ~1e-10 rad of the true one.
  const double area = cross.norm();
  if (!std::isfinite(area) || !(area >= kPlaneFilterMinArea * size * (size + place))) {
    return filter;
  }
  filter.usable = true;
  filter.normal = cross / area;
  filter.offset = filter.normal.dot(a);
  filter.reach = half_size.dot(filter.normal.cwiseAbs()) + kPlaneFilterSlack * (size + place);
  filter.rounding = kPlaneFilterRounding * (size + place);
  return filter;
}

bool triangle_rows_in_slab(const GridGeometry& grid, const Vec3& a, const Vec3& b, const Vec3& c,
                           int i, int& j_first, int& j_last) {
  const double widen = kSlabWidening * grid.resolution;
  const double slab_low = grid.origin.x() + i * grid.resolution - widen;
  const double slab_high = grid.origin.x() + (i + 1) * grid.resolution + widen;
  // The triangle's part in the slab is convex, spanned by the corners inside the slab and
  // the edges' crossings of its two planes: its y-range is theirs.
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  const auto take = [&](double y) {
    low = std::min(low, y);
    high = std::max(high, y);
  };
  const std::array<const Vec3*, 3> corners = {&a, &b, &c};
  for (int n = 0; n < 3; ++n) {
    const Vec3& p = *corners[static_cast<std::size_t>(n)];
    const Vec3& q = *corners[static_cast<std::size_t>((n + 1) % 3)];
    if (p.x() >= slab_low && p.x() <= slab_high) take(p.y());
    if (p.x() == q.x()) continue;
    for (const double plane : {slab_low, slab_high}) {
      const double t = (plane - p.x()) / (q.x() - p.x());
      if (t >= 0.0 && t <= 1.0) take(p.y() + t * (q.y() - p.y()));
    }
  }
  if (!(low <= high)) return false;
  int first = 0;
  int last = -1;
  axis_range((low - widen - grid.origin.y()) / grid.resolution,
             (high + widen - grid.origin.y()) / grid.resolution, grid.dims.y(), first, last);
  j_first = std::max(j_first, first);
  j_last = std::min(j_last, last);
  return j_first <= j_last;
}

VoxelRange voxels_near_box(const GridGeometry& grid, const Vec3& low, const Vec3& high) {
  VoxelRange range;
  for (int axis = 0; axis < 3; ++axis) {
    axis_range((low[axis] - grid.origin[axis]) / grid.resolution,
               (high[axis] - grid.origin[axis]) / grid.resolution, grid.dims[axis],
               range.first[axis], range.last[axis]);
  }
  return range;
}

SegmentBoxNearest nearest_segment_box(const Vec3& p0, const Vec3& p1, const Vec3& box_min,
                                      const Vec3& box_max) {
  const Vec3 d = p1 - p0;
  // Where the segment crosses a face plane: the squared distance is one quadratic between.
  std::array<double, 8> breaks{};
  std::size_t break_count = 0;
  breaks[break_count++] = 0.0;
  breaks[break_count++] = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] == 0.0) continue;
    for (const double plane : {box_min[axis], box_max[axis]}) {
      const double s = (plane - p0[axis]) / d[axis];
      if (s > 0.0 && s < 1.0) breaks[break_count++] = s;
    }
  }
  // Insertion sort: at most eight values (std::sort trips GCC 12's -Warray-bounds here).
  for (std::size_t n = 1; n < break_count; ++n) {
    for (std::size_t m = n; m > 0 && breaks[m - 1] > breaks[m]; --m) {
      std::swap(breaks[m - 1], breaks[m]);
    }
  }

  SegmentBoxNearest best;
  best.distance = std::numeric_limits<double>::infinity();
  const auto consider = [&](double s) {
    const Vec3 point = p0 + s * d;
    const Vec3 clamped = point.cwiseMax(box_min).cwiseMin(box_max);
    const double distance = (point - clamped).norm();
    if (distance < best.distance) {
      best = {s, point, clamped, distance};
    }
  };
  consider(0.0);
  for (std::size_t n = 0; n + 1 < break_count; ++n) {
    const double s_low = breaks[n];
    const double s_high = breaks[n + 1];
    if (!(s_high > s_low)) continue;
    // On this piece each axis is below, inside or above the box throughout; the squared
    // distance is sum over the outside axes of (p0 + s d - bound)^2 = A s^2 + 2 B s + C.
    const Vec3 middle = p0 + 0.5 * (s_low + s_high) * d;
    double a_coefficient = 0.0;
    double b_coefficient = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      double bound = middle[axis];
      if (middle[axis] < box_min[axis]) {
        bound = box_min[axis];
      } else if (middle[axis] > box_max[axis]) {
        bound = box_max[axis];
      } else {
        continue;
      }
      a_coefficient += d[axis] * d[axis];
      b_coefficient += d[axis] * (p0[axis] - bound);
    }
    const double s_best =
        a_coefficient > 0.0 ? std::clamp(-b_coefficient / a_coefficient, s_low, s_high) : s_low;
    consider(s_best);
  }
  consider(1.0);
  return best;
}

namespace reference {

std::optional<Index3> occupied_voxel_in_triangle(const VoxelMap& map, const Vec3& a, const Vec3& b,
                                                 const Vec3& c, double margin, double spacing) {
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  const int steps = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
  for (int i = 0; i <= steps; ++i) {
    for (int j = 0; i + j <= steps; ++j) {
      const double u = static_cast<double>(i) / steps;
      const double v = static_cast<double>(j) / steps;
      const Vec3 point = a + u * (b - a) + v * (c - a);
      if ((point - a).norm() <= margin || (point - b).norm() <= margin ||
          (point - c).norm() <= margin) {
        continue;
      }
      const std::optional<Index3> voxel = map.geometry().voxel_containing(point);
      if (voxel && map.occupied(*voxel)) return voxel;
    }
  }
  return std::nullopt;
}

double segment_box_distance(const Vec3& p0, const Vec3& p1, const Vec3& box_min,
                            const Vec3& box_max, int samples) {
  double best = std::numeric_limits<double>::infinity();
  for (int n = 0; n <= samples; ++n) {
    const Vec3 point = p0 + (static_cast<double>(n) / samples) * (p1 - p0);
    best = std::min(best, (point - point.cwiseMax(box_min).cwiseMin(box_max)).norm());
  }
  return best;
}

}  // namespace reference

}  // namespace tava::detail
