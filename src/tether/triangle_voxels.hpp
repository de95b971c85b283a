// Exact geometry of triangles and segments against voxel cubes, for the contact planner's
// relaxation test and contact placement. Private to the tether module; the dense-sampling
// references at the end exist only for the tests.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "tava/core/types.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava::detail {

using Triangle = std::array<Vec3, 3>;

// Whether the closed triangle (a, b, c) and the closed axis-aligned box centred at `center`
// with half edge lengths `half_size` share a point (touching counts). The separating axis
// test of Akenine-Moller: the box's three face normals, the triangle's normal and the nine
// cross products of a box axis with a triangle edge. Degenerate triangles (segments, points)
// are handled: an axis that comes out zero separates nothing and is skipped.
bool triangle_overlaps_box(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& center,
                           const Vec3& half_size);

// The part of the closed triangle (a, b, c) inside the closed box [box_min, box_max]: a convex
// polygon of up to nine corners (Sutherland-Hodgman clipping by the six face planes), empty
// when they do not meet. Rounding can lose a polygon that only touches the box.
struct ClippedPolygon {
  std::array<Vec3, 12> corners;
  int count = 0;
};
ClippedPolygon clip_triangle_to_box(const Vec3& a, const Vec3& b, const Vec3& c,
                                    const Vec3& box_min, const Vec3& box_max);

// Whether the closed triangle (a, b, c) overlaps the closed box at `center` somewhere farther
// than `margin` from every corner of the triangle: triangle_overlaps_box, except that a box
// the triangle meets only within `margin` of one of its corners does not count (the part of
// the triangle in the box, which is convex, lies in that corner's ball). With overlapping
// balls (a side shorter than 2 * margin) such a box counts, erring towards an overlap.
bool triangle_overlaps_box_beyond_corners(const Vec3& a, const Vec3& b, const Vec3& c,
                                          const Vec3& center, const Vec3& half_size, double margin);

// The voxel index range along each axis whose closed cubes can meet the box [low, high],
// clamped to the grid; empty (first > last on some axis) when it misses the grid.
struct VoxelRange {
  Index3 first = Index3::Zero();
  Index3 last = Index3::Constant(-1);
  bool empty() const { return (first.array() > last.array()).any(); }
};
VoxelRange voxels_near_box(const GridGeometry& grid, const Vec3& low, const Vec3& high);

// A conservative test on the triangle's plane that skips boxes cheaply: a box whose centre
// lies farther from the plane than the box reaches along its normal, plus a slack far above
// the rounding of the exact test, cannot overlap the triangle. Not `usable` (then it skips
// nothing) for a triangle so thin that its plane is poorly determined.
struct TrianglePlaneFilter {
  bool usable = false;
  Vec3 normal = Vec3::Zero();  // unit
  double offset = 0.0;         // normal . a
  double reach = 0.0;          // half_size . |normal| + slack
  double rounding = 0.0;       // far above the rounding of distance(), far below the slack

  // The signed distance from the plane, in metres.
  double distance(const Vec3& point) const { return normal.dot(point) - offset; }
  bool may_overlap(const Vec3& center) const {
    return !usable || std::abs(distance(center)) <= reach;
  }
};
TrianglePlaneFilter triangle_plane_filter(const Vec3& a, const Vec3& b, const Vec3& c,
                                          const Vec3& half_size);

// Narrows [j_first, j_last] to the voxel rows along y whose closed cubes in the slab of
// voxels i (along x, widened a little) can meet the triangle: those near the y-range of the
// triangle's part in the slab. False when none can.
bool triangle_rows_in_slab(const GridGeometry& grid, const Vec3& a, const Vec3& b, const Vec3& c,
                           int i, int& j_first, int& j_last);

// Visits, in C order, every voxel of the grid for which `wanted(flat_index)` holds and whose
// closed cube the triangle overlaps beyond `margin` of its corners
// (triangle_overlaps_box_beyond_corners), until `visit(voxel)` returns true. Returns whether
// it did. `wanted` comes first because it is cheap (an occupancy lookup) and the overlap test
// is not. Boxes that cannot overlap are skipped before either: rows along y outside the
// triangle's part in each slab along x, then the parts of each column along z that lie away
// from the triangle's plane (the rest widened by a voxel each way), then single boxes by the
// plane filter. What is visited does not change.
template <typename Wanted, typename Visit>
bool find_voxel_overlapping_triangle(const GridGeometry& grid, const Vec3& a, const Vec3& b,
                                     const Vec3& c, double margin, Wanted wanted, Visit visit) {
  const VoxelRange range =
      voxels_near_box(grid, a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c));
  if (range.empty()) return false;
  const Vec3 half_size = Vec3::Constant(0.5 * grid.resolution);
  const TrianglePlaneFilter plane = triangle_plane_filter(a, b, c, half_size);
  for (int i = range.first.x(); i <= range.last.x(); ++i) {
    int j_first = range.first.y();
    int j_last = range.last.y();
    if (!triangle_rows_in_slab(grid, a, b, c, i, j_first, j_last)) continue;
    for (int j = j_first; j <= j_last; ++j) {
      int k_first = range.first.z();
      int k_last = range.last.z();
      if (plane.usable) {
        // |distance(centre)| <= reach along the column: an interval of k, widened by one.
        const double at_bottom = plane.distance(grid.center(Index3(i, j, 0)));
        const double per_voxel = plane.normal.z() * grid.resolution;
        const double k_low = (-plane.reach - at_bottom) / per_voxel;
        const double k_high = (plane.reach - at_bottom) / per_voxel;
        const double lowest = std::floor(std::min(k_low, k_high)) - 1.0;
        const double highest = std::ceil(std::max(k_low, k_high)) + 1.0;
        if (std::isfinite(lowest) && std::isfinite(highest)) {
          if (lowest > k_last || highest < k_first) continue;
          k_first = static_cast<int>(std::max(lowest, static_cast<double>(k_first)));
          k_last = static_cast<int>(std::min(highest, static_cast<double>(k_last)));
        } else if (plane.normal.z() == 0.0 && std::abs(at_bottom) > plane.reach + plane.rounding) {
          continue;  // a vertical plane: the distance is the same all along the column
        }
      }
      for (int k = k_first; k <= k_last; ++k) {
        if (!wanted(grid.index(i, j, k))) continue;
        const Index3 voxel(i, j, k);
        const Vec3 center = grid.center(voxel);
        if (plane.may_overlap(center) &&
            triangle_overlaps_box_beyond_corners(a, b, c, center, half_size, margin) &&
            visit(voxel)) {
          return true;
        }
      }
    }
  }
  return false;
}

// The points of a segment and of an axis-aligned box that are nearest each other.
struct SegmentBoxNearest {
  double s = 0.0;                     // segment parameter of the nearest point, in [0, 1]
  Vec3 segment_point = Vec3::Zero();  // p0 + s * (p1 - p0)
  Vec3 box_point = Vec3::Zero();      // segment_point clamped to the box
  double distance = 0.0;              // between the two, metres (0 when they meet)
};

// Exact up to rounding: the squared distance from the segment p0 -> p1 to the box
// [box_min, box_max] is piecewise quadratic in s, with breaks where the segment crosses a
// face plane; each piece is minimized in closed form. Ties keep the smallest s.
SegmentBoxNearest nearest_segment_box(const Vec3& p0, const Vec3& p1, const Vec3& box_min,
                                      const Vec3& box_max);

namespace reference {

// Triangle-in-occupied-voxel by dense sampling: points a + u (b - a) + v (c - a) on a
// barycentric grid whose spacing is at most `spacing` metres, skipping those within `margin`
// of a corner; returns the voxel of the first sample that lies in an occupied voxel. Misses
// overlaps thinner than the spacing, so it can only confirm the exact test: whatever voxel it
// finds, the exact test must find too.
std::optional<Index3> occupied_voxel_in_triangle(const VoxelMap& map, const Vec3& a, const Vec3& b,
                                                 const Vec3& c, double margin, double spacing);

// The smallest distance from `samples` + 1 evenly spaced points of the segment to the box.
double segment_box_distance(const Vec3& p0, const Vec3& p1, const Vec3& box_min,
                            const Vec3& box_max, int samples);

}  // namespace reference

}  // namespace tava::detail
