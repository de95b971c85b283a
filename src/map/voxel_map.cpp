#include "tava/map/voxel_map.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace tava {

VoxelMap::VoxelMap(const GridGeometry& geometry)
    : geometry_(geometry), voxels_(geometry.voxel_count(), kFreeSpace) {}

ObjectId VoxelMap::add_object(const MapObject& object) {
  if (objects_.size() >= std::numeric_limits<ObjectId>::max()) {
    throw std::length_error("a map holds at most 65535 objects");
  }
  objects_.push_back(object);
  return static_cast<ObjectId>(objects_.size());
}

std::size_t VoxelMap::occupied_count() const {
  return static_cast<std::size_t>(
      std::count_if(voxels_.begin(), voxels_.end(), [](ObjectId id) { return id != kFreeSpace; }));
}

std::vector<std::uint8_t> VoxelMap::occupancy() const {
  std::vector<std::uint8_t> occupancy(voxels_.size());
  std::transform(voxels_.begin(), voxels_.end(), occupancy.begin(),
                 [](ObjectId id) { return static_cast<std::uint8_t>(id != kFreeSpace); });
  return occupancy;
}

}  // namespace tava
