// Plans to random manual viewpoints over the shipped scenarios, each checked two ways: against
// what `tava risk eval` computes for the plan's own path (the same contacts and the same risk),
// and against an independent checker that shares no code with the planner: exact distances to
// the voxel cubes, exact triangle-cube overlap, and a taut tether on the real map (no margin).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "plan/scenario_world_test_support.hpp"
#include "tava/core/error.hpp"
#include "tava/core/random.hpp"
#include "tava/map/distance_field.hpp"
#include "tava/map/inflation.hpp"
#include "tava/map/tether_margin.hpp"
#include "tava/map/visibility_field.hpp"
#include "tava/plan/task_planner.hpp"
#include "tava/risk/risk_model.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava {
namespace {

using test_support::ScenarioWorld;

// ---- The independent checker: plain geometry on the voxel cubes. ----

struct Box {
  Vec3 low;
  Vec3 high;
};

double point_box_distance(const Vec3& point, const Box& box) {
  const Vec3 outside = (box.low - point).cwiseMax(point - box.high).cwiseMax(0.0);
  return outside.norm();
}

// The distance from segment a-b to a box: a convex function of the position along the
// segment, minimized by golden-section search.
double segment_box_distance(const Vec3& a, const Vec3& b, const Box& box) {
  const auto at = [&](double t) { return point_box_distance(a + t * (b - a), box); };
  constexpr double kGolden = 0.6180339887498949;
  double low = 0.0;
  double high = 1.0;
  double left = high - kGolden * (high - low);
  double right = low + kGolden * (high - low);
  double f_left = at(left);
  double f_right = at(right);
  for (int iteration = 0; iteration < 80; ++iteration) {
    if (f_left < f_right) {
      high = right;
      right = left;
      f_right = f_left;
      left = high - kGolden * (high - low);
      f_left = at(left);
    } else {
      low = left;
      left = right;
      f_left = f_right;
      right = low + kGolden * (high - low);
      f_right = at(right);
    }
  }
  return std::min({at(0.0), at(1.0), f_left, f_right});
}

// Whether triangle (a, b, c) and a box overlap: the separating axis test with the box's three
// axes, the triangle's normal and the nine edge cross products (Akenine-Moeller).
bool triangle_overlaps_box(const Vec3& a, const Vec3& b, const Vec3& c, const Box& box) {
  const Vec3 centre = 0.5 * (box.low + box.high);
  const Vec3 half = 0.5 * (box.high - box.low);
  const std::array<Vec3, 3> corner = {a - centre, b - centre, c - centre};
  const std::array<Vec3, 3> edge = {corner[1] - corner[0], corner[2] - corner[1],
                                    corner[0] - corner[2]};
  const auto separated = [&](const Vec3& axis) {
    if (axis.squaredNorm() < 1e-24) return false;
    double low = corner[0].dot(axis);
    double high = low;
    for (int n = 1; n < 3; ++n) {
      low = std::min(low, corner[static_cast<std::size_t>(n)].dot(axis));
      high = std::max(high, corner[static_cast<std::size_t>(n)].dot(axis));
    }
    const double radius = half.dot(axis.cwiseAbs());
    return low > radius || high < -radius;
  };
  for (int axis = 0; axis < 3; ++axis) {
    if (separated(Vec3::Unit(axis))) return false;
  }
  if (separated(edge[0].cross(edge[1]))) return false;
  for (const Vec3& e : edge) {
    for (int axis = 0; axis < 3; ++axis) {
      if (separated(Vec3(Vec3::Unit(axis)).cross(e))) return false;
    }
  }
  return true;
}

class Checker {
 public:
  explicit Checker(const VoxelMap& map) : map_(map), grid_(map.geometry()) {}

  // The cube of every occupied voxel within `reach` of segment a-b whose object passes
  // `wanted`, visited by `visit` until it returns true (then true).
  template <typename Wanted, typename Visit>
  bool any_cube_near(const Vec3& a, const Vec3& b, double reach, Wanted wanted, Visit visit) const {
    const Vec3 low = a.cwiseMin(b) - Vec3::Constant(reach);
    const Vec3 high = a.cwiseMax(b) + Vec3::Constant(reach);
    const double h = grid_.resolution;
    const auto first = [&](double value, int axis) {
      return std::max(0, static_cast<int>(std::floor((value - grid_.origin[axis]) / h)));
    };
    const auto last = [&](double value, int axis) {
      return std::min(grid_.dims[axis] - 1,
                      static_cast<int>(std::floor((value - grid_.origin[axis]) / h)));
    };
    for (int i = first(low.x(), 0); i <= last(high.x(), 0); ++i) {
      for (int j = first(low.y(), 1); j <= last(high.y(), 1); ++j) {
        for (int k = first(low.z(), 2); k <= last(high.z(), 2); ++k) {
          const ObjectId object = map_.object_at(Index3(i, j, k));
          if (object == kFreeSpace || !wanted(map_.object(object))) continue;
          const Vec3 cube_low = grid_.origin + Vec3(i, j, k) * h;
          if (visit(Box{cube_low, cube_low + Vec3::Constant(h)}, object)) return true;
        }
      }
    }
    return false;
  }

  // The least distance from segment a-b to the cubes of objects passing `wanted`, looked for
  // within `reach` (beyond it: `reach`). Long segments go in pieces of one voxel.
  template <typename Wanted>
  double clearance(const Vec3& a, const Vec3& b, double reach, Wanted wanted) const {
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / grid_.resolution)));
    double least = reach;
    for (int piece = 0; piece < pieces; ++piece) {
      const Vec3 from = a + (b - a) * (static_cast<double>(piece) / pieces);
      const Vec3 to = a + (b - a) * (static_cast<double>(piece + 1) / pieces);
      any_cube_near(from, to, least, wanted, [&](const Box& box, ObjectId) {
        least = std::min(least, segment_box_distance(from, to, box));
        return false;
      });
    }
    return least;
  }

  double clearance(const Vec3& a, const Vec3& b, double reach) const {
    return clearance(a, b, reach, [](const MapObject&) { return true; });
  }

  // Whether segment a-b enters an occupied cube by more than a micrometre (touching one, as a
  // reel standing on the floor does, is not entering it).
  bool penetrates(const Vec3& a, const Vec3& b) const {
    constexpr double kDepth = 1e-6;
    return any_cube_near(
        a, b, 0.0, [](const MapObject&) { return true; },
        [&](const Box& box, ObjectId) {
          const Box inner{box.low + Vec3::Constant(kDepth), box.high - Vec3::Constant(kDepth)};
          return segment_box_distance(a, b, inner) <= 1e-12;
        });
  }

  bool triangle_hits_obstacle(const Vec3& a, const Vec3& b, const Vec3& c) const {
    const Vec3 low = a.cwiseMin(b).cwiseMin(c);
    const Vec3 high = a.cwiseMax(b).cwiseMax(c);
    return any_cube_near(
        low, high, 0.0, [](const MapObject&) { return true; },
        [&](const Box& box, ObjectId) { return triangle_overlaps_box(a, b, c, box); });
  }

 private:
  const VoxelMap& map_;
  const GridGeometry& grid_;
};

// The tether's points at a waypoint: the reel, each contact, the UAV.
std::vector<Vec3> tether_points(const PlannedWaypoint& waypoint) {
  std::vector<Vec3> points;
  for (const ContactPoint& contact : waypoint.stack) points.push_back(contact.point);
  points.push_back(waypoint.position);
  return points;
}

// Whether the UAV at `end` can move `reach` square to its free segment from `anchor`, any of
// 32 ways, without the taut tether entering an obstacle past the anchor's own edges (the first
// `own` metres): an edge the plan does not wrap stays that far off. Moves that end inside an
// obstacle are collisions, not wraps, and are not counted.
bool keeps_wrap_margin(const Checker& checker, const Vec3& anchor, const Vec3& end, double reach,
                       double own) {
  constexpr int kWays = 32;
  const Vec3 axis = (end - anchor).normalized();
  const Vec3 first = axis.unitOrthogonal();
  const Vec3 second = axis.cross(first);
  for (int way = 0; way < kWays; ++way) {
    const double angle = 2.0 * std::numbers::pi * way / kWays;
    const Vec3 moved = end + reach * (std::cos(angle) * first + std::sin(angle) * second);
    if (checker.penetrates(moved, moved + Vec3::Constant(1e-9))) continue;
    const Vec3 unit = (moved - anchor).normalized();
    if ((moved - anchor).norm() > own && checker.penetrates(anchor + own * unit, moved)) {
      return false;
    }
  }
  return true;
}

// Every safety rule of a plan, checked without the planner's code. Returns the first breach.
// `skip`: how far from an anchor the margin holds (the planner's TetherClearance::anchor_skip).
// `wrap_margin`: how far the UAV keeps from wrapping an edge its plan does not wrap (checked a
// little inside it: the planner tries 16 ways at the full margin, this 32 at 95 % of it), past
// `wrap_skip` from the anchor (WrapMargin::anchor_skip).
std::string independent_breach(const VoxelMap& map, const ContactPlan& plan, double radius,
                               double margin, double skip, double wrap_margin, double wrap_skip,
                               double max_tether_length) {
  const Checker checker(map);
  const GridGeometry& grid = map.geometry();
  const Vec3 map_low = grid.origin;
  const Vec3 map_high = grid.origin + grid.dims.cast<double>() * grid.resolution;
  // A segment between two neighbouring free voxel centres stays in those voxels' cubes, each
  // within half a diagonal of a centre that keeps the radius.
  const double segment_floor = radius - 0.5 * std::sqrt(3.0) * grid.resolution;
  const auto forbids = [](const MapObject& object) { return !object.tether_contact_allowed; };
  for (std::size_t n = 0; n < plan.waypoints.size(); ++n) {
    const PlannedWaypoint& waypoint = plan.waypoints[n];
    const std::string at = "waypoint " + std::to_string(n) + ": ";
    const Vec3& position = waypoint.position;
    if ((position - map_low).minCoeff() < 0.0 || (map_high - position).minCoeff() < 0.0) {
      return at + "outside the map";
    }
    if (checker.clearance(position, position, radius) < radius) {
      return at + "closer to an obstacle than the UAV's radius";
    }
    if (n > 0 &&
        checker.clearance(plan.waypoints[n - 1].position, position, radius) < segment_floor) {
      return at + "the segment to it comes too close to an obstacle";
    }
    const std::vector<Vec3> points = tether_points(waypoint);
    double length = 0.0;
    for (std::size_t s = 0; s + 1 < points.size(); ++s) {
      length += (points[s + 1] - points[s]).norm();
      // The taut tether runs through free space ...
      if (checker.penetrates(points[s], points[s + 1])) {
        return at + "tether segment " + std::to_string(s) + " passes through an obstacle";
      }
      // ... and keeps the margin from what forbids contact, past its anchors.
      const Vec3 along = points[s + 1] - points[s];
      const double skip_end = s + 2 < points.size() ? skip : 0.0;
      if (along.norm() > skip + skip_end) {
        const Vec3 unit = along.normalized();
        const double kept = checker.clearance(points[s] + skip * unit,
                                              points[s + 1] - skip_end * unit, margin, forbids);
        if (kept < margin - 1e-6) {
          return at + "tether segment " + std::to_string(s) + " comes within " +
                 std::to_string(kept) + " m of an object that forbids contact";
        }
      }
    }
    if (length > max_tether_length + 1e-9) return at + "the tether is too long";
    if (wrap_margin > 0.0 && !keeps_wrap_margin(checker, points[points.size() - 2], position,
                                                0.95 * wrap_margin, wrap_skip)) {
      return at + "a move of the UAV within the wrap margin wraps an edge the plan does not";
    }
    for (std::size_t c = 1; c < waypoint.stack.size(); ++c) {
      const ContactPoint& contact = waypoint.stack[c];
      if (contact.object == kFreeSpace || !map.object(contact.object).tether_contact_allowed) {
        return at + "a contact on an object that forbids it";
      }
      const Vec3& before = points[c - 1];
      const Vec3& after = points[c + 1];
      // Slack: the straight tether past the contact is free, and so is the triangle it sweeps
      // while straightening (less the contact's own corner, where its edge is).
      if (checker.penetrates(before, after)) continue;
      const Vec3 chord = after - before;
      const Vec3 foot = before + chord * std::clamp((contact.point - before).dot(chord) /
                                                        std::max(chord.squaredNorm(), 1e-18),
                                                    0.0, 1.0);
      const Vec3 inward = foot - contact.point;
      // A chord through the contact's own edge (the planner sets contacts 2 mm out across both
      // faces) is a tie: the taut tether touches that edge, wrapped or not, where the plan has
      // it. Lattice points line up so on a reel at whole metres (low-reel below).
      constexpr double kThroughTheEdge = 0.005;
      if (inward.norm() <= kThroughTheEdge) continue;
      const Vec3 corner = contact.point + std::min(0.01, inward.norm()) * inward.normalized();
      if (inward.norm() <= 0.01 || !checker.triangle_hits_obstacle(before, corner, after)) {
        return at + "contact " + std::to_string(c) + " is slack: a taut tether releases it";
      }
    }
  }
  return {};
}

TEST(IndependentChecker, SegmentBoxDistanceAndTriangleOverlap) {
  const Box unit{Vec3::Zero(), Vec3::Ones()};
  EXPECT_NEAR(segment_box_distance(Vec3(2, -1, 0.5), Vec3(2, 3, 0.5), unit), 1.0, 1e-9);
  EXPECT_NEAR(segment_box_distance(Vec3(-1, 0.5, 0.5), Vec3(3, 0.5, 0.5), unit), 0.0, 1e-9);
  EXPECT_NEAR(segment_box_distance(Vec3(2, 2, 0.5), Vec3(3, 3, 0.5), unit), std::sqrt(2.0), 1e-9);
  EXPECT_TRUE(
      triangle_overlaps_box(Vec3(-1, 0.5, 0.5), Vec3(2, 0.5, 0.5), Vec3(0.5, 3, 0.5), unit));
  EXPECT_FALSE(triangle_overlaps_box(Vec3(1.5, 0, 0), Vec3(3, 0, 0), Vec3(1.5, 3, 0), unit));
  // A triangle whose plane cuts the box's corner region but whose face misses it.
  EXPECT_FALSE(triangle_overlaps_box(Vec3(1.2, 1.2, -1), Vec3(3, 1.2, -1), Vec3(1.2, 3, 3), unit));
}

// ---- The planner against both. ----

// The plan from the hover point to the free voxel at `viewpoint`, its only candidate.
TaskPlan plan_to_view(const ScenarioWorld& world, const PlanningWorld& planning,
                      const Vec3& viewpoint) {
  ViewpointCandidate candidate;
  candidate.voxel = *world.map.geometry().voxel_containing(viewpoint);
  candidate.position = world.map.geometry().center(candidate.voxel);
  candidate.reward = 1.0;
  const ScalarField reward{world.map.geometry(),
                           std::vector<float>(world.map.geometry().voxel_count(), 1.0F)};
  return plan_task(planning, world.model, world.hover_point(), {candidate}, reward);
}

struct Tally {
  int planned = 0;
  int refused = 0;
};

// Plans from `start` to the free voxel at `viewpoint` and checks the plan both ways.
Tally check_plan_to(const ScenarioWorld& world, const Vec3& start, const Index3& viewpoint,
                    const std::string& label) {
  const PlanningWorld planning = world.planning();
  ViewpointCandidate candidate;
  candidate.voxel = viewpoint;
  candidate.position = world.map.geometry().center(viewpoint);
  candidate.reward = 1.0;
  candidate.viewpoint_id = "manual";
  TaskPlan plan;
  try {
    const ScalarField reward{world.map.geometry(),
                             std::vector<float>(world.map.geometry().voxel_count(), 1.0F)};
    plan = plan_task(planning, world.model, start, {candidate}, reward);
  } catch (const InfeasibleError&) {
    return {0, 1};
  }
  // `tava risk eval` of the plan's path: the physical rule on the real map, no margin.
  std::vector<Vec3> positions;
  for (const PlannedWaypoint& waypoint : plan.contacts.waypoints) {
    positions.push_back(waypoint.position);
  }
  ContactPlannerConfig physical;
  physical.max_tether_length = world.scenario.uav.max_tether_length;
  ContactPlan evaluated;
  try {
    evaluated = plan_contacts(world.map, planning.reel, positions, physical);
  } catch (const InfeasibleError& error) {
    ADD_FAILURE() << label << ": risk eval refuses the plan's own path: " << error.what();
    return {1, 0};
  }
  EXPECT_EQ(evaluated.waypoints.size(), plan.contacts.waypoints.size()) << label;
  for (std::size_t n = 0; n < evaluated.waypoints.size(); ++n) {
    const PlannedWaypoint& got = evaluated.waypoints[n];
    const PlannedWaypoint& planned = plan.contacts.waypoints[n];
    EXPECT_EQ(got.contact_count(), planned.contact_count()) << label << " waypoint " << n;
    EXPECT_EQ(plan.best.path[n].tether.contacts, planned.contact_count())
        << label << " waypoint " << n << ": the search's tether";
    EXPECT_EQ(plan.best.path[n].anchor, planned.active().point)
        << label << " waypoint " << n << ": the search's anchor";
    for (std::size_t c = 0; c < std::min(got.stack.size(), planned.stack.size()); ++c) {
      EXPECT_EQ(got.stack[c].point, planned.stack[c].point) << label << " waypoint " << n;
    }
  }
  const PathRisk risk = evaluate_path_risk(world.model, risk_states_of(planning, evaluated));
  EXPECT_EQ(risk.risk, plan.breakdown.risk) << label;
  // The search's own sum of -log(1 - r) terms, in another order (risk_costs_test.cpp).
  EXPECT_NEAR(plan.best.risk, plan.breakdown.risk, 1e-12 * std::max(1.0, plan.breakdown.risk))
      << label;
  EXPECT_EQ(independent_breach(world.map, plan.contacts, world.scenario.uav.radius,
                               world.scenario.uav.tether_margin, world.clearance.anchor_skip(),
                               plan.wrap_margin, world.wrap_margin.anchor_skip(),
                               world.scenario.uav.max_tether_length),
            "")
      << label;
  return {1, 0};
}

// Free voxels within `range` metres of a task, uniformly.
std::vector<Index3> random_viewpoints(const ScenarioWorld& world, const Vec3& around, double range,
                                      std::size_t count, Rng& rng) {
  const GridGeometry& grid = world.map.geometry();
  std::vector<Index3> chosen;
  std::uniform_real_distribution<double> offset(-range, range);
  while (chosen.size() < count) {
    const std::optional<Index3> voxel =
        grid.voxel_containing(around + Vec3(offset(rng), offset(rng), offset(rng)));
    if (voxel && world.free.blocked[grid.index(*voxel)] == 0) chosen.push_back(*voxel);
  }
  return chosen;
}

struct SampledScenario {
  const char* name;
  std::size_t per_centre;  // viewpoints around each task and as many around the hover point
};

class PlanSafety : public ::testing::TestWithParam<SampledScenario> {};

TEST_P(PlanSafety, RandomManualViewpointsHoldUnderTheRealTether) {
  const ScenarioWorld world(GetParam().name);
  Rng rng = make_rng(20261216);
  Tally total;
  std::vector<Vec3> centres;
  for (const TaskSpec& task : world.scenario.tasks) {
    centres.push_back(task.point);
    centres.push_back(world.hover_point());
  }
  for (const Vec3& centre : centres) {
    for (const Index3& voxel : random_viewpoints(world, centre, 3.0, GetParam().per_centre, rng)) {
      const Tally one =
          check_plan_to(world, world.hover_point(), voxel,
                        std::string(GetParam().name) + " to " + std::to_string(voxel.x()) + "," +
                            std::to_string(voxel.y()) + "," + std::to_string(voxel.z()));
      total.planned += one.planned;
      total.refused += one.refused;
    }
  }
  // Enough plans were checked (refusals are allowed: some random views are out of reach).
  EXPECT_GE(total.planned, 4) << total.refused << " refused";
}

INSTANTIATE_TEST_SUITE_P(ShippedScenarios, PlanSafety,
                         ::testing::Values(SampledScenario{"indoor-mockup", 4},
                                           SampledScenario{"disaster-city-prop133", 4},
                                           SampledScenario{"staircase", 4},
                                           SampledScenario{"iros-column", 3}),
                         [](const ::testing::TestParamInfo<SampledScenario>& sampled) {
                           std::string name = sampled.param.name;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// indoor-mockup at the flight tolerance an outside audit flew it with (0.4 m): its views lie
// within the shipped 0.5 m of a wall.
Scenario indoor_at_the_audits_tolerance() {
  Scenario scenario = load_scenario(std::string(TAVA_SOURCE_DIR) + "/scenarios/indoor-mockup.yaml");
  scenario.uav.radius = 0.4;
  return scenario;
}

// The views an outside audit found planned on a contact that only the margin held.
TEST(PlanSafety, TheAuditedIndoorViewpoints) {
  const ScenarioWorld world(indoor_at_the_audits_tolerance());
  const GridGeometry& grid = world.map.geometry();
  Tally total;
  for (const Vec3& viewpoint :
       {Vec3(5.76, 0.59, 1.24), Vec3(6.1609, 0.5455, 0.8495), Vec3(6.013513, 1.877910, 1.113911)}) {
    total.planned += check_plan_to(world, world.hover_point(), *grid.voxel_containing(viewpoint),
                                   "indoor-mockup to " + std::to_string(viewpoint.x()))
                         .planned;
  }
  EXPECT_GE(total.planned, 1);
}

// The checker is not blind to the defect: planned as the planner once did, with the whole
// contact rule on the grown map, the plan to the first audited view keeps a contact on the
// white column that a taut tether on the real map releases.
TEST(PlanSafety, TheCheckerFindsAContactThatOnlyTheMarginHolds) {
  const ScenarioWorld world(indoor_at_the_audits_tolerance());
  const VoxelMap grown = with_tether_margin(world.map, world.scenario.uav.tether_margin,
                                            {world.scenario.ugv.reel_position()});
  PlanningWorld margin_rule = world.planning();
  const PlanningWorld as_before{grown,
                                margin_rule.free,
                                margin_rule.distance,
                                margin_rule.visibility,
                                margin_rule.reel,
                                margin_rule.uav_radius,
                                margin_rule.max_tether_length,
                                margin_rule.state_exposure,
                                nullptr,
                                nullptr};
  const TaskPlan plan = plan_to_view(world, as_before, Vec3(5.76, 0.59, 1.24));
  const std::string breach = independent_breach(
      world.map, plan.contacts, world.scenario.uav.radius, world.scenario.uav.tether_margin,
      world.clearance.anchor_skip(), 0.0, 0.0, world.scenario.uav.max_tether_length);
  EXPECT_NE(breach.find("slack"), std::string::npos) << breach;
}

// Without the wrap margins, the plan to this grasp-sensor view flies its last waypoints above the
// blue column with the free tether 2–7 cm of UAV motion from wrapping its top edge, 7 cm at the
// viewpoint (in the simulator it wrapped, and the estimate jumped 1.6 m). The checker finds
// that; with the margins the planner finds another way there, which keeps them.
TEST(PlanSafety, TheCheckerFindsATetherThatGrazesAnEdgeItDoesNotWrap) {
  const ScenarioWorld world("indoor-mockup");
  // The second try's margin, the least a plan keeps.
  const double least = world.scenario.uav.approach_wrap_margin;
  ASSERT_GT(least, 0.08);
  // Level edges allowed: the margin's way there wraps the blue column's top.
  PlanningWorld with_level_edges = world.planning();
  with_level_edges.level_edge_contacts = true;
  PlanningWorld without_margin = with_level_edges;
  without_margin.wrap_margin = nullptr;
  const Vec3 viewpoint(5.05, 3.35, 2.05);
  const TaskPlan plan = plan_to_view(world, without_margin, viewpoint);
  const std::string breach =
      independent_breach(world.map, plan.contacts, world.scenario.uav.radius,
                         world.scenario.uav.tether_margin, world.clearance.anchor_skip(), least,
                         world.wrap_margin.anchor_skip(), world.scenario.uav.max_tether_length);
  EXPECT_NE(breach.find("wrap margin"), std::string::npos) << breach;
  const TaskPlan kept = plan_to_view(world, with_level_edges, viewpoint);
  EXPECT_GE(kept.wrap_margin, least);
  EXPECT_EQ(independent_breach(world.map, kept.contacts, world.scenario.uav.radius,
                               world.scenario.uav.tether_margin, world.clearance.anchor_skip(),
                               kept.wrap_margin, world.wrap_margin.anchor_skip(),
                               world.scenario.uav.max_tether_length),
            "");
}

// A start the reel does not see, and a reel just above a floor that forbids contact: refused
// with a reason, or planned safely, never an internal error.
TEST(PlanSafety, StartsTheReelDoesNotSeeAreRefused) {
  const ScenarioWorld world("indoor-mockup");
  const GridGeometry& grid = world.map.geometry();
  ViewpointCandidate candidate;
  candidate.voxel = *grid.voxel_containing(Vec3(4.95, 2.25, 1.55));
  candidate.position = grid.center(candidate.voxel);
  candidate.reward = 1.0;
  const ScalarField reward{grid, std::vector<float>(grid.voxel_count(), 1.0F)};
  try {
    plan_task(world.planning(), world.model, Vec3(5.0, 2.2, 1.5), {candidate}, reward);
    FAIL() << "planned from a start the reel does not see";
  } catch (const InfeasibleError& error) {
    EXPECT_NE(std::string(error.what()).find("does not see the start"), std::string::npos)
        << error.what();
  }
}

TEST(PlanSafety, IrosColumnPlansWithItsReelAboveTheFloor) {
  const ScenarioWorld world("iros-column");
  Rng rng = make_rng(7);
  for (const TaskSpec& task : world.scenario.tasks) {
    for (const Index3& voxel : random_viewpoints(world, task.point, 1.0, 2, rng)) {
      check_plan_to(world, world.hover_point(), voxel, "iros-column " + task.name);
    }
  }
}

// Reels from 0 to 0.15 m above a floor that forbids contact, around a column that allows it.
TEST(PlanSafety, ReelsJustAboveAFloorThatForbidsContact) {
  for (const double height : {0.0, 0.05, 0.1, 0.15}) {
    const std::string text = std::string(R"(name: low-reel
map:
  bounds: {min: [0, 0, -0.1], max: [6, 4, 2.5]}
  resolution: 0.1
  objects:
    - {name: floor, ground: {height: 0.0}}
    - {name: column, box: {center: [3, 2, 1.2], size: [0.4, 0.4, 2.4]}, tether_contact: true}
ugv: {position: [1, 2, 0], yaw_deg: 0, reel_offset: [0, 0, )") +
                             std::to_string(height) + R"(]}
uav: {radius: 0.3, max_tether_length: 10}
tasks:
  - {name: look, affordance: manipulability, point: [4.5, 2, 0.8], heading_deg: 180}
)";
    const ScenarioWorld world(parse_scenario(text, "low-reel.yaml"));
    Rng rng = make_rng(11);
    Tally total;
    for (const Index3& voxel : random_viewpoints(world, Vec3(4.5, 2.0, 1.0), 1.0, 3, rng)) {
      const Tally one = check_plan_to(world, world.hover_point(), voxel,
                                      "reel at " + std::to_string(height) + " m");
      total.planned += one.planned;
    }
    EXPECT_GT(total.planned, 0) << "reel at " << height << " m";
  }
}

}  // namespace
}  // namespace tava
