#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scenario/scenario_test_support.hpp"
#include "tava/core/error.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava {
namespace {

using testing_support::kValidScenario;
using testing_support::raises_input_error;
using testing_support::with_line;

::testing::AssertionResult map_rejects(const std::string& text, int line,
                                       const std::vector<std::string>& fragments) {
  const Scenario scenario = parse_scenario(text, "test.yaml");
  return raises_input_error([&] { build_map(scenario); }, "test.yaml", line, fragments);
}

ObjectId object_at_point(const VoxelMap& map, const Vec3& point) {
  const std::optional<Index3> voxel = map.geometry().voxel_containing(point);
  return voxel ? map.object_at(*voxel) : kFreeSpace;
}

// A scratch folder, removed with everything in it at the end of the test.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("tava_build_map_test_" + name)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() { std::filesystem::remove_all(path_); }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

TEST(BuildMap, FillsEveryObjectInOrder) {
  const VoxelMap map = build_map(parse_scenario(kValidScenario, "test.yaml"));
  EXPECT_EQ(map.geometry().dims, Index3(40, 30, 21));
  ASSERT_EQ(map.object_count(), 4U);
  EXPECT_EQ(map.object(2).name, "column");
  EXPECT_TRUE(map.object(2).tether_contact_allowed);
  // The floor fills exactly the layer below z = 0.
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 30; ++j) {
      ASSERT_EQ(map.object_at(Index3(i, j, 0)), 1);
    }
  }
  EXPECT_EQ(object_at_point(map, {2.0, 1.5, 1.0}), 2);  // column
  EXPECT_EQ(object_at_point(map, {1.0, 1.0, 0.3}), 3);  // bin
  EXPECT_EQ(object_at_point(map, {3.0, 2.0, 0.5}), 4);  // ball
  EXPECT_EQ(object_at_point(map, {0.5, 0.5, 1.0}), kFreeSpace);
  // The 0.4 m column covers 4 x 4 voxels on each of its 20 layers.
  std::size_t column_voxels = 0;
  for (const ObjectId id : map.voxels()) {
    column_voxels += id == 2 ? 1 : 0;
  }
  EXPECT_EQ(column_voxels, 4U * 4U * 20U);
}

TEST(BuildMap, LaterObjectsOverwriteEarlierOnes) {
  const std::string text =
      with_line(13, "    - {name: ball, sphere: {center: [2, 1.5, 1], radius: 0.1}}");
  const VoxelMap map = build_map(parse_scenario(text, "test.yaml"));
  EXPECT_EQ(object_at_point(map, {2.0, 1.5, 1.0}), 4);
  EXPECT_EQ(object_at_point(map, {2.15, 1.35, 0.5}), 2);
}

TEST(BuildMap, TaskInsideAnObstacleIsAnErrorAtTheTasksLine) {
  EXPECT_TRUE(map_rejects(
      with_line(22, "  - {name: reach, affordance: reachability, point: [2, 1.5, 1]}"), 22,
      {"key 'tasks[0].point'", "task 'reach'", "inside obstacle 'column' (map.objects[1])"}));
  EXPECT_TRUE(
      map_rejects(with_line(23, "  - {name: pass, affordance: passability, point: [1, 2, -0.05]}"),
                  23, {"key 'tasks[1].point'", "inside obstacle 'floor'"}));
}

TEST(BuildMap, TaskOutsideTheMapIsAnErrorAtTheTasksLine) {
  EXPECT_TRUE(
      map_rejects(with_line(23, "  - {name: pass, affordance: passability, point: [5, 1, 0.5]}"),
                  23, {"key 'tasks[1].point'", "task 'pass'", "outside the map"}));
}

TEST(BuildMap, ReelInsideAnObstacleIsAnError) {
  // Facing +y, the reel sits 0.2 m behind the UGV: at (1, 1.0, 0.45), inside the bin.
  EXPECT_TRUE(map_rejects(with_line(15, "  position: [1, 1.2, 0]"), 15,
                          {"key 'ugv'", "tether reel", "inside obstacle 'bin'"}));
  EXPECT_TRUE(map_rejects(with_line(15, "  position: [-1, 1.2, 0]"), 15,
                          {"key 'ugv'", "tether reel", "outside the map"}));
}

TEST(BuildMap, PlacesAPointCloudFileWithItsOffset) {
  const ScratchFolder folder("pcd");
  folder.write("rubble.pcd",
               "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
               "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
               "0.05 0.05 0.05\n1.05 0.25 0.35\n");
  const std::string path = folder.write(
      "site.yaml",
      with_line(13, "    - {name: rubble, file: {path: rubble.pcd, offset: [1, 1, 1]}}"));
  const VoxelMap map = build_map(load_scenario(path));
  EXPECT_EQ(object_at_point(map, {1.05, 1.05, 1.05}), 4);
  EXPECT_EQ(object_at_point(map, {2.05, 1.25, 1.35}), 4);
  EXPECT_EQ(object_at_point(map, {0.05, 0.05, 0.05}), kFreeSpace);
}

TEST(BuildMap, PlacesAnOctoMapFileWithItsOffset) {
  const ScratchFolder folder("octomap");
  octomap::OcTree tree(0.2);
  tree.updateNode(octomap::point3d(0.1f, 0.1f, 0.1f), true);
  ASSERT_TRUE(tree.writeBinary(folder.file("scan.bt")));
  const std::string path = folder.write(
      "site.yaml", with_line(13, "    - {name: scan, file: {path: scan.bt, offset: [2, 2, 1]}}"));
  const VoxelMap map = build_map(load_scenario(path));
  // The 0.2 m leaf [0, 0.2]^3, moved by the offset, fills 2 x 2 x 2 voxels of 0.1 m.
  std::size_t filled = 0;
  for (const ObjectId id : map.voxels()) {
    filled += id == 4 ? 1 : 0;
  }
  EXPECT_EQ(filled, 8U);
  EXPECT_EQ(object_at_point(map, {2.15, 2.15, 1.15}), 4);
}

TEST(BuildMap, BadMapFileErrorNamesTheScenarioLineAndTheFilesOwn) {
  const ScratchFolder folder("bad");
  folder.write("rubble.pcd",
               "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
               "WIDTH two\n");
  const std::string path =
      folder.write("site.yaml", with_line(13, "    - {name: rubble, file: {path: rubble.pcd}}"));
  const Scenario scenario = load_scenario(path);
  EXPECT_TRUE(
      raises_input_error([&] { build_map(scenario); }, path, 13,
                         {"key 'map.objects[3].file': " + folder.file("rubble.pcd") + ":"}));
}

TEST(BuildMap, MissingMapFileIsAnInputError) {
  const ScratchFolder folder("missing");
  const std::string path =
      folder.write("site.yaml", with_line(13, "    - {name: tree, file: {path: gone.ot}}"));
  const Scenario scenario = load_scenario(path);
  EXPECT_TRUE(raises_input_error([&] { build_map(scenario); }, path, 13,
                                 {"key 'map.objects[3].file'", "gone.ot"}));
}

}  // namespace
}  // namespace tava
