// The scenarios shipped in scenarios/: each loads and builds, and each models what its header
// says it models.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <string>
#include <vector>

#include "tava/scenario/scenario.hpp"
#include "tava/sim/hover_disturbance.hpp"
#include "tava/sim/tethered_uav_sim.hpp"

namespace tava {
namespace {

std::string scenario_path(const std::string& name) {
  return std::string(TAVA_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

bool is_free(const VoxelMap& map, const Vec3& point) {
  const std::optional<Index3> voxel = map.geometry().voxel_containing(point);
  return voxel && !map.occupied(*voxel);
}

// Whether the straight segment a-b stays in free space (sampled finely).
bool segment_is_free(const VoxelMap& map, const Vec3& a, const Vec3& b) {
  const int samples = static_cast<int>((b - a).norm() / (0.1 * map.geometry().resolution)) + 2;
  for (int sample = 0; sample <= samples; ++sample) {
    if (!is_free(map, a + (b - a) * (static_cast<double>(sample) / samples))) {
      return false;
    }
  }
  return true;
}

TEST(ShippedScenarios, TheDefaultToleranceLeavesTheHoverRoomBesideTheDefaultAirframe) {
  const UavSpec defaults;
  EXPECT_GE(defaults.radius - defaults.body_radius, wander_excursion_95(SimConfig{}.hover_wander));
}

TEST(ShippedScenarios, EveryFileLoadsAndBuildsSanely) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(TAVA_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 4U);
  for (const std::filesystem::path& file : files) {
    SCOPED_TRACE(file.string());
    const Scenario scenario = load_scenario(file.string());
    EXPECT_EQ(scenario.name, file.stem().string());
    const VoxelMap map = build_map(scenario);  // also checks the reel and every task point
    EXPECT_LE(map.geometry().voxel_count(), std::size_t{2'000'000});
    const double occupied = static_cast<double>(map.occupied_count()) /
                            static_cast<double>(map.geometry().voxel_count());
    EXPECT_GT(occupied, 0.005);
    EXPECT_LT(occupied, 0.5);
    EXPECT_TRUE(is_free(map, scenario.ugv.reel_position()));
    // The flight tolerance leaves the simulated hover's excursion beside the airframe (the
    // warning `tava assist` and `tava fly` give otherwise).
    EXPECT_GE(scenario.uav.radius - scenario.uav.body_radius,
              wander_excursion_95(SimConfig{}.hover_wander));
    EXPECT_FALSE(scenario.tasks.empty());
    for (const TaskSpec& task : scenario.tasks) {
      EXPECT_TRUE(is_free(map, task.point)) << task.name;
    }
    // Room above the reel to take off.
    EXPECT_TRUE(segment_is_free(map, scenario.ugv.reel_position(),
                                scenario.ugv.reel_position() + Vec3(0, 0, 1.0)));
  }
}

// Ground-level reachability for the UGV: a 4-connected flood fill over floor cells whose column
// is free from the floor up to `clearance`.
class GroundFill {
 public:
  GroundFill(const VoxelMap& map, double clearance) : map_(map) {
    const GridGeometry& grid = map.geometry();
    blocked_.assign(
        static_cast<std::size_t>(grid.dims.x()) * static_cast<std::size_t>(grid.dims.y()), false);
    const int first_layer = grid.voxel_containing({grid.origin.x(), grid.origin.y(), 0.0})->z();
    const int last_layer =
        grid.voxel_containing({grid.origin.x(), grid.origin.y(), clearance})->z();
    for (int i = 0; i < grid.dims.x(); ++i) {
      for (int j = 0; j < grid.dims.y(); ++j) {
        for (int k = first_layer; k <= last_layer; ++k) {
          if (map.occupied(Index3(i, j, k))) {
            blocked_[cell(i, j)] = true;
          }
        }
      }
    }
  }

  void block(const Vec3& lo, const Vec3& hi) {
    const Index3 first = *map_.geometry().voxel_containing(lo);
    const Index3 last = *map_.geometry().voxel_containing(hi);
    for (int i = first.x(); i <= last.x(); ++i) {
      for (int j = first.y(); j <= last.y(); ++j) {
        blocked_[cell(i, j)] = true;
      }
    }
  }

  bool connected(const Vec3& from, const Vec3& to) const {
    const GridGeometry& grid = map_.geometry();
    const Index3 start = *grid.voxel_containing(from);
    const Index3 goal = *grid.voxel_containing(to);
    std::vector<bool> seen(blocked_.size(), false);
    std::deque<std::pair<int, int>> queue = {{start.x(), start.y()}};
    seen[cell(start.x(), start.y())] = true;
    while (!queue.empty()) {
      const auto [i, j] = queue.front();
      queue.pop_front();
      if (i == goal.x() && j == goal.y()) {
        return true;
      }
      const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& step : steps) {
        const int ni = i + step[0];
        const int nj = j + step[1];
        if (ni < 0 || nj < 0 || ni >= grid.dims.x() || nj >= grid.dims.y()) {
          continue;
        }
        const std::size_t next = cell(ni, nj);
        // The goal itself may be occupied (an object on the floor): reaching it is enough.
        const bool enterable = !blocked_[next] || (ni == goal.x() && nj == goal.y());
        if (!seen[next] && enterable) {
          seen[next] = true;
          queue.emplace_back(ni, nj);
        }
      }
    }
    return false;
  }

 private:
  std::size_t cell(int i, int j) const {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(map_.geometry().dims.y()) +
           static_cast<std::size_t>(j);
  }

  const VoxelMap& map_;
  std::vector<bool> blocked_;
};

TEST(ShippedScenarios, IndoorMockupSensorIsReachableOnlyThroughTheGap) {
  const Scenario scenario = load_scenario(scenario_path("indoor-mockup"));
  const VoxelMap map = build_map(scenario);
  const TaskSpec& gap = *scenario.find_task("pass-gap");
  const TaskSpec& grasp = *scenario.find_task("grasp-sensor");
  const Vec3 sensor(grasp.point.x(), grasp.point.y(), 0.05);
  EXPECT_NE(map.object_at(*map.geometry().voxel_containing(sensor)), kFreeSpace);

  // The gap is 0.5 to 0.6 m of free space across, between the two tether-safe columns.
  int free_across = 0;
  for (double y = 2.0; y <= 4.0; y += 0.1) {
    free_across += is_free(map, {gap.point.x(), y + 0.05, 0.5}) ? 1 : 0;
  }
  EXPECT_GE(free_across, 5);
  EXPECT_LE(free_across, 6);
  for (const Vec3& beside : {Vec3(gap.point.x(), 2.5, 1.0), Vec3(gap.point.x(), 3.5, 1.0)}) {
    const ObjectId column = map.object_at(*map.geometry().voxel_containing(beside));
    ASSERT_NE(column, kFreeSpace);
    EXPECT_TRUE(map.object(column).tether_contact_allowed) << map.object(column).name;
  }

  GroundFill ground(map, 0.5);
  const Vec3 ugv = scenario.ugv.start.position;
  EXPECT_TRUE(ground.connected(ugv, sensor));
  ground.block({gap.point.x() - 0.2, 2.0, 0.0}, {gap.point.x() + 0.15, 4.0, 0.0});
  EXPECT_FALSE(ground.connected(ugv, sensor)) << "clutter leaves another way to the sensor";

  // Nothing behind or above the team: a straight climb to a viewpoint behind and above it.
  const Vec3 reel = scenario.ugv.reel_position();
  EXPECT_TRUE(segment_is_free(map, reel, reel + Vec3(-1.5, 0.0, 1.5)));
  // Around the blue column's far (left) side, above the low clutter, to a side view.
  EXPECT_TRUE(segment_is_free(map, reel + Vec3(0, 0, 0.8), {3.6, 4.7, 1.2}));
  EXPECT_TRUE(segment_is_free(map, {3.6, 4.7, 1.2}, {5.0, 4.5, 1.2}));
  EXPECT_TRUE(segment_is_free(map, {5.0, 4.5, 1.2}, {5.0, 4.2, 1.0}));
}

TEST(ShippedScenarios, DisasterCityCarsAreOpenWhereThePaperSaysAndUntouchable) {
  const Scenario scenario = load_scenario(scenario_path("disaster-city-prop133"));
  const VoxelMap map = build_map(scenario);
  for (const MapObject& object : map.objects()) {
    EXPECT_FALSE(object.tether_contact_allowed) << object.name;
  }
  const TaskSpec& insert = *scenario.find_task("insert-car-2");
  EXPECT_EQ(insert.affordance, "manipulability");
  // The sunroof: free straight through the roof panel into the car, while the roof beside it
  // is solid.
  EXPECT_TRUE(segment_is_free(map, insert.point + Vec3(0, 1.0, 0), insert.point));
  EXPECT_FALSE(is_free(map, insert.point + Vec3(-0.75, 0.2, 0)));
  // The upper side window is open: looking down into the car from above.
  EXPECT_TRUE(segment_is_free(map, {19.0, 3.6, 2.5}, {19.0, 3.6, 1.0}));
  // Car 1's window band is open towards the task point, and the 3rd floor rests on its roof.
  const TaskSpec& inspect = *scenario.find_task("inspect-car-1");
  EXPECT_TRUE(segment_is_free(map, inspect.point, inspect.point + Vec3(0, 1.0, 0)));
  EXPECT_FALSE(is_free(map, inspect.point + Vec3(0, 1.0, 0.5)));
  EXPECT_FALSE(is_free(map, inspect.point + Vec3(0, 1.0, -0.5)));
}

TEST(ShippedScenarios, IrosColumnHidesTheTaskFromTheReel) {
  const Scenario scenario = load_scenario(scenario_path("iros-column"));
  const VoxelMap map = build_map(scenario);
  const Vec3 reel = scenario.ugv.reel_position();
  const TaskSpec& behind = *scenario.find_task("behind-column");
  EXPECT_FALSE(segment_is_free(map, reel, behind.point));
  // The shaft is 6 x 6 voxels of 0.055 m, from the floor to the top of the volume.
  const ObjectId shaft = map.object_at(*map.geometry().voxel_containing({1.65, 1.65, 1.0}));
  ASSERT_NE(shaft, kFreeSpace);
  EXPECT_TRUE(map.object(shaft).tether_contact_allowed);
  std::size_t shaft_voxels = 0;
  for (const ObjectId id : map.voxels()) {
    shaft_voxels += id == shaft ? 1 : 0;
  }
  EXPECT_EQ(shaft_voxels, static_cast<std::size_t>(6 * 6 * (map.geometry().dims.z() - 1)));
}

TEST(ShippedScenarios, StaircaseDropPointIsBetweenTheRailingsAboveThePool) {
  const Scenario scenario = load_scenario(scenario_path("staircase"));
  const VoxelMap map = build_map(scenario);
  EXPECT_DOUBLE_EQ(scenario.map.resolution, 0.4);
  const Vec3 drop = scenario.find_task("drop-sensor")->point;
  EXPECT_TRUE(segment_is_free(map, drop, {drop.x(), drop.y(), 0.1}));  // falls into the pool
  EXPECT_FALSE(is_free(map, {4.85, drop.y() - 0.8, drop.z()}));        // railing on one side
  EXPECT_FALSE(is_free(map, {4.85, drop.y() + 0.8, drop.z()}));        // and on the other
  EXPECT_TRUE(segment_is_free(map, scenario.ugv.reel_position(), drop));
}

}  // namespace
}  // namespace tava
