// A float per voxel on a grid: the distance and visibility fields.
#pragma once

#include <vector>

#include "tava/map/grid_geometry.hpp"

namespace tava {

struct ScalarField {
  GridGeometry geometry;
  std::vector<float> values;  // C order, geometry.voxel_count() entries

  float at(const Index3& voxel) const { return values[geometry.index(voxel)]; }
};

}  // namespace tava
