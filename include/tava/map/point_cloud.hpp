// Point-cloud files: PCD (ASCII and binary) and PLY (ASCII and binary little-endian).
#pragma once

#include <string>
#include <vector>

#include "tava/map/voxel_map.hpp"

namespace tava {

// Reads the x, y, z fields of every point. Throws InputError ("file:line: what is wrong", the
// line of the header entry at fault, or the byte offset for binary data) on an empty,
// truncated, malformed or hostile file: nothing is returned half-read. Points with a
// non-finite coordinate (PCD's NaN for "no return") are skipped, as sensors write them.
std::vector<Vec3> read_point_cloud(const std::string& path);

// The same from bytes in memory; `source` names them in errors. `format` is "pcd" or "ply".
std::vector<Vec3> parse_point_cloud(const std::string& bytes, const std::string& format,
                                    const std::string& source);

// Fills the voxel holding each point that lies inside the map with `id`; returns the count
// of voxels newly filled. Points outside the map are ignored.
std::size_t rasterize_points(const std::vector<Vec3>& points, ObjectId id, VoxelMap& map);

}  // namespace tava
