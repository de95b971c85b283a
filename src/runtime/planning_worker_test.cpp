#include "tava/runtime/planning_worker.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include "runtime/runtime_test_support.hpp"
#include "tava/core/error.hpp"

namespace tava {
namespace {

// A planner that takes `seconds` of wall time unless stopped first; "fail" throws an error
// that is not InfeasibleError, "none" has no route.
class SlowPlanner final : public MissionPlanner {
 public:
  explicit SlowPlanner(double seconds) : seconds_(seconds) {}
  MissionRoute plan_to(const std::string& task, const Vec3& from,
                       const std::atomic<bool>& stop) override {
    ++started;
    if (test_support::wait_unless_stopped(seconds_, stop)) {
      ++stopped;
      throw InfeasibleError("stopped");
    }
    if (task == "fail") throw std::runtime_error("the map is gone");
    if (task == "none") throw InfeasibleError("no safe route");
    MissionRoute route;
    route.viewpoint = from + Vec3::UnitX();
    return route;
  }
  std::atomic<int> started{0};
  std::atomic<int> stopped{0};

 private:
  double seconds_;
};

PlanRequest request(std::uint64_t id, const std::string& task) {
  return PlanRequest{id, task, Vec3::Zero(), 0.0, ViewChoice{}};
}

TEST(PlanningWorker, PlansOnItsOwnThreadOneAtATime) {
  SlowPlanner planner(0.05);
  PlanningWorker worker(planner);
  EXPECT_FALSE(worker.busy());
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(worker.submit(request(1, "north")));
  const std::chrono::duration<double> returned = std::chrono::steady_clock::now() - start;
  EXPECT_LT(returned.count(), 0.02);  // submit does not wait for the plan
  EXPECT_TRUE(worker.busy());
  EXPECT_FALSE(worker.submit(request(2, "east")));  // one at a time
  EXPECT_FALSE(worker.take_answer().has_value());
  worker.wait();
  const std::optional<PlanAnswer> answer = worker.take_answer();
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(answer->id, 1U);
  ASSERT_TRUE(answer->route.has_value());
  EXPECT_TRUE(answer->route->viewpoint.isApprox(Vec3::UnitX()));
  EXPECT_FALSE(worker.take_answer().has_value());  // taken once
  EXPECT_EQ(planner.started, 1);
}

TEST(PlanningWorker, NoRouteAndPlannerFailuresAreAnswersWithTheReason) {
  SlowPlanner planner(0.0);
  PlanningWorker worker(planner);
  ASSERT_TRUE(worker.submit(request(1, "none")));
  worker.wait();
  std::optional<PlanAnswer> answer = worker.take_answer();
  ASSERT_TRUE(answer.has_value());
  EXPECT_FALSE(answer->route.has_value());
  EXPECT_EQ(answer->reason, "no safe route");
  ASSERT_TRUE(worker.submit(request(2, "fail")));
  worker.wait();
  answer = worker.take_answer();
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(answer->id, 2U);
  EXPECT_NE(answer->reason.find("the map is gone"), std::string::npos) << answer->reason;
}

TEST(PlanningWorker, ACancelledPlanStopsSoonAndLeavesNoAnswer) {
  SlowPlanner planner(30.0);
  PlanningWorker worker(planner);
  ASSERT_TRUE(worker.submit(request(1, "north")));
  while (planner.started == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const auto start = std::chrono::steady_clock::now();
  worker.cancel();
  worker.wait();
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  EXPECT_LT(took.count(), 1.0);
  EXPECT_EQ(planner.stopped, 1);
  EXPECT_FALSE(worker.take_answer().has_value());
  ASSERT_TRUE(worker.submit(request(2, "north")));  // and it plans again
  EXPECT_TRUE(worker.busy());
}  // the destructor stops the second plan too

}  // namespace
}  // namespace tava
