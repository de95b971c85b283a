// A room, routes through fixed points and a simulated flight, for the tests of the mission and of
// the loops that run it.
#pragma once

#include <atomic>
#include <map>
#include <string>
#include <vector>

#include "tava/assist/mission.hpp"
#include "tava/core/error.hpp"
#include "tava/map/primitives.hpp"
#include "tava/sim/tethered_uav_sim.hpp"

namespace tava::test_support {

inline const Vec3 kReel(0.0, 0.0, 0.2);

// A 10 × 8 × 4 m room at 0.1 m with a 0.4 m column at (2, 1.2) that allows tether contact.
inline const VoxelMap& room() {
  static const VoxelMap map = [] {
    VoxelMap built(GridGeometry{Vec3(-3.0, -3.0, 0.0), 0.1, Index3(100, 80, 40)});
    const ObjectId column = built.add_object({"column", {0, 0, 255}, true});
    rasterize(BoxPrimitive{{2.0, 1.2, 2.0}, {0.4, 0.4, 4.0}, 0.0}, column, built);
    return built;
  }();
  return map;
}

// Routes through fixed points per task (a stand-in for the risk-aware planner), with their
// contacts planned by the tether module from the given start.
class FixedRoutes final : public MissionPlanner {
 public:
  explicit FixedRoutes(std::map<std::string, std::vector<Vec3>> routes)
      : routes_(std::move(routes)) {}
  MissionRoute plan_to(const std::string& task, const Vec3& from,
                       const std::atomic<bool>& /*stop*/) override {
    starts.push_back(from);
    const auto found = routes_.find(task);
    if (found == routes_.end()) throw InfeasibleError("no route to " + task);
    std::vector<Vec3> points{from};
    points.insert(points.end(), found->second.begin(), found->second.end());
    MissionRoute route;
    route.waypoints = plan_contacts(room(), kReel, points).waypoints;
    route.viewpoint = points.back();
    route.task_point = points.back() + Vec3(1.0, 0.0, -0.5);
    return route;
  }
  std::vector<Vec3> starts;

 private:
  std::map<std::string, std::vector<Vec3>> routes_;
};

struct Flight {
  SimConfig sim_config;
  TetheredUavSim sim;
  MissionConfig config;
  explicit Flight(double max_tether_length = 10.0)
      : sim_config(make_sim_config()),
        sim(room(), kReel, 0.3, max_tether_length, RateLimits{}, sim_config) {
    config.hover_point = kReel + Vec3(0.0, 0.0, sim_config.take_off_height);
    config.max_tether_length = max_tether_length;
    config.view_hold_seconds = 3.0;
    config.executor.follower.localization = LocalizationModel::kCatenary;
  }
  static SimConfig make_sim_config() {
    SimConfig config;
    config.seed = 3;
    config.hover_wander = 0.05;
    return config;
  }
};

}  // namespace tava::test_support
