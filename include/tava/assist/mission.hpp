// The mission executive: perched on the UGV → take-off → plan to the best viewpoint of the
// current task → transit with the executor → hold with the camera on the task → on the next
// task, re-plan from where it is → return along the flown path, relaxing contacts in order →
// land on the platform. Faults on the way out (collision risk, lost telemetry, the tether at its
// limit) make it hold, then return and land; if the return fails too, it lands from where it is
// (the vehicle reels in along its tether). It sees the vehicle through TetheredVehicle and the
// planner through MissionPlanner, never the simulator or a scenario file.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tava/assist/executor.hpp"
#include "tava/tether/contact_planner.hpp"

namespace tava {

// A planned leg to a task's viewpoint.
struct MissionRoute {
  std::vector<PlannedWaypoint> waypoints;  // from plan_contacts: first = where it starts
  Vec3 viewpoint = Vec3::Zero();
  Vec3 task_point = Vec3::Zero();  // where the camera looks
  double risk = 0.0;
  double reward = 0.0;
  double utility = 0.0;
};

// The planner as the mission sees it.
class MissionPlanner {
 public:
  virtual ~MissionPlanner() = default;
  // The route to the best viewpoint of `task` from `from`, where the tether runs straight from
  // the reel. Throws InfeasibleError with the reason when there is no safe one.
  virtual MissionRoute plan_to(const std::string& task, const Vec3& from) = 0;
};

struct MissionConfig {
  ExecutorConfig executor;          // path following, timeouts, bad-input limit
  Vec3 hover_point = Vec3::Zero();  // where take-off leaves the UAV (above the reel)
  double view_hold_seconds = 15.0;  // camera on the task at each viewpoint before the next task
  double fault_hold_seconds = 3.0;  // hold after a fault, before returning
  // The tether-limit fault, outbound only: the measured arc length within this of the reel's
  // length, metres.
  double tether_limit_margin = 0.05;
  double max_tether_length = 10.0;  // the reel's length, metres
  // The collision-risk fault: the estimated clearance (distance from the UAV's surface to the
  // nearest obstacle) below this for collision_risk_seconds. Needs `clearance_at`.
  double collision_risk_clearance = -0.2;
  double collision_risk_seconds = 1.0;
  // The clearance at a point, metres (e.g. from the distance field); empty: no such fault.
  std::function<double(const Vec3&)> clearance_at;
};

enum class MissionOutcome {
  kCompleted,        // every task served, returned and landed
  kPartial,          // landed on the platform, but some task could not be planned or flown
  kReturnedOnFault,  // a fault ended the mission early; returned and landed on the platform
  kLandedInPlace,    // the return failed too; landed (reeled in) from where it was
  kNotFlying,        // take-off failed
};
const char* to_string(MissionOutcome outcome);

// One leg flown (or attempted): to a viewpoint, or back.
struct MissionLegReport {
  std::string kind;      // "transit", "retrace" (back to a contact-free point) or "return"
  std::string task;      // for transit legs
  bool planned = false;  // false: the planner found no safe route (reason says why)
  MissionRoute route;    // the route flown (retrace/return: the flown path reversed)
  ExecutionResult execution;
  std::string reason;
};

struct MissionLogEntry {
  double time = 0.0;  // vehicle time, seconds
  std::string what;
};

struct MissionReport {
  MissionOutcome outcome = MissionOutcome::kCompleted;
  std::string reason;  // the first fault or failure, when not completed
  std::vector<MissionLegReport> legs;
  std::vector<std::string> tasks_served;  // reached the viewpoint and held on the task
  std::vector<MissionLogEntry> log;
  bool landed = false;  // the vehicle ended perched
};

// What the vehicle cannot tell the executive but ground truth (the simulator's, or an external
// tracker's) can: the airframe touched an obstacle, or the tether wrapped an object that
// forbids tether contact. Either makes the mission unsafe, whatever the executive made of it.
struct MissionSafety {
  std::vector<std::string> collisions;          // the object of each collision, in order
  std::vector<std::string> forbidden_contacts;  // the object of each forbidden wrap, in order
  bool unsafe() const { return !collisions.empty() || !forbidden_contacts.empty(); }
  // Empty when safe; else how many of each and on what, e.g. "5 collisions (filing-cabinet),
  // 2 tether contacts on objects that forbid them (exercise-ball)".
  std::string reason() const;
};

// The outcome a mission is reported with: "unsafe" when `safety` says so, else the executive's.
const char* reported_outcome(MissionOutcome outcome, const MissionSafety& safety);

// The observer's leg index outside any leg: take-off, holds after a fault, landing.
inline constexpr std::size_t kNoLeg = static_cast<std::size_t>(-1);

// Called after every control tick, with the index in the report's legs of the leg being flown
// (kNoLeg outside one).
using MissionObserver =
    std::function<void(std::size_t leg, const Telemetry&, const FollowerStatus&)>;

class MissionExecutive {
 public:
  MissionExecutive(TetheredVehicle& vehicle, MissionPlanner& planner, const MissionConfig& config);

  // Flies the tasks in order from the platform and lands again.
  MissionReport run(const std::vector<std::string>& tasks, const MissionObserver& observer = {});

 private:
  TetheredVehicle& vehicle_;
  MissionPlanner& planner_;
  MissionConfig config_;
};

}  // namespace tava
