#include "tava/render/mission_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "render/picture_helpers.hpp"
#include "tava/render/svg.hpp"

namespace tava {
namespace {

constexpr double kFigureMargin = 40.0;
constexpr double kFigureTitleHeight = 30.0;       // the figure's title
constexpr double kFigurePanelTitleHeight = 26.0;  // each panel's caption, above it
constexpr double kScaleBarOffset = 22.0;          // from a panel's bottom edge to its scale bar
constexpr double kScaleBarRoom = 44.0;            // below each panel, for its scale bar
constexpr double kLegendGap = 25.0;               // between the panels and the legend
constexpr double kLegendWidth = 250.0;            // the legend, right of the panels
constexpr double kLegendHeaderHeight = 24.0;
constexpr double kLegendRowHeight = 20.0;
constexpr double kLegendSectionGap = 14.0;
constexpr double kLegendKeyWidth = 28.0;  // the drawn sample left of each legend label

// An object is the floor when it fills at least this share of the map's bottom layer: drawn
// from above it would paint the whole top view. A mask layer this full is the floor's (or a
// ceiling's) inflation band, for the same reason.
constexpr double kFloorCoverage = 0.9;
// A voxel centre this close (in layers) to the side view slab's edge counts as inside it, so
// that rounding does not drop a layer whose centre lies on the edge.
constexpr double kLayerTolerance = 1e-9;
// Contacts closer than this (metres) are one contact, drawn once.
constexpr double kContactMergeDistance = 1e-3;

constexpr double kWaypointRadius = 2.5;
constexpr double kContactRadius = 5.5;  // centre to corner of the diamond
constexpr double kTaskOuterRadius = 8.0;
constexpr double kTaskInnerRadius = 3.4;
constexpr double kViewpointLength = 15.0;    // apex to base of the camera's wedge
constexpr double kViewpointHalfWidth = 7.0;  // half the wedge's base
constexpr double kReelRadius = 4.5;
constexpr double kTaskNameFontSize = 13.0;
constexpr double kTaskNameGap = 10.0;  // from the task's centre to its name's near edge, across
constexpr double kTaskNameRise = 9.0;  // from the task's centre to its name's baseline, up or down
// A task name's box on the page, estimated from its length: bold sans-serif letters average
// this share of the font size across; above and below the baseline these shares.
constexpr double kTaskNameLetterWidth = 0.62;
constexpr double kTaskNameAscent = 0.8;
constexpr double kTaskNameDescent = 0.25;
constexpr double kTrajectoryOpacity = 0.45;
constexpr double kInflatedOpacity = 0.45;
const Rgb kInflatedColour = {120, 170, 230};
const std::string kTaskColour = "#d00000";
// One colour per leg, cycled; chosen to stand apart from each other and from grey obstacles.
constexpr std::array<const char*, 8> kLegColours = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                                    "#ff7f0e", "#17becf", "#e377c2", "#8c564b"};

const char* leg_colour(std::size_t leg) { return kLegColours[leg % kLegColours.size()]; }

// A world-to-panel map: world coordinate `u_axis` to the right, `v_axis` up the page, in the
// panel's own pixels (its group is translated to its place on the page).
struct PanelProjection {
  int u_axis = 0;
  int v_axis = 1;
  double u_min = 0.0;
  double v_max = 0.0;
  double scale = 1.0;  // pixels per metre

  double px(const Vec3& point) const { return (point[u_axis] - u_min) * scale; }
  double py(const Vec3& point) const { return (v_max - point[v_axis]) * scale; }
};

struct Panel {
  std::string css_class;  // "top-view" or "side-view"
  std::string caption;
  PanelProjection projection;
  double left = 0.0;  // page position of the panel's top-left corner
  double top = 0.0;
  double width = 0.0;
  double height = 0.0;
};

std::string page_point(const PanelProjection& projection, const Vec3& point) {
  return fmt::format("{:.2f},{:.2f}", projection.px(point), projection.py(point));
}

std::string polyline_points(const PanelProjection& projection, const std::vector<Vec3>& path) {
  std::string points;
  for (const Vec3& point : path) {
    if (!points.empty()) points += ' ';
    points += page_point(projection, point);
  }
  return points;
}

void polyline(SvgDocument& svg, const std::string& css_class, const std::string& points,
              const std::string& stroke, double stroke_width, const std::string& extra = "") {
  svg.raw(fmt::format(
      R"(<polyline class="{}" points="{}" fill="none" stroke="{}" stroke-width="{:.2f}" )"
      R"(stroke-linejoin="round" stroke-linecap="round" {}/>)",
      css_class, points, stroke, stroke_width, extra));
}

// A polygon around (x, y) whose k-th corner lies radii[k] from the centre, the first straight
// up the page and the rest evenly spaced clockwise.
std::string radial_polygon(double x, double y, const std::vector<double>& radii) {
  std::string points;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double angle =
        2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(radii.size());
    points += fmt::format("{:.2f},{:.2f} ", x + radii[k] * std::sin(angle),
                          y - radii[k] * std::cos(angle));
  }
  return points;
}

void draw_contact(SvgDocument& svg, double x, double y, const std::string& fill) {
  svg.polygon(radial_polygon(x, y, std::vector<double>(4, kContactRadius)), fill,
              R"(class="contact" stroke="black" stroke-width="1.3")");
}

void draw_task(SvgDocument& svg, double x, double y) {
  std::vector<double> radii;
  for (int corner = 0; corner < 5; ++corner) {
    radii.push_back(kTaskOuterRadius);
    radii.push_back(kTaskInnerRadius);
  }
  svg.polygon(radial_polygon(x, y, radii), kTaskColour,
              R"(class="task" stroke="black" stroke-width="0.8")");
}

// The camera as a wedge, apex at the viewpoint, opening toward what it looks at.
void draw_viewpoint(SvgDocument& svg, double x, double y, double toward_x, double toward_y,
                    const std::string& fill) {
  double dx = toward_x - x;
  double dy = toward_y - y;
  const double length = std::hypot(dx, dy);
  if (length > 1e-9) {
    dx /= length;
    dy /= length;
  } else {  // looking straight along the view's depth: open to the right
    dx = 1.0;
    dy = 0.0;
  }
  const double base_x = x + kViewpointLength * dx;
  const double base_y = y + kViewpointLength * dy;
  svg.polygon(fmt::format("{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}", x, y,
                          base_x - kViewpointHalfWidth * dy, base_y + kViewpointHalfWidth * dx,
                          base_x + kViewpointHalfWidth * dy, base_y - kViewpointHalfWidth * dx),
              fill, R"(class="viewpoint" stroke="black" stroke-width="1.2")");
}

void draw_reel(SvgDocument& svg, double x, double y) {
  svg.circle(x, y, kReelRadius, "black", R"(class="reel" stroke="white" stroke-width="1.2")");
}

// The trajectory's samples every `stride` metres of travel, with its first and last sample.
std::vector<Vec3> decimate_by_travel(const std::vector<Vec3>& path, double stride) {
  if (path.size() <= 2) return path;
  std::vector<Vec3> kept = {path.front()};
  double travel = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    travel += (path[i] - path[i - 1]).norm();
    if (travel >= stride || i + 1 == path.size()) {
      kept.push_back(path[i]);
      travel = 0.0;
    }
  }
  return kept;
}

struct Contact {
  Vec3 point;
  std::size_t leg;  // the first leg that lists it, for its colour
};

std::vector<Contact> distinct_contacts(const std::vector<MissionLeg>& legs) {
  std::vector<Contact> contacts;
  for (std::size_t leg = 0; leg < legs.size(); ++leg) {
    for (const Vec3& point : legs[leg].contacts) {
      const bool seen = std::any_of(contacts.begin(), contacts.end(), [&](const Contact& other) {
        return (other.point - point).norm() <= kContactMergeDistance;
      });
      if (!seen) contacts.push_back({point, leg});
    }
  }
  return contacts;
}

void check_finite(const Vec3& point, const std::string& what) {
  if (!point.allFinite()) {
    throw std::invalid_argument(fmt::format("mission figure: {} is not finite", what));
  }
}

void check_input(const MissionFigureInput& input, const MissionFigureConfig& config) {
  if (input.map == nullptr) throw std::invalid_argument("mission figure: no map");
  const GridGeometry& geometry = input.map->geometry();
  if (geometry.dims.minCoeff() <= 0 || !(geometry.resolution > 0.0)) {
    throw std::invalid_argument("mission figure: the map is empty");
  }
  if (input.inflated != nullptr) {
    const GridGeometry& mask = input.inflated->geometry;
    if (mask.dims != geometry.dims || mask.resolution != geometry.resolution ||
        mask.origin != geometry.origin ||
        input.inflated->blocked.size() != geometry.voxel_count()) {
      throw std::invalid_argument("mission figure: the inflated mask is not on the map's grid");
    }
  }
  if (!(config.panel_width_pixels > 0.0 && std::isfinite(config.panel_width_pixels)) ||
      !(config.side_view_height_ratio > 0.0 && std::isfinite(config.side_view_height_ratio)) ||
      !(config.trajectory_stride >= 0.0 && std::isfinite(config.trajectory_stride)) ||
      !(config.side_view_slab_margin >= 0.0 && std::isfinite(config.side_view_slab_margin))) {
    throw std::invalid_argument(
        "mission figure: panel width and side view ratio must be positive, the trajectory "
        "stride and the side view's slab margin not negative");
  }
  check_finite(input.reel, "the reel");
  for (const MissionLeg& leg : input.legs) {
    for (const auto* points : {&leg.waypoints, &leg.contacts, &leg.trajectory, &leg.tether}) {
      for (const Vec3& point : *points) {
        check_finite(point, fmt::format("a point of leg '{}'", leg.label));
      }
    }
    if (leg.has_viewpoint) {
      check_finite(leg.viewpoint, fmt::format("the viewpoint of leg '{}'", leg.label));
      check_finite(leg.task_point, fmt::format("the task point of leg '{}'", leg.label));
    }
  }
}

// The y-layers of the map that the side view shows (see the header), and the y-range they were
// chosen for, cut to the map.
struct DepthSlab {
  int first = 0;  // the first and last layer j shown, first <= last
  int last = 0;
  double low = 0.0;  // metres
  double high = 0.0;
};

DepthSlab side_view_slab(const MissionFigureInput& input, const MissionFigureConfig& config) {
  const GridGeometry& geometry = input.map->geometry();
  const double map_low = geometry.origin.y();
  const double map_high = geometry.max_corner().y();
  const int layers = geometry.dims.y();
  if (input.legs.empty()) return {0, layers - 1, map_low, map_high};
  double low = input.reel.y();
  double high = input.reel.y();
  const auto extend = [&](const Vec3& point) {
    low = std::min(low, point.y());
    high = std::max(high, point.y());
  };
  for (const MissionLeg& leg : input.legs) {
    for (const auto* points : {&leg.waypoints, &leg.contacts, &leg.trajectory, &leg.tether}) {
      for (const Vec3& point : *points) extend(point);
    }
    if (leg.has_viewpoint) {
      extend(leg.viewpoint);
      extend(leg.task_point);
    }
  }
  low = std::clamp(low - config.side_view_slab_margin, map_low, map_high);
  high = std::clamp(high + config.side_view_slab_margin, map_low, map_high);
  // Layer j's centre is at map_low + (j + 0.5) * resolution; keep those within [low, high].
  const auto layer_coordinate = [&](double y) { return (y - map_low) / geometry.resolution - 0.5; };
  int first = static_cast<int>(std::ceil(layer_coordinate(low) - kLayerTolerance));
  int last = static_cast<int>(std::floor(layer_coordinate(high) + kLayerTolerance));
  first = std::clamp(first, 0, layers - 1);
  last = std::clamp(last, 0, layers - 1);
  if (first > last) {  // a slab thinner than a layer, between two centres: the layer holding it
    first = last = std::clamp(
        static_cast<int>(std::floor(layer_coordinate(0.5 * (low + high)) + 0.5)), 0, layers - 1);
  }
  return {first, last, low, high};
}

// For each object id (index 0 is free space), whether it is the floor.
std::vector<bool> floor_objects(const VoxelMap& map) {
  const GridGeometry& geometry = map.geometry();
  std::vector<std::size_t> bottom_count(map.object_count() + 1, 0);
  for (int i = 0; i < geometry.dims.x(); ++i) {
    for (int j = 0; j < geometry.dims.y(); ++j) ++bottom_count[map.object_at(Index3(i, j, 0))];
  }
  const double layer = static_cast<double>(geometry.dims.x()) * geometry.dims.y();
  std::vector<bool> is_floor(bottom_count.size(), false);
  for (std::size_t id = 1; id < bottom_count.size(); ++id) {
    is_floor[id] = static_cast<double>(bottom_count[id]) >= kFloorCoverage * layer;
  }
  return is_floor;
}

// For each layer k of the mask, whether it is almost wholly blocked (a floor's band).
std::vector<bool> full_mask_layers(const InflatedMask& mask) {
  const GridGeometry& geometry = mask.geometry;
  std::vector<std::size_t> blocked(static_cast<std::size_t>(geometry.dims.z()), 0);
  for (std::size_t index = 0; index < mask.blocked.size(); ++index) {
    if (mask.blocked[index] != 0) ++blocked[static_cast<std::size_t>(index % blocked.size())];
  }
  const double layer = static_cast<double>(geometry.dims.x()) * geometry.dims.y();
  std::vector<bool> full(blocked.size());
  for (std::size_t k = 0; k < blocked.size(); ++k) {
    full[k] = static_cast<double>(blocked[k]) >= kFloorCoverage * layer;
  }
  return full;
}

using CellColour = std::function<std::optional<Rgb>(int, int)>;

// The grid's cells: (column, row) is (i, j) on the top view, (i, k) on the side view.
void draw_cells(SvgDocument& svg, const Panel& panel, const GridGeometry& geometry,
                const CellColour& colour_of) {
  const int rows = geometry.dims[panel.projection.v_axis];
  detail::draw_cell_runs(
      svg, {0.0, 0.0, geometry.resolution * panel.projection.scale, geometry.dims.x(), rows},
      colour_of);
}

// The map under the markings: the inflated band, then the obstacles over it. On the top view a
// column shows its highest occupied voxel, lighter the higher, skipping the floor; on the side
// view a column along y, within the slab, shows its occupied voxel nearest the viewer (lowest
// y), lighter the nearer, floor included.
void draw_map(SvgDocument& svg, const Panel& panel, const MissionFigureInput& input,
              const std::vector<bool>& is_floor, const DepthSlab& slab) {
  const VoxelMap& map = *input.map;
  const GridGeometry& geometry = map.geometry();
  const bool top_view = panel.projection.v_axis == 1;
  const int depth = top_view ? geometry.dims.z() : slab.last - slab.first + 1;
  const double depth_span = std::max(depth - 1, 1);
  // The voxel at a column's step `d` from the viewer (top: from the highest layer down; side:
  // from the slab's near face back).
  const auto voxel_at = [&](int column, int row, int d) {
    return top_view ? Index3(column, row, depth - 1 - d) : Index3(column, slab.first + d, row);
  };
  if (input.inflated != nullptr) {
    const InflatedMask& mask = *input.inflated;
    const std::vector<bool> full_layer =
        top_view ? full_mask_layers(mask) : std::vector<bool>(geometry.dims.z(), false);
    // Group opacity, not fill opacity: the cells' seam overlaps would show as darker lines.
    svg.raw(fmt::format(R"(<g class="inflated" opacity="{:.2f}">)", kInflatedOpacity));
    draw_cells(svg, panel, geometry, [&](int column, int row) -> std::optional<Rgb> {
      for (int d = 0; d < depth; ++d) {
        const Index3 voxel = voxel_at(column, row, d);
        const std::size_t index = geometry.index(voxel);
        if (mask.blocked[index] != 0 && !map.occupied(index) && !full_layer[voxel.z()]) {
          return kInflatedColour;
        }
      }
      return std::nullopt;
    });
    svg.raw("</g>");
  }
  draw_cells(svg, panel, geometry, [&](int column, int row) -> std::optional<Rgb> {
    for (int d = 0; d < depth; ++d) {
      const ObjectId id = map.object_at(voxel_at(column, row, d));
      // Top view: the floor would paint everything (see kFloorCoverage).
      if (id == kFreeSpace || (top_view && is_floor[id])) continue;
      return detail::shade(map.object(id).colour, 0.7 + 0.5 * (1.0 - d / depth_span));
    }
    return std::nullopt;
  });
  svg.rect(0.0, 0.0, panel.width, panel.height, "none",
           R"(class="panel-frame" stroke="black" stroke-width="1")");
}

// A box on the page.
struct PageBox {
  double left = 0.0;
  double top = 0.0;
  double right = 0.0;
  double bottom = 0.0;

  bool overlaps(const PageBox& other) const {
    return left < other.right && other.left < right && top < other.bottom && other.top < bottom;
  }
  bool within(double width, double height) const {
    return left >= 0.0 && top >= 0.0 && right <= width && bottom <= height;
  }
};

struct TaskMark {
  double x = 0.0;  // the task's centre, panel pixels
  double y = 0.0;
  std::string name;
};

// Where each task's name goes (its baseline's left end): beside its star, in the first place
// (see below) where it overlaps no star and no name placed before and stays in the panel;
// failing all, above right of its star.
std::vector<std::array<double, 2>> place_task_names(const std::vector<TaskMark>& tasks,
                                                    double panel_width, double panel_height) {
  constexpr double kAscent = kTaskNameAscent * kTaskNameFontSize;
  constexpr double kDescent = kTaskNameDescent * kTaskNameFontSize;
  std::vector<PageBox> taken;
  taken.reserve(2 * tasks.size());  // the stars, then the names placed
  for (const TaskMark& task : tasks) {
    taken.push_back({task.x - kTaskOuterRadius, task.y - kTaskOuterRadius,
                     task.x + kTaskOuterRadius, task.y + kTaskOuterRadius});
  }
  const auto box_at = [&](double x, double baseline, double width) {
    return PageBox{x, baseline - kAscent, x + width, baseline + kDescent};
  };
  const auto clear = [&](const PageBox& box) {
    return std::none_of(taken.begin(), taken.end(),
                        [&](const PageBox& other) { return box.overlaps(other); });
  };
  std::vector<std::array<double, 2>> anchors;
  for (const TaskMark& task : tasks) {
    const double width =
        kTaskNameLetterWidth * kTaskNameFontSize * static_cast<double>(task.name.size());
    const double right = task.x + kTaskNameGap;
    const double left = task.x - kTaskNameGap - width;
    const double above = task.y - kTaskNameRise;
    const double below = task.y + kTaskNameRise + kAscent;
    // Tried in order: above right, below right, above left, below left, then the same a line
    // further out each time, up to as many lines as there are tasks.
    std::optional<std::array<double, 2>> anchor;
    for (std::size_t line = 0; line <= tasks.size() && !anchor; ++line) {
      const double shift = static_cast<double>(line) * (kAscent + kDescent);
      for (const std::array<double, 2> candidate : {std::array{right, above - shift},
                                                    {right, below + shift},
                                                    {left, above - shift},
                                                    {left, below + shift}}) {
        const PageBox box = box_at(candidate[0], candidate[1], width);
        if (clear(box) && box.within(panel_width, panel_height)) {
          anchor = candidate;
          break;
        }
      }
    }
    if (!anchor) anchor = {right, above};  // nowhere clear: the usual place
    taken.push_back(box_at((*anchor)[0], (*anchor)[1], width));
    anchors.push_back(*anchor);
  }
  return anchors;
}

void draw_legs(SvgDocument& svg, const Panel& panel, const MissionFigureInput& input,
               const MissionFigureConfig& config) {
  const PanelProjection& projection = panel.projection;
  for (std::size_t leg = 0; leg < input.legs.size(); ++leg) {
    const std::vector<Vec3> flown =
        decimate_by_travel(input.legs[leg].trajectory, config.trajectory_stride);
    if (!flown.empty()) {
      polyline(svg, "trajectory", polyline_points(projection, flown), leg_colour(leg), 1.0,
               fmt::format(R"(stroke-opacity="{:.2f}")", kTrajectoryOpacity));
    }
  }
  for (std::size_t leg = 0; leg < input.legs.size(); ++leg) {
    const std::vector<Vec3>& tether = input.legs[leg].tether;
    if (!tether.empty()) {
      polyline(svg, "tether", polyline_points(projection, tether), leg_colour(leg), 1.6,
               R"(stroke-dasharray="7 4")");
    }
  }
  for (std::size_t leg = 0; leg < input.legs.size(); ++leg) {
    const MissionLeg& data = input.legs[leg];
    if (data.waypoints.empty()) continue;
    polyline(svg, "waypoints", polyline_points(projection, data.waypoints), leg_colour(leg), 2.2);
    for (const Vec3& waypoint : data.waypoints) {
      svg.circle(projection.px(waypoint), projection.py(waypoint), kWaypointRadius, leg_colour(leg),
                 R"(class="waypoint")");
    }
  }
  for (const Contact& contact : distinct_contacts(input.legs)) {
    draw_contact(svg, projection.px(contact.point), projection.py(contact.point),
                 leg_colour(contact.leg));
  }
  std::vector<TaskMark> tasks;
  for (std::size_t leg = 0; leg < input.legs.size(); ++leg) {
    const MissionLeg& data = input.legs[leg];
    if (!data.has_viewpoint) continue;
    const double vx = projection.px(data.viewpoint);
    const double vy = projection.py(data.viewpoint);
    const double tx = projection.px(data.task_point);
    const double ty = projection.py(data.task_point);
    svg.line(vx, vy, tx, ty, leg_colour(leg), 1.2,
             R"(class="line-of-sight" stroke-dasharray="2 3")");
    draw_viewpoint(svg, vx, vy, tx, ty, leg_colour(leg));
    svg.circle(vx, vy, kWaypointRadius, "black");
    draw_task(svg, tx, ty);
    tasks.push_back({tx, ty, data.task_name});
  }
  draw_reel(svg, projection.px(input.reel), projection.py(input.reel));
  // The names last, over every marking, each clear of the other tasks and names.
  const std::vector<std::array<double, 2>> anchors =
      place_task_names(tasks, panel.width, panel.height);
  for (std::size_t task = 0; task < tasks.size(); ++task) {
    svg.text(anchors[task][0], anchors[task][1], tasks[task].name, kTaskNameFontSize,
             R"(class="task-name" font-weight="bold" stroke="white" stroke-width="3" )"
             R"(paint-order="stroke")");
  }
}

void draw_panel(SvgDocument& svg, const Panel& panel, const MissionFigureInput& input,
                const MissionFigureConfig& config, const std::vector<bool>& is_floor,
                const DepthSlab& slab) {
  svg.text(panel.left, panel.top - 8.0, panel.caption, 14.0, R"(font-weight="bold")");
  svg.raw(fmt::format(R"svg(<g class="{}" transform="translate({:.2f},{:.2f})">)svg",
                      panel.css_class, panel.left, panel.top));
  draw_map(svg, panel, input, is_floor, slab);
  draw_legs(svg, panel, input, config);
  detail::draw_scale_bar(svg, 0.0, panel.height + kScaleBarOffset,
                         panel.width / panel.projection.scale, panel.projection.scale);
  svg.raw("</g>");
}

// One legend row: a drawn key at (x, y) (its left end, on the label's middle line) and a label.
struct LegendRow {
  std::function<void(SvgDocument&, double, double)> key;
  std::string label;
};

struct LegendSection {
  std::string title;
  std::vector<LegendRow> rows;
};

std::vector<LegendSection> legend_sections(const MissionFigureInput& input) {
  std::vector<LegendSection> sections;
  LegendSection legs{"legs", {}};
  for (std::size_t leg = 0; leg < input.legs.size(); ++leg) {
    const std::string colour = leg_colour(leg);
    const std::string& label = input.legs[leg].label;
    legs.rows.push_back({[colour](SvgDocument& svg, double x, double y) {
                           svg.line(x, y, x + kLegendKeyWidth - 6.0, y, colour, 2.2);
                           svg.circle(x + (kLegendKeyWidth - 6.0) / 2.0, y, kWaypointRadius,
                                      colour);
                         },
                         label.empty() ? fmt::format("leg {}", leg + 1) : label});
  }
  if (!legs.rows.empty()) sections.push_back(legs);

  const std::string grey = "#555555";
  LegendSection markers{"markers", {}};
  markers.rows.push_back({[grey](SvgDocument& svg, double x, double y) {
                            svg.line(x, y, x + kLegendKeyWidth - 6.0, y, grey, 2.2);
                            svg.circle(x + 4.0, y, kWaypointRadius, grey);
                            svg.circle(x + kLegendKeyWidth - 10.0, y, kWaypointRadius, grey);
                          },
                          "planned waypoints"});
  markers.rows.push_back({[grey](SvgDocument& svg, double x, double y) {
                            svg.line(x, y, x + kLegendKeyWidth - 6.0, y, grey, 1.0,
                                     fmt::format(R"(stroke-opacity="{:.2f}")", kTrajectoryOpacity));
                          },
                          "flown trajectory"});
  markers.rows.push_back({[grey](SvgDocument& svg, double x, double y) {
                            svg.line(x, y, x + kLegendKeyWidth - 6.0, y, grey, 1.6,
                                     R"(stroke-dasharray="7 4")");
                          },
                          "tether at the leg's end"});
  markers.rows.push_back(
      {[grey](SvgDocument& svg, double x, double y) { draw_contact(svg, x + 8.0, y, grey); },
       "tether contact"});
  markers.rows.push_back({[grey](SvgDocument& svg, double x, double y) {
                            draw_viewpoint(svg, x + 2.0, y, x + 20.0, y, grey);
                          },
                          "viewpoint, line of sight"});
  markers.rows.push_back(
      {[](SvgDocument& svg, double x, double y) { draw_task(svg, x + 8.0, y); }, "task"});
  markers.rows.push_back(
      {[](SvgDocument& svg, double x, double y) { draw_reel(svg, x + 8.0, y); }, "tether reel"});
  sections.push_back(markers);

  LegendSection objects{"objects (* tether may touch)", {}};
  for (const MapObject& object : input.map->objects()) {
    const std::string colour = to_hex(object.colour);
    objects.rows.push_back({[colour](SvgDocument& svg, double x, double y) {
                              svg.rect(x, y - 7.0, 14.0, 14.0, colour,
                                       R"(stroke="black" stroke-width="0.5")");
                            },
                            object.name + (object.tether_contact_allowed ? " *" : "")});
  }
  if (input.inflated != nullptr) {
    objects.rows.push_back({[](SvgDocument& svg, double x, double y) {
                              svg.rect(x, y - 7.0, 14.0, 14.0, to_hex(kInflatedColour),
                                       fmt::format(R"(fill-opacity="{:.2f}" stroke="black" )"
                                                   R"(stroke-width="0.5")",
                                                   kInflatedOpacity));
                            },
                            "inflated space"});
  }
  objects.rows.push_back({nullptr, "lighter: higher (top), nearer (side)"});
  sections.push_back(objects);
  return sections;
}

double legend_height(const std::vector<LegendSection>& sections) {
  double height = 0.0;
  for (const LegendSection& section : sections) {
    height += kLegendHeaderHeight + static_cast<double>(section.rows.size()) * kLegendRowHeight +
              kLegendSectionGap;
  }
  return height;
}

void draw_legend(SvgDocument& svg, const std::vector<LegendSection>& sections, double x, double y) {
  for (const LegendSection& section : sections) {
    svg.text(x, y, section.title, 13.0, R"(font-weight="bold")");
    y += kLegendHeaderHeight;
    for (const LegendRow& row : section.rows) {
      if (row.key) row.key(svg, x, y - 4.0);
      svg.text(row.key ? x + kLegendKeyWidth + 4.0 : x, y, row.label, 12.0);
      y += kLegendRowHeight;
    }
    y += kLegendSectionGap;
  }
}

}  // namespace

std::string render_mission_figure(const MissionFigureInput& input,
                                  const MissionFigureConfig& config) {
  check_input(input, config);
  const GridGeometry& geometry = input.map->geometry();
  const Vec3 low = geometry.origin;
  const Vec3 high = geometry.max_corner();
  const Vec3 extent = high - low;

  Panel top{"top-view", "top-down view (x right, y up)", {0, 1, low.x(), high.y(), 0.0}};
  top.projection.scale = config.panel_width_pixels / extent.x();
  top.width = config.panel_width_pixels;
  top.height = extent.y() * top.projection.scale;
  top.left = kFigureMargin;
  top.top = kFigureMargin + kFigureTitleHeight + kFigurePanelTitleHeight;

  // The side view keeps the top view's scale unless that would make it too tall.
  const DepthSlab slab = side_view_slab(input, config);
  Panel side{"side-view",
             fmt::format("side view (x right, z up), y in [{:.1f}, {:.1f}] m", slab.low, slab.high),
             {0, 2, low.x(), high.z(), 0.0}};
  side.projection.scale =
      std::min(top.projection.scale, config.side_view_height_ratio * top.height / extent.z());
  side.width = extent.x() * side.projection.scale;
  side.height = extent.z() * side.projection.scale;
  side.left = kFigureMargin;
  side.top = top.top + top.height + kScaleBarRoom + kFigurePanelTitleHeight;

  const std::vector<LegendSection> legend = legend_sections(input);
  const double legend_top = top.top;
  const double panels_bottom = side.top + side.height + kScaleBarRoom;
  SvgDocument svg(
      kFigureMargin + config.panel_width_pixels + kLegendGap + kLegendWidth + kFigureMargin,
      std::max(panels_bottom, legend_top + legend_height(legend)) + kFigureMargin);
  svg.text(kFigureMargin, kFigureMargin + 8.0, input.title.empty() ? "mission" : input.title, 18.0,
           R"(font-weight="bold")");
  const std::vector<bool> is_floor = floor_objects(*input.map);
  draw_panel(svg, top, input, config, is_floor, slab);
  draw_panel(svg, side, input, config, is_floor, slab);
  draw_legend(svg, legend, kFigureMargin + config.panel_width_pixels + kLegendGap, legend_top);
  return svg.str();
}

}  // namespace tava
