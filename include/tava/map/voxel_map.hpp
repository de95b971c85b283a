// VoxelMap: a dense occupancy grid where each voxel knows which object fills it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tava/map/grid_geometry.hpp"

namespace tava {

using ObjectId = std::uint16_t;
inline constexpr ObjectId kFreeSpace = 0;  // the id of a voxel that no object fills

using Rgb = std::array<std::uint8_t, 3>;

// What a voxel's object id refers to.
struct MapObject {
  std::string name;                     // unique within a map, e.g. "blue-column"
  Rgb colour = {128, 128, 128};         // for pictures and the operator's 3-D view
  bool tether_contact_allowed = false;  // may the tether wrap this object's edges?
};

class VoxelMap {
 public:
  VoxelMap() = default;
  explicit VoxelMap(const GridGeometry& geometry);

  const GridGeometry& geometry() const { return geometry_; }

  // Registers an object and returns its id (1, 2, ...). Throws std::length_error past 65535.
  ObjectId add_object(const MapObject& object);
  // The object with this id; id must be in [1, object_count()].
  const MapObject& object(ObjectId id) const { return objects_.at(id - 1U); }
  std::size_t object_count() const { return objects_.size(); }
  const std::vector<MapObject>& objects() const { return objects_; }

  ObjectId object_at(std::size_t index) const { return voxels_[index]; }
  ObjectId object_at(const Index3& voxel) const { return voxels_[geometry_.index(voxel)]; }
  bool occupied(std::size_t index) const { return voxels_[index] != kFreeSpace; }
  bool occupied(const Index3& voxel) const { return occupied(geometry_.index(voxel)); }
  // Occupied test that treats voxels outside the grid as free, as every field does.
  bool occupied_or_outside_free(const Index3& voxel) const {
    return geometry_.contains(voxel) && occupied(voxel);
  }
  // Whether the voxel containing a point is occupied (a point outside the grid is free).
  bool occupied_at(const Vec3& point) const {
    const std::optional<Index3> voxel = geometry_.voxel_containing(point);
    return voxel && occupied(*voxel);
  }

  // Fills a voxel with an object (or frees it with kFreeSpace). A later object overwrites an
  // earlier one in the same voxel.
  void set(std::size_t index, ObjectId id) { voxels_[index] = id; }
  void set(const Index3& voxel, ObjectId id) { voxels_[geometry_.index(voxel)] = id; }

  // Flat C-order array of object ids, one per voxel.
  const std::vector<ObjectId>& voxels() const { return voxels_; }
  std::size_t occupied_count() const;
  // 1 where a voxel is occupied, 0 where free: the occupancy field.
  std::vector<std::uint8_t> occupancy() const;

 private:
  GridGeometry geometry_;
  std::vector<ObjectId> voxels_;
  std::vector<MapObject> objects_;
};

}  // namespace tava
