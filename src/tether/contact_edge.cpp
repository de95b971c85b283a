#include "tava/tether/contact_edge.hpp"

#include <cmath>

namespace tava {

std::optional<ContactEdge> contact_edge_in(const VoxelMap& map, const ContactPoint& contact,
                                           double face_tolerance) {
  const GridGeometry& grid = map.geometry();
  const double resolution = grid.resolution;
  const Vec3 relative = (contact.point - grid.origin) / resolution;
  // Per axis: whether the contact lies near a voxel plane, and the cube it grazes (solid) and
  // the free cube it lies in (outside) should that plane be a face of the object.
  Index3 face_solid;
  Index3 face_outside;
  Index3 inside;
  bool near_plane[3];
  int near_count = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double plane = std::round(relative[axis]);
    near_plane[axis] = std::abs(relative[axis] - plane) < face_tolerance;
    near_count += near_plane[axis] ? 1 : 0;
    const int side = relative[axis] > plane ? 1 : -1;
    face_solid[axis] = static_cast<int>(plane) - (side > 0 ? 1 : 0);
    face_outside[axis] = face_solid[axis] + side;
    inside[axis] = static_cast<int>(std::floor(relative[axis]));
  }
  // The edge runs along `edge_axis`; the other two axes are faces.
  const auto cubes_for = [&](int edge_axis, Index3& solid, Index3& outside) {
    for (int axis = 0; axis < 3; ++axis) {
      solid[axis] = axis == edge_axis ? inside[axis] : face_solid[axis];
      outside[axis] = axis == edge_axis ? inside[axis] : face_outside[axis];
    }
  };
  const auto on_edge = [&](int edge_axis, const Index3& solid, const Index3& outside, int step) {
    const Index3 along = Index3::Unit(edge_axis) * step;
    return grid.contains(solid + along) && map.object_at(solid + along) == contact.object &&
           !map.occupied_or_outside_free(outside + along);
  };
  // Near two planes: the third axis is the edge's. Near three, the contact may still lie on
  // an edge that happens to pass within the tolerance of a plane across it (a vertical edge at
  // any height is 1 cm from a horizontal plane one time in five on a 0.1 m grid): that axis
  // is the edge's when the object goes on across the plane, and exactly one may. A corner,
  // where the object ends at all three planes, has none.
  int edge_axis = -1;
  if (near_count == 2) {
    for (int axis = 0; axis < 3; ++axis) {
      if (!near_plane[axis]) edge_axis = axis;
    }
  } else if (near_count == 3) {
    for (int axis = 0; axis < 3; ++axis) {
      Index3 solid;
      Index3 outside;
      cubes_for(axis, solid, outside);
      if (!on_edge(axis, solid, outside, 0)) continue;
      if (edge_axis >= 0) return std::nullopt;  // two edges meet here: no single one
      edge_axis = axis;
    }
  }
  if (edge_axis < 0) {
    return std::nullopt;
  }
  Index3 solid;
  Index3 outside;
  cubes_for(edge_axis, solid, outside);
  if (!on_edge(edge_axis, solid, outside, 0)) {
    return std::nullopt;
  }
  int first = 0;
  while (on_edge(edge_axis, solid, outside, first - 1)) --first;
  int last = 0;
  while (on_edge(edge_axis, solid, outside, last + 1)) ++last;
  ContactEdge edge{contact.point, contact.point};
  edge.low[edge_axis] = grid.origin[edge_axis] + (solid[edge_axis] + first) * resolution;
  edge.high[edge_axis] = grid.origin[edge_axis] + (solid[edge_axis] + last + 1) * resolution;
  return edge;
}

bool clear_of_edge_ends(const VoxelMap& map, const ContactPoint& contact, double margin) {
  if (!(margin > 0.0)) return true;
  const std::optional<ContactEdge> edge = contact_edge_in(map, contact);
  if (!edge) return false;
  const Vec3 span = edge->high - edge->low;
  const double length = span.norm();
  const double along = (contact.point - edge->low).dot(span) / length;
  return along >= margin && length - along >= margin;
}

bool wraps_round_corner(const VoxelMap& map, const ContactPoint& below,
                        const ContactPoint& contact) {
  if (below.object == kFreeSpace || below.object != contact.object) return false;
  const std::optional<ContactEdge> lower = contact_edge_in(map, below);
  const std::optional<ContactEdge> upper = contact_edge_in(map, contact);
  if (!lower || !upper) return false;
  // Edges along the same axis (the same edge, or one that goes on past the other's end) turn
  // no corner: the tether slides straight on.
  const Vec3 lower_axis = (lower->high - lower->low).normalized();
  const Vec3 upper_axis = (upper->high - upper->low).normalized();
  if (std::abs(lower_axis.dot(upper_axis)) > 0.5) return false;
  const double near = 0.5 * map.geometry().resolution;
  for (const Vec3& a : {lower->low, lower->high}) {
    for (const Vec3& b : {upper->low, upper->high}) {
      if ((a - b).norm() < near) return true;
    }
  }
  return false;
}

bool on_level_edge(const VoxelMap& map, const ContactPoint& contact) {
  const std::optional<ContactEdge> edge = contact_edge_in(map, contact);
  return edge && std::abs(edge->high.z() - edge->low.z()) < 1e-9;
}

bool placeable(const VoxelMap& map, const ContactPoint& below, const ContactPoint& contact,
               const ContactPlacementRule& rule) {
  if (!rule.level_edge_contacts && on_level_edge(map, contact)) return false;
  if (!(rule.edge_end_margin > 0.0)) return true;
  return clear_of_edge_ends(map, contact, rule.edge_end_margin) &&
         !wraps_round_corner(map, below, contact);
}

}  // namespace tava
