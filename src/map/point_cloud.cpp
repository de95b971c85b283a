#include "tava/map/point_cloud.hpp"

#include "map/pcd_reader.hpp"
#include "map/ply_reader.hpp"
#include "tava/core/error.hpp"
#include "tava/io/file_bytes.hpp"
#include "tava/io/number_text.hpp"

namespace tava {
namespace {

// 2 GiB: over a hundred million points; a larger file is not a map of one site.
constexpr std::size_t kMaxPointCloudFileBytes = std::size_t{1} << 31;

}  // namespace

std::vector<Vec3> read_point_cloud(const std::string& path) {
  const std::string extension = file_extension(path);
  if (extension != "pcd" && extension != "ply") {
    throw InputError(path, "unknown point-cloud format " + quoted(extension) +
                               " (expected a .pcd or .ply file)");
  }
  return parse_point_cloud(read_file_bytes(path, kMaxPointCloudFileBytes), extension, path);
}

std::vector<Vec3> parse_point_cloud(const std::string& bytes, const std::string& format,
                                    const std::string& source) {
  if (bytes.size() > kMaxPointCloudFileBytes) {
    throw InputError(source, "more than " + std::to_string(kMaxPointCloudFileBytes) +
                                 " bytes, the most this reader loads");
  }
  if (format == "pcd") {
    return parse_pcd(bytes, source);
  }
  if (format == "ply") {
    return parse_ply(bytes, source);
  }
  throw InputError(source,
                   "unknown point-cloud format " + quoted(format) + " (expected pcd or ply)");
}

// A voxel that already holds `id` (from an earlier point or call) is not counted again.
std::size_t rasterize_points(const std::vector<Vec3>& points, ObjectId id, VoxelMap& map) {
  std::size_t newly_filled = 0;
  for (const Vec3& point : points) {
    const std::optional<Index3> voxel = map.geometry().voxel_containing(point);
    if (voxel && map.object_at(*voxel) != id) {
      map.set(*voxel, id);
      ++newly_filled;
    }
  }
  return newly_filled;
}

}  // namespace tava
