#include "tava/map/octomap_import.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "map/reader_test_support.hpp"
#include "tava/core/error.hpp"

namespace tava {
namespace {

using test_support::append_bytes;
using test_support::expect_every_prefix_fails_or_is_whole;
using test_support::input_error_message;
using test_support::ScratchDir;

using CubeKey = std::tuple<double, double, double, double>;

std::set<CubeKey> cube_set(const std::vector<OccupiedCube>& cubes) {
  std::set<CubeKey> keys;
  for (const OccupiedCube& cube : cubes) {
    keys.emplace(cube.center.x(), cube.center.y(), cube.center.z(), cube.size);
  }
  return keys;
}

// The tree's own occupied leaves, the oracle for what the reader returns.
std::set<CubeKey> occupied_leaves(const octomap::OcTree& tree) {
  std::set<CubeKey> keys;
  for (auto leaf = tree.begin_leafs(); leaf != tree.end_leafs(); ++leaf) {
    if (tree.isNodeOccupied(*leaf)) {
      keys.emplace(leaf.getX(), leaf.getY(), leaf.getZ(), leaf.getSize());
    }
  }
  return keys;
}

// Scattered occupied voxels, a 2 x 2 x 2 block that prunes to one 0.2 m leaf, and free space.
std::unique_ptr<octomap::OcTree> small_tree() {
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  const std::vector<octomap::point3d> occupied = {{0.05F, 0.05F, 0.05F},
                                                  {-0.35F, 0.25F, 0.95F},
                                                  {0.75F, -0.65F, -0.15F},
                                                  {-0.95F, -0.95F, 0.55F}};
  for (const auto& point : occupied) {
    for (int update = 0; update < 3; ++update) {  // updated unevenly: different log-odds
      tree->updateNode(point, true);
    }
  }
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < 2; ++k) {
        tree->updateNode(octomap::point3d(0.45F + 0.1F * static_cast<float>(i),
                                          0.45F + 0.1F * static_cast<float>(j),
                                          -0.55F + 0.1F * static_cast<float>(k)),
                         true);
      }
    }
  }
  for (const auto& point :
       std::vector<octomap::point3d>{{0.15F, 0.05F, 0.05F}, {-0.55F, 0.45F, 0.35F}}) {
    tree->updateNode(point, false);
  }
  return tree;
}

std::string full_tree_bytes(const octomap::OcTree& tree) {
  std::ostringstream stream;
  tree.write(stream);
  return stream.str();
}

// writeBinary turns the tree to maximum likelihood and prunes it first: `tree` changes.
std::string binary_bytes(octomap::OcTree& tree) {
  std::ostringstream stream;
  tree.writeBinary(stream);
  return stream.str();
}

// Header lines: 1 magic, 2 id, 3 size, 4 res, 5 data.
std::string bt_header(const std::string& size, const std::string& res = "0.1") {
  return "# Octomap OcTree binary file\nid OcTree\nsize " + size + "\nres " + res + "\ndata\n";
}
std::string ot_header(const std::string& size) {
  return "# Octomap OcTree file\nid OcTree\nsize " + size + "\nres 0.1\ndata\n";
}

// .bt bytes of a chain from the root down through child 0 of each level: `inner` inner nodes,
// the last of which holds one occupied leaf.
std::string bt_chain(int inner) {
  std::string bytes;
  for (int level = 0; level + 1 < inner; ++level) {
    bytes += std::string("\x03\x00", 2);
  }
  return bytes + std::string("\x02\x00", 2);
}

// .ot bytes of a chain of `nodes` nodes, each but the last with child 0.
std::string ot_chain(int nodes) {
  std::string bytes;
  for (int node = 0; node < nodes; ++node) {
    append_bytes(bytes, 1.5F);
    bytes += node + 1 < nodes ? '\x01' : '\x00';
  }
  return bytes;
}

TEST(OctomapImport, FullTreeFileHoldsTheTreesOccupiedLeaves) {
  const std::unique_ptr<octomap::OcTree> tree = small_tree();
  const ScratchDir dir;
  const std::string path = dir.path("map.ot");
  ASSERT_TRUE(tree->write(path));
  const std::vector<OccupiedCube> cubes = read_octomap(path);
  EXPECT_EQ(cube_set(cubes), occupied_leaves(*tree));
  EXPECT_EQ(cubes.size(), 5U);  // four scattered voxels and the pruned block
  EXPECT_EQ(cube_set(parse_octomap(full_tree_bytes(*tree), "ot", "memory.ot")), cube_set(cubes));
}

TEST(OctomapImport, BinaryFileHoldsThePrunedTreesOccupiedLeaves) {
  const std::unique_ptr<octomap::OcTree> tree = small_tree();
  const ScratchDir dir;
  const std::string path = dir.path("map.bt");
  ASSERT_TRUE(tree->writeBinary(path));
  const std::vector<OccupiedCube> cubes = read_octomap(path);
  EXPECT_EQ(cube_set(cubes), occupied_leaves(*tree));
  EXPECT_EQ(cubes.size(), 5U);
  EXPECT_TRUE(cube_set(cubes).count({0.5, 0.5, -0.5, 0.2}) == 1);  // the block, as one leaf
  EXPECT_EQ(cube_set(parse_octomap(binary_bytes(*tree), "bt", "memory.bt")), cube_set(cubes));
}

TEST(OctomapImport, ReadsHandMadeTreesAndEmptyOnes) {
  // 15 inner nodes and a leaf at depth 16: child 0 all the way down is key 0 on every axis.
  const std::vector<OccupiedCube> cubes =
      parse_octomap(bt_header("17") + bt_chain(16), "bt", "x.bt");
  ASSERT_EQ(cubes.size(), 1U);
  EXPECT_DOUBLE_EQ(cubes[0].size, 0.1);
  EXPECT_NEAR(cubes[0].center.x(), -3276.75, 1e-9);
  // A lone root with log-odds 1.5 is one occupied cube as large as the whole tree.
  const std::vector<OccupiedCube> root = parse_octomap(ot_header("1") + ot_chain(1), "ot", "x.ot");
  ASSERT_EQ(root.size(), 1U);
  EXPECT_NEAR(root[0].size, 0.1 * 65536, 1e-6);
  EXPECT_TRUE(parse_octomap(bt_header("0"), "bt", "empty.bt").empty());
  octomap::OcTree empty(0.05);
  EXPECT_TRUE(parse_octomap(binary_bytes(empty), "bt", "empty.bt").empty());
  EXPECT_TRUE(parse_octomap(full_tree_bytes(empty), "ot", "empty.ot").empty());
  // Comments, blank lines and the pre-1.0 id are fine.
  EXPECT_EQ(
      parse_octomap("# Octomap OcTree binary file\n# comment\n\nid 1\nres 0.1\nsize 17\ndata\n" +
                        bt_chain(16),
                    "bt", "old.bt")
          .size(),
      1U);
}

TEST(OctomapTruncation, EveryPrefixOfEitherFileFails) {
  const std::unique_ptr<octomap::OcTree> tree = small_tree();
  const std::string full = full_tree_bytes(*tree);
  const std::string binary = binary_bytes(*tree);
  const auto parse_ot = [](const std::string& bytes) {
    return cube_set(parse_octomap(bytes, "ot", "cut.ot"));
  };
  const auto parse_bt = [](const std::string& bytes) {
    return cube_set(parse_octomap(bytes, "bt", "cut.bt"));
  };
  EXPECT_EQ(expect_every_prefix_fails_or_is_whole(full, parse_ot, parse_ot(full)), 0U);
  EXPECT_EQ(expect_every_prefix_fails_or_is_whole(binary, parse_bt, parse_bt(binary)), 0U);
}

struct BadMap {
  const char* what;
  std::string bytes;
  const char* format;
  int line;  // 0 where the message names no line
  std::string says;
};

TEST(OctomapErrors, HeaderAndTreeProblemsNameTheLine) {
  const std::string leaf = bt_chain(16);
  const std::vector<BadMap> cases = {
      {"empty", "", "bt", 0, "empty file"},
      {"not octomap", "hello\n", "bt", 1, "not an OctoMap file"},
      {"ot as bt", ot_header("1") + ot_chain(1), "bt", 1, "full-tree OctoMap file (.ot)"},
      {"bt as ot", bt_header("17") + leaf, "ot", 1, "binary OctoMap file (.bt)"},
      {"no id", "# Octomap OcTree binary file\nsize 17\nres 0.1\ndata\n" + leaf, "bt", 4,
       "no 'id' line"},
      {"no size", "# Octomap OcTree binary file\nid OcTree\nres 0.1\ndata\n" + leaf, "bt", 4,
       "no 'size' line"},
      {"no res", "# Octomap OcTree binary file\nid OcTree\nsize 17\ndata\n" + leaf, "bt", 4,
       "no 'res' line"},
      {"no data", "# Octomap OcTree binary file\nid OcTree\nsize 17\nres 0.1\n", "bt", 4,
       "without a 'data' line"},
      {"data value", "# Octomap OcTree binary file\nid OcTree\nsize 17\nres 0.1\ndata 1\n", "bt", 5,
       "'data' must stand alone"},
      {"colour tree",
       "# Octomap OcTree binary file\nid ColorOcTree\nsize 17\nres 0.1\ndata\n" + leaf, "bt", 2,
       "id 'ColorOcTree': only OcTree maps are supported"},
      {"unknown key", "# Octomap OcTree binary file\nid OcTree\ncolour red\n", "bt", 3,
       "unknown header key 'colour'"},
      {"twice", "# Octomap OcTree binary file\nres 0.1\nres 0.2\n", "bt", 3, "res appears twice"},
      {"no value", "# Octomap OcTree binary file\nres\n", "bt", 2, "res takes one value"},
      {"res 0", bt_header("17", "0") + leaf, "bt", 4, "res '0' is not a resolution"},
      {"res negative", bt_header("17", "-0.1") + leaf, "bt", 4, "res '-0.1'"},
      {"res nan", bt_header("17", "nan") + leaf, "bt", 4, "res 'nan'"},
      {"res inf", bt_header("17", "inf") + leaf, "bt", 4, "res 'inf'"},
      {"res huge", bt_header("17", "1e9") + leaf, "bt", 4, "res '1e9'"},
      {"res tiny", bt_header("17", "1e-300") + leaf, "bt", 4, "res '1e-300'"},
      {"res garbage", bt_header("17", "0.1m") + leaf, "bt", 4, "res '0.1m'"},
      {"size huge", bt_header("1000000000000") + leaf, "bt", 3,
       "is not a node count up to 33554432"},
      {"size negative", bt_header("-1") + leaf, "bt", 3, "size '-1'"},
      {"deeper than 16", bt_header("100") + bt_chain(17), "bt", 5,
       "tree data at byte offset 91: the tree is deeper than 16 levels"},
      {"all ones", bt_header("100000") + std::string(4096, '\xff'), "bt", 5, "deeper than 16"},
      {"childless inner node", bt_header("1") + std::string(2, '\0'), "bt", 5,
       "an inner node has no children"},
      {"fewer nodes", bt_header("5") + std::string("\x02\x00", 2), "bt", 5,
       "the tree has 2 nodes, the header's size says 5"},
      {"more nodes", bt_header("1") + std::string("\xaa\xaa", 2), "bt", 5,
       "more nodes than the header's size of 1"},
      {"trailing", bt_header("17") + leaf + "\n", "bt", 5, "1 bytes after the tree"},
      {"truncated", bt_header("17") + leaf.substr(0, 20), "bt", 5,
       "file ends inside a node's child bits (truncated)"},
      {"nan log-odds", ot_header("1") + std::string("\x00\x00\xc0\x7f\x00", 5), "ot", 5,
       "a node's log-odds is not a finite number"},
      {"ot deeper than 16", ot_header("18") + ot_chain(18), "ot", 5, "deeper than 16 levels"},
      {"ot truncated", ot_header("3") + ot_chain(3).substr(0, 12), "ot", 5,
       "file ends inside a node's log-odds (truncated)"},
      {"unknown format", "", "oct", 0, "unknown OctoMap format 'oct'"},
  };
  for (const BadMap& bad : cases) {
    SCOPED_TRACE(bad.what);
    const std::string source = std::string("map.") + bad.format;
    const std::string message =
        input_error_message([&] { parse_octomap(bad.bytes, bad.format, source); });
    const std::string where =
        bad.line > 0 ? source + ":" + std::to_string(bad.line) + ": " : source + ": ";
    EXPECT_EQ(message.rfind(where, 0), 0U) << message;
    EXPECT_NE(message.find(bad.says), std::string::npos) << message;
  }
}

TEST(OctomapErrors, FilesThatCannotBeRead) {
  const ScratchDir dir;
  EXPECT_NE(input_error_message([&] { read_octomap(dir.path("missing.bt")); }).find("cannot open"),
            std::string::npos);
  const std::string wrong = dir.write("map.octomap", bt_header("0"));
  EXPECT_NE(input_error_message([&] { read_octomap(wrong); }).find("unknown OctoMap format"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] { read_octomap(dir.path("")); }).find("unknown OctoMap format"),
            std::string::npos);
}

// A voxel is filled exactly when its centre lies inside some cube: the oracle for grids whose
// voxel faces line up with the tree's.
std::size_t voxels_with_centre_in_a_cube(const std::vector<OccupiedCube>& cubes,
                                         const VoxelMap& map) {
  const GridGeometry& grid = map.geometry();
  std::size_t filled = 0;
  for (std::size_t index = 0; index < grid.voxel_count(); ++index) {
    const Vec3 centre = grid.center(grid.voxel_of_index(index));
    const bool inside = std::any_of(cubes.begin(), cubes.end(), [&](const OccupiedCube& cube) {
      return ((centre - cube.center).cwiseAbs().array() < 0.5 * cube.size).all();
    });
    EXPECT_EQ(map.occupied(index), inside) << "voxel " << index;
    filled += inside ? 1 : 0;
  }
  return filled;
}

TEST(OctomapRasterize, LeavesFillTheVoxelsTheyCover) {
  const std::unique_ptr<octomap::OcTree> tree = small_tree();
  const std::vector<OccupiedCube> cubes = parse_octomap(binary_bytes(*tree), "bt", "map.bt");
  VoxelMap map(make_grid_geometry(Vec3(-1, -1, -1), Vec3(1, 1, 1), 0.1));
  const ObjectId id = map.add_object({"octomap", {9, 9, 9}, false});
  EXPECT_EQ(rasterize_cubes(cubes, id, map), 4U + 8U);
  EXPECT_EQ(voxels_with_centre_in_a_cube(cubes, map), 12U);
  EXPECT_EQ(rasterize_cubes(cubes, id, map), 0U);  // nothing new the second time
}

TEST(OctomapRasterize, CubesFillWhatTheyOverlapWithPositiveVolume) {
  const GridGeometry grid = make_grid_geometry(Vec3::Zero(), Vec3(1, 1, 1), 0.25);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto filled = [&](const OccupiedCube& cube) {
    VoxelMap map(grid);
    return rasterize_cubes({cube}, map.add_object({"cube", {1, 1, 1}, false}), map);
  };
  EXPECT_EQ(filled({Vec3(0.5, 0.5, 0.5), 0.5}), 8U);        // faces on voxel faces
  EXPECT_EQ(filled({Vec3(0.125, 0.125, 0.125), 0.1}), 1U);  // finer than a voxel
  EXPECT_EQ(filled({Vec3(0.25, 0.125, 0.125), 0.1}), 2U);   // across one voxel face
  EXPECT_EQ(filled({Vec3(0.25, 0.25, 0.25), 0.1}), 8U);     // across a voxel corner
  EXPECT_EQ(filled({Vec3(1.0, 0.5, 0.5), 0.5}), 4U);        // half outside the map
  EXPECT_EQ(filled({Vec3(1.125, 0.5, 0.5), 0.25}), 0U);     // touching the map's face
  EXPECT_EQ(filled({Vec3(5, 5, 5), 1.0}), 0U);              // outside
  EXPECT_EQ(filled({Vec3(0, 0, 0), 1e300}), 64U);           // huge: no overflow
  EXPECT_EQ(filled({Vec3(nan, 0.5, 0.5), 0.5}), 0U);        // not a cube
  EXPECT_EQ(filled({Vec3(0.5, 0.5, 0.5), -1.0}), 0U);
}

}  // namespace
}  // namespace tava
