// Exact geometry of triangles and segments against voxel cubes, for the contact planner's
// relaxation test and contact placement. Private to the tether module; the dense-sampling
// references at the end exist only for the tests.
#pragma once

#include <array>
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

// Visits, in C order, every voxel of the grid for which `wanted(flat_index)` holds and whose
// closed cube the triangle overlaps beyond `margin` of its corners
// (triangle_overlaps_box_beyond_corners), until `visit(voxel)` returns true. Returns whether
// it did. `wanted` comes first because it is cheap (an occupancy lookup) and the overlap test
// is not.
template <typename Wanted, typename Visit>
bool find_voxel_overlapping_triangle(const GridGeometry& grid, const Vec3& a, const Vec3& b,
                                     const Vec3& c, double margin, Wanted wanted, Visit visit) {
  const VoxelRange range =
      voxels_near_box(grid, a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c));
  if (range.empty()) return false;
  const Vec3 half_size = Vec3::Constant(0.5 * grid.resolution);
  for (int i = range.first.x(); i <= range.last.x(); ++i) {
    for (int j = range.first.y(); j <= range.last.y(); ++j) {
      for (int k = range.first.z(); k <= range.last.z(); ++k) {
        if (!wanted(grid.index(i, j, k))) continue;
        const Index3 voxel(i, j, k);
        if (triangle_overlaps_box_beyond_corners(a, b, c, grid.center(voxel), half_size, margin) &&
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
