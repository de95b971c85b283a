#include "sim/sim_tether.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace tava::sim_detail {

namespace {

// A point on a voxel face counts as on it within this fraction of the voxel edge; the grazing
// point is found to far better than that.
constexpr double kFaceTolerance = 1e-4;
// How often the nudge off the obstacle may double before the wrap is given up.
constexpr int kNudgeDoublings = 3;
// Below this, two directions count as parallel (a UAV moving along its own tether).
constexpr double kParallelTolerance = 1e-12;
// Below this component along the edge the sweep bends the tether across the edge, not round
// it, and the sweep's own axis is kept.
constexpr double kEdgeBendAlignment = 0.1;

bool is_free(const VoxelMap& map, const Vec3& point) {
  const std::optional<Index3> voxel = map.geometry().voxel_containing(point);
  return !voxel || !map.occupied(*voxel);
}

bool outside_free(const VoxelMap& map, const Index3& voxel) {
  return !map.occupied_or_outside_free(voxel);
}

}  // namespace

LineOfSight sight_from_anchor(const VoxelMap& map, const Vec3& anchor, const Vec3& end,
                              double clearance) {
  const Vec3 segment = end - anchor;
  const double length = segment.norm();
  if (length <= clearance) {
    return LineOfSight{};
  }
  return line_of_sight(map, anchor + segment * (clearance / length), end);
}

std::optional<Wrap> find_wrap(const VoxelMap& map, const Vec3& anchor, const Vec3& clear_end,
                              const Vec3& blocked_end, const TetherGeometryConfig& config) {
  const Vec3 step = blocked_end - clear_end;
  const double step_length = step.norm();
  double low = 0.0;
  double high = 1.0;
  while ((high - low) * step_length > config.bisection_tolerance) {
    const double middle = 0.5 * (low + high);
    if (middle <= low || middle >= high) {
      break;  // the bracket is as tight as doubles allow
    }
    (sight_from_anchor(map, anchor, clear_end + step * middle, config.anchor_clearance) ? low
                                                                                        : high) =
        middle;
  }
  const Vec3 blocked = clear_end + step * high;
  const LineOfSight sight = sight_from_anchor(map, anchor, blocked, config.anchor_clearance);
  if (sight.clear) {
    return std::nullopt;
  }
  const GridGeometry& grid = map.geometry();
  const Vec3 grazed = sight.blocker.point;
  const Index3 voxel = sight.blocker.voxel;
  const Vec3 centre = grid.center(voxel);
  const double half = 0.5 * grid.resolution;
  // Out of the voxel across every face the grazing point lies on: for a vertical edge the
  // diagonal away from both faces, for a corner away from all three.
  std::array<int, 3> face_side = {0, 0, 0};
  Vec3 outward = Vec3::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    const double from_centre = grazed[axis] - centre[axis];
    if (std::abs(from_centre) >= half * (1.0 - kFaceTolerance)) {
      face_side[axis] = from_centre > 0.0 ? 1 : -1;
      outward[axis] = face_side[axis];
    }
  }
  if (outward.isZero()) {
    return std::nullopt;  // the segment starts inside the obstacle
  }
  outward.normalize();

  Wrap wrap;
  bool placed = false;
  double offset = config.contact_offset;
  for (int attempt = 0; attempt <= kNudgeDoublings && !placed; ++attempt, offset *= 2.0) {
    const Vec3 candidate = grazed + outward * offset;
    placed = is_free(map, candidate) && (candidate - anchor).norm() > config.anchor_clearance &&
             sight_from_anchor(map, anchor, candidate, config.anchor_clearance).clear;
    wrap.contact = candidate;
  }
  if (!placed) {
    return std::nullopt;
  }
  wrap.object = sight.blocker.object;
  wrap.grazing_end = clear_end + step * low;

  // The side the tether bends to: the UAV swept from the clear side to the blocked side, so
  // the outgoing segment turned, relative to the incoming one, in the sweep's direction.
  const Vec3 incoming = (wrap.contact - anchor).normalized();
  Vec3 bend = incoming.cross(step);
  if (bend.norm() <= kParallelTolerance * step_length) {
    bend = incoming.cross(blocked - wrap.contact);
  }
  if (bend.norm() <= kParallelTolerance) {
    return std::nullopt;  // a UAV moving along its tether wraps nothing
  }
  wrap.bend = bend.normalized();

  // The edge: of the axes the grazing point is not on a face of, the one most perpendicular
  // to both segments. It runs as far as the same object fills the voxels behind the contact
  // and the voxels across the grazed faces stay free.
  const Vec3 outgoing = (blocked - wrap.contact).normalized();
  double best_alignment = 2.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double alignment = std::max(std::abs(incoming[axis]), std::abs(outgoing[axis]));
    if (face_side[axis] == 0 && alignment < best_alignment) {
      best_alignment = alignment;
      wrap.edge_axis = axis;
    }
  }
  if (wrap.edge_axis >= 0) {
    const auto on_edge = [&](const Index3& along) {
      if (!grid.contains(along) || map.object_at(along) != wrap.object) {
        return false;
      }
      for (int axis = 0; axis < 3; ++axis) {
        if (face_side[axis] != 0 &&
            !outside_free(map, along + Index3::Unit(axis) * face_side[axis])) {
          return false;
        }
      }
      return true;
    };
    const Index3 unit = Index3::Unit(wrap.edge_axis);
    int first = 0;
    while (on_edge(voxel + unit * (first - 1))) {
      --first;
    }
    int last = 0;
    while (on_edge(voxel + unit * (last + 1))) {
      ++last;
    }
    const int index = voxel[wrap.edge_axis];
    wrap.edge_low = grid.origin[wrap.edge_axis] + (index + first) * grid.resolution;
    wrap.edge_high = grid.origin[wrap.edge_axis] + (index + last + 1) * grid.resolution;
    // A tether over an edge bends about the edge. Measured about the sweep's axis instead, a
    // bend about the edge that has opened past release_angle can still read as closed (the
    // incoming segment's slope tilts that axis off the edge), and the contact is held long
    // after a real tether would have slid off.
    const double along_edge = wrap.bend[wrap.edge_axis];
    if (std::abs(along_edge) > kEdgeBendAlignment) {
      wrap.bend = Vec3::Unit(wrap.edge_axis) * (along_edge > 0.0 ? 1.0 : -1.0);
    }
  }
  return wrap;
}

double bend_side(const Vec3& below, const Vec3& contact, const Vec3& uav, const Vec3& bend) {
  return (contact - below).cross(uav - contact).dot(bend);
}

double shortest_along_axis(const Vec3& below, const Vec3& contact, const Vec3& above, int axis) {
  const auto distance_from_line = [&](const Vec3& point) {
    Vec3 across = point - contact;
    across[axis] = 0.0;
    return across.norm();
  };
  const double below_distance = distance_from_line(below);
  const double above_distance = distance_from_line(above);
  const double total = below_distance + above_distance;
  if (!(total > 0.0)) {
    return contact[axis];
  }
  return below[axis] + (above[axis] - below[axis]) * below_distance / total;
}

}  // namespace tava::sim_detail
