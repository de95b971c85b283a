#include "tava/map/octomap_import.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <locale>
#include <memory>
#include <sstream>
#include <utility>

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include "map/octomap_format.hpp"
#include "tava/core/error.hpp"
#include "tava/io/file_bytes.hpp"
#include "tava/io/number_text.hpp"

namespace tava {
namespace {

// Room for kMaxOctreeNodes in either encoding (5 bytes a node in .ot) and the header.
constexpr std::size_t kMaxOctomapFileBytes = std::size_t{256} << 20;

OctomapEncoding encoding_named(const std::string& format, const std::string& source) {
  if (format == "bt") {
    return OctomapEncoding::kBinary;
  }
  if (format == "ot") {
    return OctomapEncoding::kFullTree;
  }
  throw InputError(source, "unknown OctoMap format " + quoted(format) + " (expected bt or ot)");
}

// The checked tree behind a header liboctomap cannot misread: whatever the file's header said
// (comments, odd spacing, a deprecated id), liboctomap sees only the values already checked.
std::string canonical_file(const OctomapLayout& layout) {
  char resolution[64];
  // Shortest text that reads back as the same double.
  const auto written = std::to_chars(resolution, resolution + sizeof resolution, layout.resolution);
  std::string file = layout.encoding == OctomapEncoding::kBinary ? "# Octomap OcTree binary file\n"
                                                                 : "# Octomap OcTree file\n";
  file += "id OcTree\nsize " + std::to_string(layout.node_count) + "\nres " +
          std::string(resolution, written.ptr) + "\ndata\n";
  file += layout.tree_bytes;
  return file;
}

std::unique_ptr<octomap::OcTree> load_tree(const OctomapLayout& layout) {
  std::istringstream stream(canonical_file(layout));
  stream.imbue(std::locale::classic());  // liboctomap reads res with operator>>
  std::unique_ptr<octomap::OcTree> tree;
  bool read = false;
  if (layout.encoding == OctomapEncoding::kBinary) {
    tree = std::make_unique<octomap::OcTree>(layout.resolution);
    read = tree->readBinary(stream);
  } else {
    std::unique_ptr<octomap::AbstractOcTree> abstract(octomap::AbstractOcTree::read(stream));
    // The header's id is OcTree, so this holds; the cast is the check that it does.
    if (dynamic_cast<octomap::OcTree*>(abstract.get()) != nullptr) {
      tree.reset(static_cast<octomap::OcTree*>(abstract.release()));
      read = true;
    }
  }
  // The walk already checked the bytes; these hold unless liboctomap changes its format.
  if (!read || stream.fail() || tree->size() != layout.node_count) {
    return nullptr;
  }
  return tree;
}

std::vector<OccupiedCube> occupied_leaves(const octomap::OcTree& tree) {
  std::vector<OccupiedCube> cubes;
  for (auto leaf = tree.begin_leafs(); leaf != tree.end_leafs(); ++leaf) {
    if (tree.isNodeOccupied(*leaf)) {
      // getX() and friends are doubles; getCoordinate() would round them to float.
      cubes.push_back({Vec3(leaf.getX(), leaf.getY(), leaf.getZ()), leaf.getSize()});
    }
  }
  return cubes;
}

}  // namespace

std::vector<OccupiedCube> read_octomap(const std::string& path) {
  const std::string extension = file_extension(path);
  if (extension != "bt" && extension != "ot") {
    throw InputError(
        path, "unknown OctoMap format " + quoted(extension) + " (expected a .bt or .ot file)");
  }
  return parse_octomap(read_file_bytes(path, kMaxOctomapFileBytes), extension, path);
}

std::vector<OccupiedCube> parse_octomap(const std::string& bytes, const std::string& format,
                                        const std::string& source) {
  const OctomapEncoding encoding = encoding_named(format, source);
  if (bytes.size() > kMaxOctomapFileBytes) {
    throw InputError(source, "more than " + std::to_string(kMaxOctomapFileBytes) +
                                 " bytes, the most this reader loads");
  }
  const OctomapLayout layout = check_octomap_bytes(bytes, encoding, source);
  // liboctomap may still throw (std::bad_alloc on a huge but valid tree); nothing it throws
  // may escape as anything but an InputError.
  try {
    const std::unique_ptr<octomap::OcTree> tree = load_tree(layout);
    if (!tree) {
      throw InputError(source, "liboctomap could not read the tree");
    }
    return occupied_leaves(*tree);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& error) {
    throw InputError(source, std::string("liboctomap failed: ") + error.what());
  } catch (...) {
    throw InputError(source, "liboctomap failed");
  }
}

namespace {

// The voxel range [first, last] along one axis whose cells overlap (lo, hi) with positive
// length; empty (first > last) when none do. Computed in doubles and clamped before any cast,
// so a cube far outside the map cannot overflow an int.
std::pair<int, int> overlapping_cells(double lo, double hi, double origin, double resolution,
                                      int cells) {
  const double first = std::floor((lo - origin) / resolution);
  const double last = std::ceil((hi - origin) / resolution) - 1.0;
  const double clamped_first = std::max(first, 0.0);
  const double clamped_last = std::min(last, static_cast<double>(cells) - 1.0);
  if (!(clamped_first <= clamped_last)) {
    return {1, 0};
  }
  return {static_cast<int>(clamped_first), static_cast<int>(clamped_last)};
}

}  // namespace

std::size_t rasterize_cubes(const std::vector<OccupiedCube>& cubes, ObjectId id, VoxelMap& map) {
  const GridGeometry& geometry = map.geometry();
  std::size_t newly_filled = 0;
  for (const OccupiedCube& cube : cubes) {
    if (!cube.center.allFinite() || !(cube.size > 0.0) || !std::isfinite(cube.size)) {
      continue;
    }
    // A leaf whose faces lie on voxel faces must not also fill its neighbours through rounding
    // error, so the cube shrinks by a hair (never by more than a quarter of its size).
    const double shrink = std::min(1e-6 * geometry.resolution, 0.25 * cube.size);
    const double half = 0.5 * cube.size - shrink;
    std::array<std::pair<int, int>, 3> range;
    for (int axis = 0; axis < 3; ++axis) {
      range[axis] =
          overlapping_cells(cube.center[axis] - half, cube.center[axis] + half,
                            geometry.origin[axis], geometry.resolution, geometry.dims[axis]);
    }
    for (int i = range[0].first; i <= range[0].second; ++i) {
      for (int j = range[1].first; j <= range[1].second; ++j) {
        for (int k = range[2].first; k <= range[2].second; ++k) {
          const std::size_t index = geometry.index(i, j, k);
          if (map.object_at(index) != id) {
            map.set(index, id);
            ++newly_filled;
          }
        }
      }
    }
  }
  return newly_filled;
}

}  // namespace tava
