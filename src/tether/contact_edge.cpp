#include "tava/tether/contact_edge.hpp"

#include <cmath>

namespace tava {

std::optional<ContactEdge> contact_edge_in(const VoxelMap& map, const ContactPoint& contact,
                                           double face_tolerance) {
  const GridGeometry& grid = map.geometry();
  const double resolution = grid.resolution;
  const Vec3 relative = (contact.point - grid.origin) / resolution;
  Index3 solid;
  Index3 outside;
  int edge_axis = -1;
  int near_faces = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double plane = std::round(relative[axis]);
    if (std::abs(relative[axis] - plane) < face_tolerance) {
      ++near_faces;
      const int side = relative[axis] > plane ? 1 : -1;
      solid[axis] = static_cast<int>(plane) - (side > 0 ? 1 : 0);
      outside[axis] = solid[axis] + side;
    } else {
      edge_axis = axis;
      solid[axis] = static_cast<int>(std::floor(relative[axis]));
      outside[axis] = solid[axis];
    }
  }
  if (near_faces != 2) {
    return std::nullopt;
  }
  const auto on_edge = [&](int step) {
    const Index3 along = Index3::Unit(edge_axis) * step;
    return grid.contains(solid + along) && map.object_at(solid + along) == contact.object &&
           !map.occupied_or_outside_free(outside + along);
  };
  if (!on_edge(0)) {
    return std::nullopt;
  }
  int first = 0;
  while (on_edge(first - 1)) --first;
  int last = 0;
  while (on_edge(last + 1)) ++last;
  ContactEdge edge{contact.point, contact.point};
  edge.low[edge_axis] = grid.origin[edge_axis] + (solid[edge_axis] + first) * resolution;
  edge.high[edge_axis] = grid.origin[edge_axis] + (solid[edge_axis] + last + 1) * resolution;
  return edge;
}

}  // namespace tava
