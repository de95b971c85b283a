#include "tava/tether/contact_planner.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "tava/core/error.hpp"
#include "tava/core/random.hpp"
#include "tava/io/path_file.hpp"
#include "tava/map/ray_cast.hpp"
#include "tava/scenario/scenario.hpp"
#include "tava/tether/contact_edge.hpp"
#include "tava/tether/wrap_margin.hpp"
#include "tether/iros_column_test_support.hpp"

namespace tava {
namespace {

using test_support::iros_column;
using test_support::IrosColumn;
using test_support::kShaftHigh;
using test_support::kShaftLow;
using test_support::kTop;

std::vector<Vec3> shipped_path(const std::string& name) {
  return read_path(std::string(TAVA_SOURCE_DIR) + "/scenarios/paths/iros-column/" + name + ".txt")
      .waypoints;
}

// Straight legs through `corners`, a waypoint every `spacing` metres.
std::vector<Vec3> polyline(const std::vector<Vec3>& corners, double spacing = 0.1) {
  std::vector<Vec3> path = {corners.front()};
  for (std::size_t n = 1; n < corners.size(); ++n) {
    const Vec3 leg = corners[n] - corners[n - 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(leg.norm() / spacing)));
    for (int step = 1; step <= steps; ++step) {
      path.push_back(corners[n - 1] + (static_cast<double>(step) / steps) * leg);
    }
  }
  return path;
}

// Key points of the paths around the shaft (as scripts/make_paths.py).
const Vec3 kHover(0.8, 1.65, 1.0);
const Vec3 kSideNear(1.0, 0.8, 1.1);
const Vec3 kSideFar(2.5, 0.8, 1.2);
const Vec3 kBehindLow(2.85, 1.0, 1.3);

bool near_corner(double value, double tolerance) {
  return std::abs(value - kShaftLow) <= tolerance || std::abs(value - kShaftHigh) <= tolerance;
}

// Everything a plan on the iros column promises: contacts on the shaft's vertical edges, just
// outside it, in free voxels, each seeing the anchor below it; every waypoint seen from its
// active anchor; lengths that add up.
void expect_consistent_plan(const ContactPlan& plan, const std::vector<Vec3>& path,
                            const ContactPlannerConfig& config = {}) {
  const IrosColumn& column = iros_column();
  ASSERT_EQ(plan.waypoints.size(), path.size());
  const double edge_tolerance = config.contact_offset + 1e-3;
  std::size_t most = 0;
  for (std::size_t index = 0; index < path.size(); ++index) {
    const PlannedWaypoint& planned = plan.waypoints[index];
    EXPECT_EQ(planned.position, path[index]);
    ASSERT_FALSE(planned.stack.empty());
    EXPECT_EQ(planned.stack.front().point, column.reel);
    most = std::max(most, planned.contact_count());
    double static_length = 0.0;
    for (std::size_t n = 1; n < planned.stack.size(); ++n) {
      const ContactPoint& contact = planned.stack[n];
      const Vec3& p = contact.point;
      EXPECT_TRUE(near_corner(p.x(), edge_tolerance) && near_corner(p.y(), edge_tolerance))
          << "waypoint " << index << ": contact " << p.transpose() << " is off the edges";
      EXPECT_GT(p.z(), 0.0);
      EXPECT_LT(p.z(), kTop);
      EXPECT_EQ(column.map.object(contact.object).name, "cardboard-shaft");
      // Outside the shaft, in a free voxel: the tether's lines of sight start there.
      EXPECT_FALSE(column.map.occupied(*column.map.geometry().voxel_containing(p)));
      const bool outside =
          p.x() < kShaftLow || p.x() > kShaftHigh || p.y() < kShaftLow || p.y() > kShaftHigh;
      EXPECT_TRUE(outside) << p.transpose();
      EXPECT_TRUE(line_of_sight(column.map, planned.stack[n - 1].point, p));
      static_length += (p - planned.stack[n - 1].point).norm();
      EXPECT_NEAR(contact.static_length, static_length, 1e-12);
    }
    EXPECT_NEAR(planned.static_length, static_length, 1e-12);
    EXPECT_NEAR(planned.effective_length, (path[index] - planned.active().point).norm(), 1e-12);
    EXPECT_TRUE(line_of_sight(column.map, planned.active().point, path[index]))
        << "waypoint " << index;
  }
  EXPECT_EQ(plan.max_contact_count, most);
}

ContactPlan plan_on_column(const std::vector<Vec3>& path, const ContactPlannerConfig& config = {}) {
  return plan_contacts(iros_column().map, iros_column().reel, path, config);
}

TEST(ContactPlanner, ARayCastingPathNeedsNoContact) {
  for (const std::vector<Vec3>& path :
       {shipped_path("ray-casting"), polyline({kHover, kSideNear, kSideFar, kBehindLow})}) {
    const ContactPlan plan = plan_on_column(path);
    expect_consistent_plan(plan, path);
    EXPECT_TRUE(plan.events.empty());
    EXPECT_EQ(plan.max_contact_count, 0U);
    for (const PlannedWaypoint& planned : plan.waypoints) {
      EXPECT_EQ(planned.static_length, 0.0);
    }
  }
}

TEST(ContactPlanner, OneContactFormsBehindTheShaftAndRelaxesOnTheWayBack) {
  const std::vector<Vec3> path = polyline(
      {kHover, kSideNear, kSideFar, kBehindLow, Vec3(2.85, 1.38, 1.5), kBehindLow, kSideFar});
  for (const std::vector<Vec3>& tried : {path, shipped_path("one-contact-relax")}) {
    const ContactPlan plan = plan_on_column(tried);
    expect_consistent_plan(plan, tried);
    ASSERT_EQ(plan.events.size(), 2U);
    const ContactEvent& push = plan.events[0];
    const ContactEvent& pop = plan.events[1];
    EXPECT_EQ(push.kind, ContactEvent::Kind::kPush);
    EXPECT_EQ(push.depth, 1U);
    EXPECT_EQ(pop.kind, ContactEvent::Kind::kPop);
    EXPECT_EQ(pop.depth, 0U);
    EXPECT_LT(push.waypoint, pop.waypoint);
    EXPECT_EQ(pop.point, push.point);
    // The edge nearest the reel on the shaft's -y side, at the height the tether crosses it.
    EXPECT_NEAR(push.point.x(), kShaftLow, 0.003);
    EXPECT_NEAR(push.point.y(), kShaftLow, 0.003);
    EXPECT_EQ(plan.max_contact_count, 1U);
    // The contact is active from the push up to the pop, and only then.
    for (std::size_t index = 0; index < tried.size(); ++index) {
      const bool wrapped = index >= push.waypoint && index < pop.waypoint;
      EXPECT_EQ(plan.waypoints[index].contact_count(), wrapped ? 1U : 0U) << index;
    }
    // Before the push the reel saw the waypoint; at it, it does not.
    EXPECT_TRUE(line_of_sight(iros_column().map, iros_column().reel, tried[push.waypoint - 1]));
    EXPECT_FALSE(line_of_sight(iros_column().map, iros_column().reel, tried[push.waypoint]));
  }
}

TEST(ContactPlanner, TwoContactsWrapTheShaftAndStayCaughtWhereTheReelSeesTheUav) {
  const std::vector<Vec3> path =
      polyline({kHover, kSideNear, kSideFar, kBehindLow, Vec3(2.85, 1.65, 1.5),
                Vec3(2.85, 2.3, 1.5), Vec3(2.6, 2.7, 1.4)});
  for (const std::vector<Vec3>& tried : {path, shipped_path("two-contacts")}) {
    const ContactPlan plan = plan_on_column(tried);
    expect_consistent_plan(plan, tried);
    ASSERT_EQ(plan.events.size(), 2U);
    EXPECT_EQ(plan.events[0].kind, ContactEvent::Kind::kPush);
    EXPECT_EQ(plan.events[1].kind, ContactEvent::Kind::kPush);
    EXPECT_EQ(plan.events[1].depth, 2U);
    EXPECT_EQ(plan.max_contact_count, 2U);
    // Near -y edge, then far -y edge: both on the face y = 1.485, like the published plan's
    // two contact points, which share a y.
    EXPECT_NEAR(plan.events[0].point.x(), kShaftLow, 0.003);
    EXPECT_NEAR(plan.events[1].point.x(), kShaftHigh, 0.003);
    EXPECT_NEAR(plan.events[0].point.y(), kShaftLow, 0.003);
    EXPECT_NEAR(plan.events[1].point.y(), kShaftLow, 0.003);
    // The last waypoint is in the reel's view, yet the tether is caught: no relaxation.
    EXPECT_TRUE(line_of_sight(iros_column().map, iros_column().reel, tried.back()));
    EXPECT_EQ(plan.waypoints.back().contact_count(), 2U);
    const PlannedWaypoint& last = plan.waypoints.back();
    EXPECT_GT(last.static_length + last.effective_length,
              (tried.back() - iros_column().reel).norm() + 0.1);
  }
}

TEST(ContactPlanner, ForbiddenContactsAreInfeasibleAndNameTheObject) {
  VoxelMap map(make_grid_geometry(Vec3::Zero(), Vec3(3.0, 3.0, 2.0), 0.1));
  const ObjectId crate = map.add_object({"white-column", {240, 240, 240}, false});
  for (int i = 14; i < 17; ++i) {
    for (int j = 14; j < 17; ++j) {
      for (int k = 0; k < 20; ++k) map.set(Index3(i, j, k), crate);
    }
  }
  const Vec3 reel(0.3, 1.55, 0.2);
  const std::vector<Vec3> path = polyline(
      {Vec3(0.8, 1.55, 1.0), Vec3(1.0, 0.6, 1.0), Vec3(2.5, 0.6, 1.0), Vec3(2.5, 1.55, 1.0)});
  try {
    plan_contacts(map, reel, path);
    FAIL() << "a contact on a forbidden object was planned";
  } catch (const InfeasibleError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("the tether would wrap 'white-column'"), std::string::npos) << message;
    EXPECT_NE(message.find("does not allow tether contact"), std::string::npos) << message;
    EXPECT_EQ(message.rfind("waypoint ", 0), 0U) << message;
  }
  // The same with contact allowed: planned.
  VoxelMap fresh(map.geometry());
  fresh.add_object({"white-column", {240, 240, 240}, true});
  for (std::size_t index = 0; index < map.voxels().size(); ++index) {
    fresh.set(index, map.object_at(index));
  }
  EXPECT_GE(plan_contacts(fresh, reel, path).max_contact_count, 1U);
}

// A free tether that passes the shaft's edge by centimetres, unwrapped: infeasible under a wrap
// margin larger than the UAV motion that would wrap it, planned under a smaller one.
TEST(ContactPlanner, AWaypointWhoseFreeTetherGrazesAnEdgeBreaksTheWrapMargin) {
  const IrosColumn& column = iros_column();
  // From the reel (0.33, 1.65, 0.15) past the shaft's near -y edge at (1.485, 1.485), 2 cm off.
  const double past = 1.465;
  const double at_edge = (1.485 - column.reel.x()) / (2.6 - column.reel.x());
  const Vec3 waypoint(2.6, column.reel.y() + (past - column.reel.y()) / at_edge, 1.0);
  ASSERT_TRUE(line_of_sight(column.map, column.reel, waypoint));
  const WrapMargin wide(column.map, 0.1, 0.0, {column.reel});
  ContactPlannerConfig config;
  config.wrap_margin = &wide;
  try {
    plan_contacts(column.map, column.reel, {waypoint}, config);
    FAIL() << "a tether grazing the shaft was planned";
  } catch (const InfeasibleError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("waypoint 0: the free tether would wrap 'cardboard-shaft'", 0), 0U)
        << message;
  }
  const WrapMargin narrow(column.map, 0.01, 0.0, {column.reel});
  config.wrap_margin = &narrow;
  EXPECT_EQ(plan_contacts(column.map, column.reel, {waypoint}, config).max_contact_count, 0U);
}

// The shipped one-contact path wraps the shaft's vertical edge well inside its extent: planned
// with any end margin below the distance to the nearer end, refused with one beyond it.
TEST(ContactPlanner, ContactsNearAnEdgesEndBreakTheEndMargin) {
  const IrosColumn& column = iros_column();
  const std::vector<Vec3> path = shipped_path("one-contact-relax");
  const ContactPlan plan = plan_contacts(column.map, column.reel, path);
  ASSERT_FALSE(plan.events.empty());
  const ContactEvent& push = plan.events.front();
  const std::optional<ContactEdge> edge = contact_edge_in(column.map, {push.point, push.object});
  ASSERT_TRUE(edge.has_value());
  const double to_end = std::min((push.point - edge->low).norm(), (edge->high - push.point).norm());
  ContactPlannerConfig config;
  config.edge_end_margin = 0.9 * to_end;
  EXPECT_EQ(plan_contacts(column.map, column.reel, path, config).events.size(), plan.events.size());
  config.edge_end_margin = 1.1 * to_end;
  try {
    plan_contacts(column.map, column.reel, path, config);
    FAIL() << "a contact within the end margin was planned";
  } catch (const InfeasibleError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("uav.edge_end_margin"), std::string::npos) << message;
    EXPECT_EQ(message.rfind("waypoint " + std::to_string(push.waypoint) + ":", 0), 0U) << message;
  }
}

TEST(ContactPlanner, TheReelsTetherLengthAndContactCountAreLimits) {
  const std::vector<Vec3> path = shipped_path("two-contacts");
  const ContactPlan plan = plan_on_column(path);
  double longest = 0.0;
  for (const PlannedWaypoint& planned : plan.waypoints) {
    longest = std::max(longest, planned.static_length + planned.effective_length);
  }
  ContactPlannerConfig config;
  config.max_tether_length = longest + 1e-6;
  EXPECT_NO_THROW(plan_on_column(path, config));
  config.max_tether_length = longest - 1e-3;
  try {
    plan_on_column(path, config);
    FAIL() << "a tether longer than the reel's was planned";
  } catch (const InfeasibleError& error) {
    EXPECT_NE(std::string(error.what()).find("the reel holds"), std::string::npos);
  }
  config = {};
  config.max_contacts = 1;
  try {
    plan_on_column(path, config);
    FAIL() << "two contacts were planned with a limit of one";
  } catch (const InfeasibleError& error) {
    EXPECT_NE(std::string(error.what()).find("more than 1 contacts"), std::string::npos);
  }
}

// Two plans agree on a waypoint: same position, stack and lengths.
void expect_same_waypoint(const PlannedWaypoint& a, const PlannedWaypoint& b) {
  EXPECT_EQ(a.position, b.position);
  ASSERT_EQ(a.stack.size(), b.stack.size());
  for (std::size_t n = 0; n < a.stack.size(); ++n) {
    EXPECT_EQ(a.stack[n].point, b.stack[n].point);
    EXPECT_EQ(a.stack[n].object, b.stack[n].object);
  }
  EXPECT_EQ(a.static_length, b.static_length);
  EXPECT_EQ(a.effective_length, b.effective_length);
}

TEST(ContactPlanner, AnAttemptKeepsThePlanUpToTheInfeasibleWaypoint) {
  const std::vector<Vec3> path = shipped_path("two-contacts");
  const ContactPlan whole = plan_on_column(path);
  ASSERT_EQ(whole.events.size(), 2U);

  // Planned through: the same plan, no failure.
  const ContactPlanAttempt through = try_plan_contacts(iros_column().map, iros_column().reel, path);
  EXPECT_FALSE(through.failure.has_value());
  ASSERT_EQ(through.plan.waypoints.size(), whole.waypoints.size());
  EXPECT_EQ(through.plan.events.size(), whole.events.size());

  // One contact allowed: it fails where the second edge is wrapped, with plan_contacts' error.
  ContactPlannerConfig config;
  config.max_contacts = 1;
  const ContactPlanAttempt limited =
      try_plan_contacts(iros_column().map, iros_column().reel, path, config);
  ASSERT_TRUE(limited.failure.has_value());
  const std::size_t failed = limited.failure->waypoint;
  EXPECT_EQ(failed, whole.events[1].waypoint);
  try {
    plan_on_column(path, config);
    FAIL() << "two contacts were planned with a limit of one";
  } catch (const InfeasibleError& error) {
    EXPECT_EQ(limited.failure->message, error.what());
  }
  ASSERT_EQ(limited.plan.waypoints.size(), failed);
  for (std::size_t index = 0; index < failed; ++index) {
    expect_same_waypoint(limited.plan.waypoints[index], whole.waypoints[index]);
  }
  ASSERT_EQ(limited.plan.events.size(), 1U);
  EXPECT_EQ(limited.plan.events[0].point, whole.events[0].point);
  EXPECT_EQ(limited.plan.max_contact_count, 1U);

  // Too little tether: it fails at the first waypoint the tether does not reach.
  config = {};
  config.max_tether_length = 3.0;
  const auto reaches = [&](const PlannedWaypoint& planned) {
    return planned.static_length + planned.effective_length <= config.max_tether_length;
  };
  const auto first_out_of_reach =
      std::find_if_not(whole.waypoints.begin(), whole.waypoints.end(), reaches);
  ASSERT_NE(first_out_of_reach, whole.waypoints.end());
  const ContactPlanAttempt short_tether =
      try_plan_contacts(iros_column().map, iros_column().reel, path, config);
  ASSERT_TRUE(short_tether.failure.has_value());
  EXPECT_EQ(short_tether.failure->waypoint,
            static_cast<std::size_t>(first_out_of_reach - whole.waypoints.begin()));
  EXPECT_NE(short_tether.failure->message.find("the reel holds 3.00 m"), std::string::npos);
  EXPECT_EQ(short_tether.plan.waypoints.size(), short_tether.failure->waypoint);
}

TEST(ContactPlanner, RefusesMisuse) {
  const IrosColumn& column = iros_column();
  EXPECT_THROW(plan_contacts(column.map, column.reel, {}), std::invalid_argument);
  EXPECT_THROW(plan_contacts(column.map, column.reel, {Vec3(1.0, std::nan(""), 1.0)}),
               std::invalid_argument);
  EXPECT_THROW(plan_contacts(column.map, column.reel, {kHover, Vec3(1.65, 1.65, 1.0)}),
               std::invalid_argument);  // inside the shaft
  EXPECT_THROW(plan_contacts(column.map, Vec3(1.65, 1.65, 1.0), {kHover}), std::invalid_argument);
  ContactPlannerConfig config;
  config.contact_offset = 0.5;  // more than half a voxel
  EXPECT_THROW(plan_contacts(column.map, column.reel, {kHover}, config), std::invalid_argument);
}

TEST(ContactPlanner, TheReelMustSeeTheFirstWaypoint) {
  // The UAV takes off from the reel straight to waypoint 0: behind the shaft, that flight
  // would pass through it.
  EXPECT_THROW(plan_on_column({Vec3(2.85, 1.6, 1.5), Vec3(2.85, 1.3, 1.5)}), std::invalid_argument);
  EXPECT_NO_THROW(plan_on_column({Vec3(2.85, 1.2, 1.5), Vec3(2.85, 1.3, 1.5)}));
}

TEST(GrazingContact, LiesOnTheEdgeWhereTheTetherCrossesIt) {
  const IrosColumn& column = iros_column();
  const Vec3 anchor = column.reel;
  const Vec3 clear_end(2.85, 1.0, 1.3);
  const Vec3 blocked_end(2.85, 1.38, 1.5);
  const double tolerance = 1e-5;
  const double offset = 0.002;
  const GrazingContact contact =
      find_grazing_contact(column.map, anchor, clear_end, blocked_end, tolerance, offset);
  EXPECT_EQ(column.map.object(contact.object).name, "cardboard-shaft");
  // Offset outside both faces of the edge x = y = 1.485.
  EXPECT_NEAR(contact.point.x(), kShaftLow - offset, 1e-9);
  EXPECT_NEAR(contact.point.y(), kShaftLow - offset, 1e-9);
  // At the height where the grazing tether (anchor to the clear configuration) crosses the
  // edge: the line from the anchor through the edge, in the horizontal plane.
  const Vec3& q = contact.clear_configuration;
  const double along = (kShaftLow - anchor.x()) / (q.x() - anchor.x());
  EXPECT_NEAR(contact.point.z(), anchor.z() + along * (q.z() - anchor.z()), 1e-3);
  EXPECT_NEAR(anchor.y() + along * (q.y() - anchor.y()), kShaftLow, 1e-4);
  // The clear configuration lies on the segment, the anchor sees it, and just past it not.
  EXPECT_TRUE(line_of_sight(column.map, anchor, q));
  EXPECT_NEAR(((q - clear_end).cross(blocked_end - clear_end)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(line_of_sight(column.map, anchor,
                             q + 2.0 * tolerance * (blocked_end - clear_end).normalized()));
  // The contact sees the anchor and the configuration where it formed.
  EXPECT_TRUE(line_of_sight(column.map, anchor, contact.point));
  EXPECT_TRUE(line_of_sight(column.map, contact.point, q));

  EXPECT_THROW(find_grazing_contact(column.map, anchor, blocked_end, clear_end, tolerance, offset),
               std::invalid_argument);
  EXPECT_THROW(find_grazing_contact(column.map, anchor, clear_end, clear_end, tolerance, offset),
               std::invalid_argument);
}

// Random boxes in a small room, random anchors and sweeps: wherever a contact forms, it is
// free, seen from the anchor, next to the object it names and to the grazing tether.
TEST(GrazingContact, RandomSweepsPlaceContactsNextToTheGrazedObject) {
  Rng rng = make_rng(41);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int contacts = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double resolution = trial % 2 == 0 ? 0.1 : 0.07;
    VoxelMap map(make_grid_geometry(Vec3::Zero(), Vec3(2.0, 2.0, 1.5), resolution));
    const GridGeometry& grid = map.geometry();
    for (int box = 0; box < 4; ++box) {
      const ObjectId id = map.add_object({"box-" + std::to_string(box), {1, 2, 3}, true});
      const Index3 low(static_cast<int>(unit(rng) * (grid.dims.x() - 4)),
                       static_cast<int>(unit(rng) * (grid.dims.y() - 4)),
                       static_cast<int>(unit(rng) * (grid.dims.z() - 4)));
      const Index3 size(1 + static_cast<int>(unit(rng) * 4), 1 + static_cast<int>(unit(rng) * 4),
                        1 + static_cast<int>(unit(rng) * 4));
      for (int i = low.x(); i < low.x() + size.x(); ++i) {
        for (int j = low.y(); j < low.y() + size.y(); ++j) {
          for (int k = low.z(); k < low.z() + size.z(); ++k) map.set(Index3(i, j, k), id);
        }
      }
    }
    const auto random_point = [&] {
      return Vec3(2.0 * unit(rng), 2.0 * unit(rng), 1.5 * unit(rng));
    };
    for (int sweep = 0; sweep < 40; ++sweep) {
      const Vec3 anchor = random_point();
      const Vec3 clear_end = random_point();
      const Vec3 blocked_end = random_point();
      if (!line_of_sight(map, anchor, clear_end) || line_of_sight(map, anchor, blocked_end) ||
          !line_of_sight(map, anchor, anchor)) {
        continue;
      }
      const double offset = 0.002;
      const GrazingContact contact =
          find_grazing_contact(map, anchor, clear_end, blocked_end, 1e-5, offset);
      ++contacts;
      ASSERT_NE(contact.object, kFreeSpace);
      const std::optional<Index3> voxel = grid.voxel_containing(contact.point);
      EXPECT_TRUE(!voxel || !map.occupied(*voxel)) << contact.point.transpose();
      EXPECT_TRUE(line_of_sight(map, anchor, contact.point));
      EXPECT_TRUE(line_of_sight(map, anchor, contact.clear_configuration));
      // Next to a voxel of the named object: within the offset along each axis.
      double nearest = 1e9;
      for (std::size_t index = 0; index < grid.voxel_count(); ++index) {
        if (map.object_at(index) != contact.object) continue;
        const Vec3 low = grid.origin + grid.voxel_of_index(index).cast<double>() * resolution;
        const Vec3 high = low + Vec3::Constant(resolution);
        nearest =
            std::min(nearest, (contact.point - contact.point.cwiseMax(low).cwiseMin(high)).norm());
      }
      EXPECT_LE(nearest, offset * std::sqrt(3.0) + 1e-9) << contact.point.transpose();
      // And next to the grazing tether.
      const Vec3 tether = contact.clear_configuration - anchor;
      const double s =
          std::clamp((contact.point - anchor).dot(tether) / tether.squaredNorm(), 0.0, 1.0);
      EXPECT_LE((anchor + s * tether - contact.point).norm(), 2.0 * offset * std::sqrt(3.0) + 1e-3);
    }
  }
  EXPECT_GT(contacts, 100);
}

// The scene of README.md "Using tava on your own map" without its OctoMap: a column
// [5.8, 6.2] x [3.8, 4.2] x [0, 3] on 0.1 m voxels whose faces lie on voxel faces, and the reel
// at (0.8, 4, 0.45), on the column's mid plane y = 4 (itself a voxel face).
struct ReadmeSite {
  VoxelMap map;
  Vec3 reel;
};

const ReadmeSite& readme_site() {
  static const ReadmeSite site = [] {
    const Scenario scenario = parse_scenario(R"(name: my-site
map:
  bounds: {min: [0, 0, -0.1], max: [12, 8, 4]}
  resolution: 0.1
  objects:
    - {name: floor, ground: {height: 0.0}}
    - {name: column, box: {center: [6, 4, 1.5], size: [0.4, 0.4, 3.0]}, tether_contact: true}
ugv: {position: [1, 4, 0], yaw_deg: 0, reel_offset: [-0.2, 0, 0.45]}
uav: {radius: 0.5, body_radius: 0.2, max_tether_length: 12}
tasks:
  - {name: open-valve, affordance: manipulability, point: [7, 4, 0.8], heading_deg: 0}
)",
                                             "my-site.yaml");
    return ReadmeSite{build_map(scenario), scenario.ugv.reel_position()};
  }();
  return site;
}

// The column's +y face and its two vertical edges, where the grid has them.
constexpr double kColumnNear = 5.8;
constexpr double kColumnFar = 6.2;
constexpr double kColumnPlusY = 4.2;

// The first leg that loses the reel's view ends straight behind the column on the reel-column
// line. Its quarter-voxel sweep samples the far end at y = 4.256, where the tether from the
// reel passes exactly through the near edge (5.8, 4.2): a line of sight that only touches a
// voxel at an edge is clear, so that is the last free tether.
const std::vector<Vec3> kBehindTheColumn = {Vec3(0.8, 4.0, 1.0), Vec3(5.0, 4.8, 2.4),
                                            Vec3(6.0, 5.0, 2.4), Vec3(7.2, 4.8, 2.4),
                                            Vec3(7.2, 4.0, 1.45)};

TEST(GrazingContact, ATetherThroughAnEdgeGetsItsContactOutsideBothFaces) {
  const ReadmeSite& site = readme_site();
  const double offset = 0.002;
  // The far end where the tether from the reel crosses the near edge exactly, and the blocked
  // end straight behind the column.
  const Vec3 through_edge(7.2, 4.256, 1.754);
  const Vec3 behind(7.2, 4.0, 1.45);
  ASSERT_TRUE(line_of_sight(site.map, site.reel, through_edge));
  const double along = (kColumnNear - site.reel.x()) / (through_edge.x() - site.reel.x());
  ASSERT_NEAR(site.reel.y() + along * (through_edge.y() - site.reel.y()), kColumnPlusY, 1e-12);

  const GrazingContact first =
      find_grazing_contact(site.map, site.reel, through_edge, behind, 1e-4, offset);
  EXPECT_EQ(site.map.object(first.object).name, "column");
  EXPECT_NEAR(first.point.x(), kColumnNear - offset, 1e-9);
  EXPECT_NEAR(first.point.y(), kColumnPlusY + offset, 1e-9);
  EXPECT_NEAR(first.point.z(), site.reel.z() + along * (through_edge.z() - site.reel.z()), 1e-3);
  EXPECT_FALSE(site.map.occupied(*site.map.geometry().voxel_containing(first.point)));
  EXPECT_TRUE(line_of_sight(site.map, site.reel, first.point));
  EXPECT_TRUE(line_of_sight(site.map, first.point, first.clear_configuration));

  // From there the tether goes on to the far edge of the same face: the wrap moves on instead
  // of finding its own contact again.
  ASSERT_FALSE(line_of_sight(site.map, first.point, behind));
  const GrazingContact second =
      find_grazing_contact(site.map, first.point, first.clear_configuration, behind, 1e-4, offset);
  EXPECT_NEAR(second.point.x(), kColumnFar + offset, 1e-9);
  EXPECT_NEAR(second.point.y(), kColumnPlusY + offset, 1e-9);
  EXPECT_TRUE(line_of_sight(site.map, second.point, behind));
}

TEST(ContactPlanner, ARouteEndingStraightBehindTheColumnWrapsItsTwoEdges) {
  const ReadmeSite& site = readme_site();
  for (const std::vector<Vec3>& path : {kBehindTheColumn, polyline(kBehindTheColumn)}) {
    const ContactPlan plan = plan_contacts(site.map, site.reel, path);
    ASSERT_EQ(plan.events.size(), 2U);
    EXPECT_EQ(plan.max_contact_count, 2U);
    const PlannedWaypoint& last = plan.waypoints.back();
    ASSERT_EQ(last.contact_count(), 2U);
    EXPECT_NEAR(last.stack[1].point.x(), kColumnNear - 0.002, 1e-9);
    EXPECT_NEAR(last.stack[2].point.x(), kColumnFar + 0.002, 1e-9);
    for (std::size_t n = 1; n < last.stack.size(); ++n) {
      EXPECT_NEAR(last.stack[n].point.y(), kColumnPlusY + 0.002, 1e-9);
      EXPECT_TRUE(line_of_sight(site.map, last.stack[n - 1].point, last.stack[n].point));
    }
    EXPECT_TRUE(line_of_sight(site.map, last.active().point, last.position));
  }
}

// Collinear and coplanar set-ups on the README site: the reel, a waypoint and an edge, a
// corner, a face plane or a voxel face in line. Moving the reel off the alignment, by 1 nm to
// 5 cm in any direction, changes the most contacts at once by at most one, and the planner
// never needs more than three here. (A tether that lies in a face plane of the column and is
// carried over that face's far edge is left out: its two sides differ by two contacts, over
// both edges or past the face, so no answer on the plane is within one of both.)
TEST(ContactPlanner, AlignedSetUpsPlanLikeTheirNeighbours) {
  const ReadmeSite& site = readme_site();
  const GridGeometry& grid = site.map.geometry();
  const double plane_y_plus = grid.origin.y() + 42 * grid.resolution;   // the +y face
  const double plane_y_minus = grid.origin.y() + 38 * grid.resolution;  // the -y face
  const double plane_top = grid.origin.z() + 31 * grid.resolution;      // the top face
  const Vec3 reel = site.reel;
  const Vec3 hover(0.8, 4.0, 1.0);
  // Where the line from the reel through an edge or corner of the column reaches x = 7.2.
  const auto behind = [&](const Vec3& corner) {
    return Vec3(reel + (7.2 - reel.x()) / (corner.x() - reel.x()) * (corner - reel));
  };
  const Vec3 behind_near_edge = behind(Vec3(kColumnNear, kColumnPlusY, 1.45));
  const Vec3 behind_far_edge = behind(Vec3(kColumnFar, kColumnPlusY, 1.45));
  const Vec3 behind_top_corner = behind(Vec3(kColumnNear, kColumnPlusY, 3.0));
  struct SetUp {
    const char* name;
    Vec3 reel;
    std::vector<Vec3> corners;
  };
  const SetUp set_ups[] = {
      {"behind on the reel-column line", reel, kBehindTheColumn},
      {"behind on the line, from high to low",
       reel,
       {hover, Vec3(5, 5, 3.3), Vec3(6, 5.2, 3.3), Vec3(7.2, 5, 3.3), Vec3(7.2, 4.0, 0.35)}},
      {"behind on the line, round the -y side",
       reel,
       {hover, Vec3(5, 3.2, 2.4), Vec3(6, 3.0, 2.4), Vec3(7.2, 3.2, 2.4), Vec3(7.2, 4.0, 1.45)}},
      {"behind the near edge",
       reel,
       {hover, Vec3(5, 5, 1.45), Vec3(7.2, 5, 1.45), behind_near_edge, Vec3(7.2, 4.0, 1.45)}},
      {"behind the far edge",
       reel,
       {hover, Vec3(5, 5, 1.45), Vec3(7.2, 5, 1.45), behind_far_edge, Vec3(7.2, 4.0, 1.45)}},
      {"behind the top corner",
       reel,
       {hover, Vec3(5, 5, 3.5), Vec3(7.2, 5, 3.5), behind_top_corner, Vec3(7.2, 4.0, 3.0)}},
      {"along the +y face plane",
       Vec3(0.8, plane_y_plus, 0.45),
       {Vec3(0.8, plane_y_plus, 1.0), Vec3(5, 5, 1.45), Vec3(7.2, 5, 1.45),
        Vec3(7.2, plane_y_plus, 1.45), Vec3(9, plane_y_plus, 1.45)}},
      {"along the -y face plane",
       Vec3(0.8, plane_y_minus, 0.45),
       {Vec3(0.8, plane_y_minus, 1.0), Vec3(5, 3, 1.45), Vec3(7.2, 3, 1.45),
        Vec3(7.2, plane_y_minus, 1.45), Vec3(9, plane_y_minus, 1.45)}},
      {"over the top on the mid plane",
       reel,
       {hover, Vec3(5, 4.0, 3.5), Vec3(7.2, 4.0, 3.5), Vec3(7.2, 4.0, 1.45)}},
      {"up and down straight behind",
       reel,
       {hover, Vec3(5, 5, 1.45), Vec3(7.2, 5, 1.45), Vec3(7.2, 4.0, 1.45), Vec3(7.2, 4.0, 3.5),
        Vec3(7.2, 4.0, 0.5)}},
      {"the reel at the top face's height",
       Vec3(0.8, 4.0, plane_top),
       {Vec3(0.8, 4.0, 3.5), Vec3(5, 5, plane_top), Vec3(7.2, 5, plane_top),
        Vec3(7.2, 4.0, plane_top), Vec3(7.2, 4.0, 2.0)}},
  };
  Rng rng = make_rng(20240611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double log_low = std::log(1e-9);
  const double log_high = std::log(0.05);
  ContactPlannerConfig config;
  config.max_contacts = 100;  // so that a runaway shows as a count
  const auto most_contacts = [&](const Vec3& from, const std::vector<Vec3>& path) {
    try {
      return plan_contacts(site.map, from, path, config).max_contact_count;
    } catch (const InfeasibleError& error) {
      ADD_FAILURE() << "reel " << from.transpose() << ": " << error.what();
      return std::size_t{101};
    }
  };
  for (const SetUp& set_up : set_ups) {
    for (const std::vector<Vec3>& path : {set_up.corners, polyline(set_up.corners)}) {
      SCOPED_TRACE(testing::Message() << set_up.name << ", " << path.size() << " waypoints");
      const std::size_t aligned = most_contacts(set_up.reel, path);
      EXPECT_LE(aligned, 3U);
      for (int trial = 0; trial < 36; ++trial) {
        // Each axis both ways, then random directions.
        Vec3 direction = Vec3::Unit(trial % 3) * (trial % 6 < 3 ? 1.0 : -1.0);
        if (trial >= 12) direction = Vec3(normal(rng), normal(rng), normal(rng)).normalized();
        const double distance = std::exp(log_low + unit(rng) * (log_high - log_low));
        const Vec3 moved = set_up.reel + distance * direction;
        const std::size_t count = most_contacts(moved, path);
        EXPECT_LE(count, 3U) << "reel moved " << distance << " m along " << direction.transpose();
        EXPECT_LE(std::abs(static_cast<int>(count) - static_cast<int>(aligned)), 1)
            << "reel moved " << distance << " m along " << direction.transpose() << ": " << count
            << " contacts, " << aligned << " on the alignment";
      }
    }
  }
}

TEST(ObstacleInTriangle, IgnoresOnlyWhatLiesWithinTheMarginOfACorner) {
  const IrosColumn& column = iros_column();
  // A contact 2 mm off the shaft's edge, and a triangle that opens away from the shaft.
  const Vec3 contact(kShaftLow - 0.002, kShaftLow - 0.002, 1.0);
  const Vec3 reel = column.reel;
  const Vec3 away(2.85, 1.0, 1.3);
  EXPECT_FALSE(obstacle_in_triangle(column.map, reel, contact, away));
  // One that opens into the shaft's corner: the shaft is in it, margin or not.
  const Vec3 behind(2.85, 1.65, 1.3);
  EXPECT_TRUE(obstacle_in_triangle(column.map, reel, contact, behind));
  EXPECT_TRUE(obstacle_in_triangle(column.map, reel, contact, behind, 0.01));
  // A corner 1 mm inside the shaft: only the margin keeps it from counting.
  const Vec3 inside(kShaftLow + 0.001, kShaftLow + 0.001, 1.0);
  EXPECT_TRUE(obstacle_in_triangle(column.map, reel, inside, away));
  EXPECT_FALSE(obstacle_in_triangle(column.map, reel, inside, away, 0.01));
  EXPECT_THROW(obstacle_in_triangle(column.map, reel, Vec3::Constant(std::nan("")), away),
               std::invalid_argument);
}

}  // namespace
}  // namespace tava
