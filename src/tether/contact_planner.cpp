#include "tava/tether/contact_planner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "tava/core/error.hpp"
#include "tava/core/point_text.hpp"
#include "tava/map/ray_cast.hpp"
#include "tava/tether/contact_edge.hpp"
#include "tava/tether/wrap_margin.hpp"
#include "tether/triangle_voxels.hpp"

namespace tava {
namespace {

// Between two line-of-sight samples of a sweep the far end moves at most this many voxels, so
// every point of the tether moves less than that: a sweep finds the first obstacle the tether
// meets unless that obstacle is thinner than this at the tether.
constexpr double kSweepStepVoxels = 0.25;

// A free tether's nearest point this close to a face plane of the cube (relative to the cube's
// size and place) lies on that face: far above the rounding of nearest_segment_box, far below
// any offset.
constexpr double kOnFace = 1e-9;

// Contacts lie on a lattice of this pitch, metres: two steps of the min-risk search that wrap
// the same edge at points closer than this find the same point, so the search can share one
// label between them and the planned path's own contact is that label's, to the bit.
constexpr double kContactLattice = 1e-4;

Vec3 snapped_to_contact_lattice(const Vec3& point) {
  return (point / kContactLattice).array().round().matrix() * kContactLattice;
}

// The contact for a tether grazing the cube [box_min, box_max]: the cube's point nearest the
// last free tether, moved `offset` out of every face that the tether passed outside of or
// touched, so it lies in free space beside the cube. Touching counts because a line of sight
// that meets the cube only at an edge, a corner or a max face is clear: the last free tether
// may pass exactly through the edge it wraps (a sweep sample can land there when the reel and
// the waypoints lie on voxel faces), and a contact left on that edge would not see past its
// own cube, so the wrap would find the same contact again and again. When that point is not
// free or the anchor does not see it (a concave corner of several voxels), the tether's own
// point nearest the cube is used instead: it is free because that tether was. Either is
// rounded onto the contact lattice where it stays free and seen; the rare point that does
// not is kept as it is.
Vec3 place_contact(const VoxelMap& map, const Vec3& anchor,
                   const detail::SegmentBoxNearest& nearest, const Vec3& box_min,
                   const Vec3& box_max, double offset) {
  Vec3 contact = nearest.box_point;
  for (int axis = 0; axis < 3; ++axis) {
    const double hair = kOnFace * (box_max[axis] - box_min[axis] + std::abs(box_min[axis]));
    // Compared with the tether's point, not the box point, which is clamped onto the cube.
    if (nearest.segment_point[axis] <= box_min[axis] + hair) {
      contact[axis] = box_min[axis] - offset;
    } else if (nearest.segment_point[axis] >= box_max[axis] - hair) {
      contact[axis] = box_max[axis] + offset;
    }
  }
  for (const Vec3& candidate : {contact, nearest.segment_point}) {
    Vec3 on_lattice = snapped_to_contact_lattice(candidate);
    if (!map.occupied_at(on_lattice) && line_of_sight(map, anchor, on_lattice)) {
      return on_lattice;
    }
  }
  return nearest.segment_point;
}

void check_config(const ContactPlannerConfig& config, double resolution) {
  if (!(config.graze_tolerance > 0.0)) {
    throw std::invalid_argument("plan_contacts: graze_tolerance must be positive");
  }
  if (!(config.contact_offset >= 0.0 && config.contact_offset < 0.5 * resolution)) {
    throw std::invalid_argument(
        "plan_contacts: contact_offset must be at least 0 and less than half a voxel");
  }
  if (config.max_contacts < 0) {
    throw std::invalid_argument("plan_contacts: max_contacts must not be negative");
  }
  if (std::isnan(config.max_tether_length) || std::isnan(config.relax_margin)) {
    throw std::invalid_argument(
        "plan_contacts: max_tether_length and relax_margin must be numbers");
  }
}

const std::string& object_name(const VoxelMap& map, ObjectId id) {
  static const std::string kUnnamed = "an unnamed obstacle";
  return id >= 1 && id <= map.object_count() ? map.object(id).name : kUnnamed;
}

// Planning state along the path: the stack, and what the plan records.
class Planner {
 public:
  Planner(const VoxelMap& map, const Vec3& reel, const ContactPlannerConfig& config)
      : map_(map), config_(config), stack_(reel) {}

  void visit(std::size_t index, const Vec3& previous, const Vec3& waypoint) {
    relax(index, waypoint);
    wrap(index, previous, waypoint);
    record(index, waypoint);
  }

  ContactPlan take_plan() { return std::move(plan_); }

 private:
  // Pops the active contact while the anchor below it sees the waypoint and no obstacle lies
  // in the triangle the tether sweeps as it straightens.
  void relax(std::size_t index, const Vec3& waypoint) {
    while (const ContactPoint* last = stack_.previous()) {
      const ContactPoint& active = stack_.active();
      if (!line_of_sight(map_, last->point, waypoint) ||
          obstacle_in_triangle(map_, last->point, active.point, waypoint, config_.relax_margin)) {
        return;
      }
      const ContactEvent event{ContactEvent::Kind::kPop, index, active.point, active.object,
                               stack_.contact_count() - 1};
      stack_.pop();
      plan_.events.push_back(event);
    }
  }

  // Pushes contacts while the active anchor does not see the waypoint: the tether wraps an
  // obstacle as the UAV flies from `previous` to the waypoint, perhaps more than once.
  void wrap(std::size_t index, const Vec3& previous, const Vec3& waypoint) {
    Vec3 clear_end = previous;
    while (!line_of_sight(map_, stack_.active().point, waypoint)) {
      if (stack_.contact_count() >= static_cast<std::size_t>(config_.max_contacts)) {
        throw InfeasibleError(
            fmt::format("waypoint {}: the tether would need more than {} contacts", index,
                        config_.max_contacts));
      }
      if (!line_of_sight(map_, stack_.active().point, clear_end)) {
        // Only after a wrap whose contact does not see where it formed: a corner of the map
        // too tight for the tether to be placed in.
        throw InfeasibleError(fmt::format(
            "waypoint {}: the tether cannot be placed around {} near {}", index,
            object_name(map_, stack_.active().object), describe_point(stack_.active().point)));
      }
      const GrazingContact contact =
          find_grazing_contact(map_, stack_.active().point, clear_end, waypoint,
                               config_.graze_tolerance, config_.contact_offset);
      if (contact.object == kFreeSpace || contact.object > map_.object_count() ||
          !map_.object(contact.object).tether_contact_allowed) {
        throw InfeasibleError(fmt::format(
            "waypoint {}: the tether would wrap '{}' at {}, which does not allow tether contact",
            index, object_name(map_, contact.object), describe_point(contact.point)));
      }
      check_clearance(index, stack_.active().point, contact.point, true);
      if (!clear_of_edge_ends(map_, {contact.point, contact.object}, config_.edge_end_margin)) {
        throw InfeasibleError(fmt::format(
            "waypoint {}: the tether would wrap '{}' at {}, within {} m of a corner or an edge's "
            "end, where it slips off or round the corner (uav.edge_end_margin)",
            index, object_name(map_, contact.object), describe_point(contact.point),
            config_.edge_end_margin));
      }
      if (config_.edge_end_margin > 0.0 &&
          wraps_round_corner(map_, stack_.active(), {contact.point, contact.object})) {
        throw InfeasibleError(fmt::format(
            "waypoint {}: the tether would wrap '{}' at {} on an edge that meets the edge of its "
            "contact at {} in a corner, where a taut tether slides to the corner "
            "(uav.edge_end_margin)",
            index, object_name(map_, contact.object), describe_point(contact.point),
            describe_point(stack_.active().point)));
      }
      if (!config_.level_edge_contacts && on_level_edge(map_, {contact.point, contact.object})) {
        throw InfeasibleError(fmt::format(
            "waypoint {}: the tether would wrap '{}' at {}, on a level edge, where it slides "
            "along the edge with the UAV and off its end (uav.level_edge_contacts)",
            index, object_name(map_, contact.object), describe_point(contact.point)));
      }
      stack_.push(contact.point, contact.object);
      plan_.events.push_back({ContactEvent::Kind::kPush, index, contact.point, contact.object,
                              stack_.contact_count()});
      plan_.max_contact_count = std::max(plan_.max_contact_count, stack_.contact_count());
      clear_end = contact.clear_configuration;
    }
  }

  void record(std::size_t index, const Vec3& waypoint) {
    PlannedWaypoint planned;
    planned.position = waypoint;
    planned.stack = stack_.entries();
    planned.static_length = stack_.static_length();
    planned.effective_length = (waypoint - stack_.active().point).norm();
    check_clearance(index, stack_.active().point, waypoint, false);
    check_wrap_margin(index, waypoint);
    const double total = planned.static_length + planned.effective_length;
    if (total > config_.max_tether_length) {
      throw InfeasibleError(fmt::format(
          "waypoint {}: the tether would need {:.2f} m ({:.2f} m to the active anchor and "
          "{:.2f} m from it to the UAV), the reel holds {:.2f} m",
          index, total, planned.static_length, planned.effective_length,
          config_.max_tether_length));
    }
    plan_.waypoints.push_back(std::move(planned));
  }

  // The planner's margin (ContactPlannerConfig::clearance) on one tether segment.
  void check_clearance(std::size_t index, const Vec3& anchor, const Vec3& end,
                       bool end_is_anchor) const {
    if (config_.clearance == nullptr) return;
    const ObjectId object = config_.clearance->violated_by(anchor, end, end_is_anchor);
    if (object == kFreeSpace) return;
    throw InfeasibleError(fmt::format(
        "waypoint {}: the tether from {} passes within {} m of '{}', which does not allow "
        "tether contact",
        index, describe_point(anchor), config_.clearance->margin(), object_name(map_, object)));
  }

  // ContactPlannerConfig::wrap_margin on the free segment to the waypoint.
  void check_wrap_margin(std::size_t index, const Vec3& waypoint) const {
    if (config_.wrap_margin == nullptr) return;
    const std::optional<WanderContact> edge =
        config_.wrap_margin->violated_by(stack_.active().point, waypoint);
    if (!edge) return;
    throw InfeasibleError(
        fmt::format("waypoint {}: {}", index, config_.wrap_margin->describe(*edge)));
  }

  const VoxelMap& map_;
  const ContactPlannerConfig& config_;
  ContactStack stack_;
  ContactPlan plan_;
};

}  // namespace

bool obstacle_in_triangle(const VoxelMap& map, const Vec3& a, const Vec3& b, const Vec3& c,
                          double margin) {
  if (!a.allFinite() || !b.allFinite() || !c.allFinite() || std::isnan(margin)) {
    throw std::invalid_argument("obstacle_in_triangle: corners and margin must be finite");
  }
  const ObjectId* voxels = map.voxels().data();
  return detail::find_voxel_overlapping_triangle(
      map.geometry(), a, b, c, margin,
      [voxels](std::size_t index) { return voxels[index] != kFreeSpace; },
      [](const Index3&) { return true; });
}

GrazingContact find_grazing_contact(const VoxelMap& map, const Vec3& anchor, const Vec3& clear_end,
                                    const Vec3& blocked_end, double tolerance, double offset) {
  if (!anchor.allFinite() || !clear_end.allFinite() || !blocked_end.allFinite()) {
    throw std::invalid_argument("find_grazing_contact: the points must be finite");
  }
  const double resolution = map.geometry().resolution;
  if (!(tolerance > 0.0) || !(offset >= 0.0 && offset < 0.5 * resolution)) {
    throw std::invalid_argument(
        "find_grazing_contact: tolerance must be positive, offset in [0, half a voxel)");
  }
  if (!line_of_sight(map, anchor, clear_end)) {
    throw std::invalid_argument("find_grazing_contact: the anchor does not see clear_end");
  }
  if (line_of_sight(map, anchor, blocked_end)) {
    throw std::invalid_argument("find_grazing_contact: the anchor sees blocked_end");
  }
  const Vec3 motion = blocked_end - clear_end;
  const double length = motion.norm();
  const auto far_end = [&](double t) { return Vec3(clear_end + t * motion); };

  // Sweep for the first blocked sample, then bisect between it and the free one before it.
  const int steps =
      std::max(1, static_cast<int>(std::ceil(length / (kSweepStepVoxels * resolution))));
  double free_t = 0.0;
  double blocked_t = 1.0;
  for (int step = 1; step < steps; ++step) {
    const double t = static_cast<double>(step) / steps;
    if (!line_of_sight(map, anchor, far_end(t))) {
      blocked_t = t;
      break;
    }
    free_t = t;
  }
  while ((blocked_t - free_t) * length > tolerance) {
    const double middle = 0.5 * (free_t + blocked_t);
    if (line_of_sight(map, anchor, far_end(middle))) {
      free_t = middle;
    } else {
      blocked_t = middle;
    }
  }
  const Vec3 clear_configuration = far_end(free_t);
  const LineOfSight blocked = line_of_sight(map, anchor, far_end(blocked_t));

  // The voxel the tether first enters is the one it grazes; the contact is that cube's point
  // nearest the last free tether (docs/architecture.md, "Where a contact lies").
  const GridGeometry& grid = map.geometry();
  const Vec3 box_min = grid.origin + blocked.blocker.voxel.cast<double>() * resolution;
  const Vec3 box_max = box_min + Vec3::Constant(resolution);
  const detail::SegmentBoxNearest nearest =
      detail::nearest_segment_box(anchor, clear_configuration, box_min, box_max);
  return {place_contact(map, anchor, nearest, box_min, box_max, offset), blocked.blocker.object,
          clear_configuration};
}

ContactPlanAttempt try_plan_contacts(const VoxelMap& map, const Vec3& reel,
                                     const std::vector<Vec3>& path,
                                     const ContactPlannerConfig& config) {
  check_config(config, map.geometry().resolution);
  if (path.empty()) {
    throw std::invalid_argument("plan_contacts: the path has no waypoints");
  }
  if (!reel.allFinite()) {
    throw std::invalid_argument("plan_contacts: the reel must be finite");
  }
  if (map.occupied_at(reel)) {
    throw std::invalid_argument("plan_contacts: the reel lies in an occupied voxel");
  }
  for (std::size_t index = 0; index < path.size(); ++index) {
    if (!path[index].allFinite()) {
      throw std::invalid_argument(fmt::format("plan_contacts: waypoint {} is not finite", index));
    }
    if (map.occupied_at(path[index])) {
      throw std::invalid_argument(
          fmt::format("plan_contacts: waypoint {} lies in an occupied voxel", index));
    }
  }
  if (const LineOfSight takeoff = line_of_sight(map, reel, path.front()); !takeoff) {
    throw std::invalid_argument(fmt::format(
        "plan_contacts: the reel does not see waypoint 0 (the UAV takes off from the reel "
        "straight to it, through '{}')",
        object_name(map, takeoff.blocker.object)));
  }
  Planner planner(map, reel, config);
  ContactPlanAttempt attempt;
  Vec3 previous = reel;  // the UAV takes off from the reel, which sees waypoint 0
  for (std::size_t index = 0; index < path.size(); ++index) {
    try {
      planner.visit(index, previous, path[index]);
    } catch (const InfeasibleError& error) {
      // The planner throws before it records the waypoint, so its plan ends just before it.
      attempt.failure = ContactPlanFailure{index, error.what()};
      break;
    }
    previous = path[index];
  }
  attempt.plan = planner.take_plan();
  return attempt;
}

ContactPlan plan_contacts(const VoxelMap& map, const Vec3& reel, const std::vector<Vec3>& path,
                          const ContactPlannerConfig& config) {
  ContactPlanAttempt attempt = try_plan_contacts(map, reel, path, config);
  if (attempt.failure) throw InfeasibleError(attempt.failure->message);
  return std::move(attempt.plan);
}

}  // namespace tava
