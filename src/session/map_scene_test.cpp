#include "tava/session/map_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tava {
namespace {

using nlohmann::json;

// A 5 x 5 x 5 grid at 0.1 m; object 1 ("scan", from a file) fills the 3 x 3 x 3 block in its
// middle, object 2 ("crate") is a box primitive, object 3 a cylinder.
struct SceneWorld {
  MapSpec spec;
  VoxelMap map;
};

SceneWorld scene_world() {
  SceneWorld world;
  world.spec.min_corner = Vec3::Zero();
  world.spec.max_corner = Vec3::Constant(0.5);
  world.spec.resolution = 0.1;
  ObjectSpec scan;
  scan.object.name = "scan";
  scan.object.colour = {255, 0, 0};
  scan.file = MapFileSource{};
  ObjectSpec crate;
  crate.object.name = "crate";
  crate.primitive = BoxPrimitive{Vec3(0.2, 0.2, 0.1), Vec3(0.2, 0.1, 0.2), std::numbers::pi / 2};
  ObjectSpec drum;
  drum.object.name = "drum";
  drum.primitive = CylinderPrimitive{Vec3(0.4, 0.4, 0.0), 0.05, 0.3};
  world.spec.objects = {scan, crate, drum};

  GridGeometry grid;
  grid.resolution = 0.1;
  grid.dims = Index3(5, 5, 5);
  world.map = VoxelMap(grid);
  for (const ObjectSpec& object : world.spec.objects) world.map.add_object(object.object);
  for (int k = 1; k <= 3; ++k) {
    for (int j = 1; j <= 3; ++j) {
      for (int i = 1; i <= 3; ++i) world.map.set(Index3(i, j, k), 1);
    }
  }
  return world;
}

TEST(MapScene, FileObjectsShowTheirSurfaceVoxelsAndPrimitivesThemselves) {
  const SceneWorld world = scene_world();
  const json scene = map_scene(world.spec, world.map);
  ASSERT_EQ(scene["entities"].size(), 3U);
  EXPECT_TRUE(scene["deletions"].empty());

  const json& scan = scene["entities"][0];
  EXPECT_EQ(scan["id"], "map/scan");
  EXPECT_EQ(scan["frame_id"], "world");
  ASSERT_EQ(scan["cubes"].size(), 26U);  // the block less its hidden centre
  for (const json& cube : scan["cubes"]) {
    const json& p = cube["pose"]["position"];
    EXPECT_FALSE(std::abs(p["x"].get<double>() - 0.25) < 1e-9 &&
                 std::abs(p["y"].get<double>() - 0.25) < 1e-9 &&
                 std::abs(p["z"].get<double>() - 0.25) < 1e-9)
        << "the centre voxel is inside";
    EXPECT_DOUBLE_EQ(cube["size"]["x"].get<double>(), 0.1);
    EXPECT_DOUBLE_EQ(cube["color"]["r"].get<double>(), 1.0);
  }

  const json& crate = scene["entities"][1]["cubes"];
  ASSERT_EQ(crate.size(), 1U);
  EXPECT_DOUBLE_EQ(crate[0]["size"]["x"].get<double>(), 0.2);
  // A yaw of 90 degrees about +z: the quaternion (0, 0, sin 45°, cos 45°).
  EXPECT_NEAR(crate[0]["pose"]["orientation"]["z"].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(crate[0]["pose"]["orientation"]["w"].get<double>(), std::sqrt(0.5), 1e-12);

  const json& drum = scene["entities"][2]["cylinders"];
  ASSERT_EQ(drum.size(), 1U);
  EXPECT_DOUBLE_EQ(drum[0]["pose"]["position"]["z"].get<double>(), 0.15);  // half way up
  EXPECT_DOUBLE_EQ(drum[0]["size"]["x"].get<double>(), 0.1);               // the diameter
  EXPECT_DOUBLE_EQ(drum[0]["size"]["z"].get<double>(), 0.3);
}

TEST(MapScene, AFileObjectShowsAtMostItsCapOfVoxels) {
  const SceneWorld world = scene_world();
  const json scene = map_scene(world.spec, world.map, 10);
  EXPECT_EQ(scene["entities"][0]["cubes"].size(), 10U);
}

}  // namespace
}  // namespace tava
