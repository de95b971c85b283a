// The mission executive: perched on the UGV → take-off → plan to the best viewpoint of the
// current task → transit with the executor → hold with the camera on the task → on the next
// task, re-plan from where it is → return along the flown path, relaxing contacts in order →
// land on the platform. Faults on the way out (collision risk, lost telemetry, the tether at its
// limit) make it hold, then return and land; if the return fails too, it lands from where it is
// (the vehicle reels in along its tether). It is a state machine stepped once per control tick
// (`step`): it never waits, and asks for plans (`plan_request`) that its caller answers when
// they are done (`plan_done`), on another thread or at once; the vehicle holds on zero rates
// meanwhile. It never sees the vehicle, the simulator or a scenario file.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tava/assist/executor.hpp"
#include "tava/tether/contact_planner.hpp"

namespace tava {

// A planned leg to a task's viewpoint.
// A viewpoint the planner weighed, as the operator sees it.
struct RouteCandidate {
  Vec3 position = Vec3::Zero();
  double reward = 0.0;
  double risk = 0.0;  // of its minimum-risk path
  double utility = 0.0;
  double path_length = 0.0;  // m
};

struct MissionRoute {
  std::vector<PlannedWaypoint> waypoints;  // from plan_contacts: first = where it starts
  Vec3 viewpoint = Vec3::Zero();
  Vec3 task_point = Vec3::Zero();  // where the camera looks
  double risk = 0.0;
  double reward = 0.0;
  double utility = 0.0;
  // The plan's ranking, best first (the route's viewpoint, then its runners-up), and the
  // candidates' reward-risk Pareto front by increasing risk when it was asked for; empty from a
  // planner that ranks nothing.
  std::vector<RouteCandidate> ranked;
  std::vector<RouteCandidate> pareto_front;
};

// Which of a task's viewpoints a plan goes to: the best by the selection rule, a runner-up of
// the best, or one the operator gives.
struct ViewChoice {
  enum class Kind { kBest, kRunnerUp, kManual };
  Kind kind = Kind::kBest;
  std::size_t runner_up = 0;      // kRunnerUp: 1 is the first runner-up
  Vec3 viewpoint = Vec3::Zero();  // kManual: world frame, metres
};

// The planner as the mission sees it.
class MissionPlanner {
 public:
  virtual ~MissionPlanner() = default;
  // The route to the best viewpoint of `task` from `from`, where the tether runs straight from
  // the reel. Throws InfeasibleError with the reason when there is no safe one. `stop` may be
  // set from another thread to ask it to return soon; what it returns or throws then is
  // dropped.
  virtual MissionRoute plan_to(const std::string& task, const Vec3& from,
                               const std::atomic<bool>& stop) = 0;
  // The same to the viewpoint `choice` names. This default plans to the best one and refuses
  // the other choices (InfeasibleError): a planner that ranks candidates overrides it.
  virtual MissionRoute plan_view(const std::string& task, const ViewChoice& choice,
                                 const Vec3& from, const std::atomic<bool>& stop);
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
  // Why the operator's `assist` cannot serve a task (not the scenario's), empty when it can;
  // empty function: any name is taken (and the planner refuses what it does not know).
  std::function<std::string(const std::string&)> task_problem;
  // Why a manual viewpoint cannot be flown to (outside the map, within the UAV's radius of an
  // obstacle), empty when it can; empty function: none is refused here.
  std::function<std::string(const Vec3&)> viewpoint_problem;
  // The runners-up each plan ranks (SelectionConfig::alternatives): the most `choose_viewpoint`
  // may name.
  std::size_t runners_up = 4;
  // A plan not answered within this is given up (the task is skipped, as one without a safe
  // route; a late answer is ignored), seconds of the loop's clock. About 3x the slowest plan
  // of the shipped missions (2.13 s: indoor, the paper's grasp-sensor view, with contacts).
  double plan_deadline = 6.5;
};

// A plan the mission waits for: the route to the best viewpoint of `task` from `from`, where
// the tether runs straight from the reel.
struct PlanRequest {
  std::uint64_t id = 0;  // the answer carries it back
  std::string task;
  Vec3 from = Vec3::Zero();
  double requested_at = 0.0;  // the loop's clock, seconds
  ViewChoice choice;          // the best viewpoint unless the operator chose another
};

// The answer to a PlanRequest: a route, or why there is none.
struct PlanAnswer {
  std::uint64_t id = 0;
  std::optional<MissionRoute> route;
  std::string reason;  // when there is no route
};

// A stop flag that is never set: plan to the end.
inline const std::atomic<bool> kPlanToTheEnd{false};

// Answers `request` with `planner` (its InfeasibleError becomes the reason).
PlanAnswer answer(MissionPlanner& planner, const PlanRequest& request,
                  const std::atomic<bool>& stop = kPlanToTheEnd);

enum class MissionOutcome {
  kCompleted,          // every task served, returned and landed
  kPartial,            // landed on the platform, but some task could not be planned or flown
  kReturnedOnFault,    // a fault ended the mission early; returned and landed on the platform
  kLandedInPlace,      // the return failed too, or the operator landed it; landed (reeled in)
                       // from where it was
  kNotFlying,          // take-off failed
  kReturnedOnCommand,  // the operator called it back; returned and landed on the platform
  kMotorsStopped,      // the operator stopped the motors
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

// What the operator may ask of a mission under way. Each is answered at once, accepted or
// refused with the reason; a refused one changes nothing.
enum class OperatorCommandKind {
  kHold,                // hold where it is on zero rates (a leg or a plan is interrupted)
  kGo,                  // after a hold: go on with what was interrupted
  kReturn,              // give the tasks up, return along the flown path and land
  kLand,                // land from where it is (only with no contact on the tether)
  kEmergencyStop,       // a latched hold: zero rates until kClearEmergencyStop
  kClearEmergencyStop,  // the latch off: it then holds until go, return or land
  kMotorStop,           // motors off, the UAV falls: only with `confirmed`
  kAssist,              // serve `task` now (the one under way is given up), then the rest
  kChooseViewpoint,     // fly the task under way to `view` (a runner-up or a manual point)
};
const char* to_string(OperatorCommandKind kind);

struct OperatorCommand {
  OperatorCommand() = default;
  // A command by its kind (motor stop with its confirmation): most take nothing more.
  OperatorCommand(OperatorCommandKind command, bool confirm = false)  // NOLINT(*explicit*)
      : kind(command), confirmed(confirm) {}

  OperatorCommandKind kind = OperatorCommandKind::kHold;
  bool confirmed = false;  // kMotorStop: the operator confirmed that the UAV will fall
  std::string task;        // kAssist: the scenario's task to serve
  ViewChoice view;         // kChooseViewpoint: which viewpoint (not kBest)
};

struct CommandAnswer {
  bool accepted = false;
  std::string reason;  // why it was refused, or what it does
};

// An operator command due at a time of the loop's clock (a command script's line).
struct TimedCommand {
  double at = 0.0;  // seconds
  OperatorCommand command;
};

// One control tick's answer.
struct MissionTick {
  VehicleCommand command;  // to send this tick: zero unless a path is followed on good inputs
  FlightRequest request = FlightRequest::kNone;
  std::size_t leg = kNoLeg;  // the leg being flown, as an index in the report's legs
  FollowerStatus status;     // the follower's, while a leg is flown
};

class MissionExecutive {
 public:
  // Flies `tasks` in order from the platform and lands again. `limits` are the vehicle's,
  // `control_period` the seconds between steps.
  MissionExecutive(const RateLimits& limits, double control_period, const MissionConfig& config,
                   std::vector<std::string> tasks);
  MissionExecutive(const MissionExecutive&) = delete;  // its executor's fault check points here
  MissionExecutive& operator=(const MissionExecutive&) = delete;

  // One control tick at `now` with the newest telemetry sample, if any. Never waits.
  MissionTick step(double now, const std::optional<Telemetry>& telemetry);
  // The plan it waits for; the vehicle holds until plan_done answers it.
  const std::optional<PlanRequest>& plan_request() const { return plan_request_; }
  // An answer to plan_request(); one to any other request (e.g. past its deadline) is ignored.
  void plan_done(PlanAnswer answer);
  // An operator command at `now`, between two ticks (the next step acts on it).
  CommandAnswer command(const OperatorCommand& command, double now);

  // Ended, and nothing left to tell the vehicle (a motor stop goes out with the next step).
  bool finished() const {
    return phase_ == Phase::kDone && pending_request_ == FlightRequest::kNone;
  }
  const MissionReport& report() const { return report_; }

 private:
  enum class Phase {
    kStart,
    kTakingOff,
    kPlanning,
    kTransit,
    kRetrace,
    kReturn,
    kFaultHold,
    kOperatorHold,   // held on the operator's command; `interrupted_` says what go resumes
    kEmergencyStop,  // latched: zero rates until cleared
    kLanding,
    kDone
  };
  // In flight and not on its own way up or down: where hold, return, land and e-stop apply.
  bool airborne() const;
  // Stops the leg or plan under way and keeps what go resumes.
  void interrupt();
  // Plans task_ (with choice_) from where the UAV is, first relaxing the tether's contacts
  // along the flown path when it has any.
  void plan_from_here();
  void resume();

  void on_done(const ExecutionResult& result);
  void next_task();
  void request_plan();
  void start_transit(MissionRoute route);
  // Reports the task as not planned, for `reason`, and goes on to the next.
  void skip_task(std::string reason);
  // Starts flying the flown path backwards down to waypoint `keep`; false when already there.
  bool start_fly_back(Phase kind, std::size_t keep);
  void append_flown(const std::vector<PlannedWaypoint>& route, std::size_t reached);
  void finish_leg(const ExecutionResult& result);
  void start_fault_hold();
  void start_landing();
  void finish(const ExecutionResult& landing);
  // The fault check of outbound legs (the executor calls it every tick).
  std::string fault_of(const Telemetry& telemetry, const FollowerStatus& status);
  void log(double time, std::string what);

  MissionConfig config_;
  std::vector<std::string> tasks_;
  Executor executor_;
  Phase phase_ = Phase::kStart;
  MissionReport report_;
  double now_ = 0.0;             // the clock of the last step
  std::size_t next_task_ = 0;    // in tasks_
  std::string task_;             // being served
  ViewChoice choice_;            // for task_'s next plan
  Vec3 look_at_ = Vec3::Zero();  // where the camera looks on the way
  std::optional<PlanRequest> plan_request_;
  std::uint64_t plan_ids_ = 0;
  std::optional<MissionLegReport> leg_;  // the leg being flown
  std::vector<PlannedWaypoint> flown_;   // hover point to where the UAV is, as planned
  std::size_t keep_ = 0;                 // a retrace or return ends at flown_[keep_]
  bool all_served_ = true;
  Phase interrupted_ = Phase::kStart;                     // what the operator's hold stopped
  std::optional<MissionLegReport> resume_leg_;            // the rest of the leg it stopped
  FlightRequest pending_request_ = FlightRequest::kNone;  // made at the next step
  bool called_back_ = false;                              // the operator's return
  bool landed_on_command_ = false;                        // the operator's land
  std::size_t contacts_ = 0;  // on the tether's planned stack where the UAV last flew
  std::string fault_;
  bool on_fault_ = false;  // finishing after a fault
  bool return_failed_ = false;
  double close_since_ = 0.0;  // the collision-risk clock
  bool close_ = false;
};

}  // namespace tava
