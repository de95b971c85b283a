#include "tava/render/map_picture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "render/picture_helpers.hpp"
#include "tava/render/svg.hpp"

namespace tava {
namespace {

constexpr double kMapMargin = 40.0;
constexpr double kMapTitleHeight = 30.0;
constexpr double kSideWidth = 230.0;  // legend and keys to the right of the map

// Maps world x, y to picture pixels: x to the right, y up the page.
class TopDownProjection {
 public:
  TopDownProjection(const GridGeometry& geometry, double width_pixels)
      : origin_(geometry.origin),
        top_(geometry.max_corner().y()),
        scale_(width_pixels / (geometry.max_corner().x() - geometry.origin.x())) {}

  double px(double x) const { return kMapMargin + (x - origin_.x()) * scale_; }
  double py(double y) const { return kMapMargin + kMapTitleHeight + (top_ - y) * scale_; }
  double scale() const { return scale_; }

 private:
  Vec3 origin_;
  double top_;
  double scale_;
};

// The map's cells on the page, column i at world x, row j at world y.
detail::CellRaster cell_raster(const GridGeometry& geometry, const TopDownProjection& projection) {
  return {projection.px(geometry.origin.x()), projection.py(geometry.max_corner().y()),
          geometry.resolution * projection.scale(), geometry.dims.x(), geometry.dims.y()};
}

// A scale bar of a round length near a fifth of the map's width.
void draw_scale_bar(SvgDocument& svg, const GridGeometry& geometry,
                    const TopDownProjection& projection) {
  detail::draw_scale_bar(svg, projection.px(geometry.origin.x()),
                         projection.py(geometry.origin.y()) + 22.0,
                         geometry.max_corner().x() - geometry.origin.x(), projection.scale());
}

void draw_markers(SvgDocument& svg, const MapMarkers& markers,
                  const TopDownProjection& projection) {
  if (markers.ugv) {
    const PlanarPose& pose = *markers.ugv;
    const double size = 0.35 * projection.scale();
    const double c = std::cos(pose.yaw);
    const double s = std::sin(pose.yaw);
    const double x = projection.px(pose.position.x());
    const double y = projection.py(pose.position.y());
    // Picture y points down, so world (c, s) becomes (c, -s).
    const std::string points =
        fmt::format("{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}", x + size * c, y - size * s,
                    x - 0.6 * size * c - 0.6 * size * s, y + 0.6 * size * s - 0.6 * size * c,
                    x - 0.6 * size * c + 0.6 * size * s, y + 0.6 * size * s + 0.6 * size * c);
    svg.polygon(points, "#ff8c00", R"(stroke="black" stroke-width="1.5")");
    svg.text(x + 8.0, y + 18.0, "UGV", 12.0, R"(font-weight="bold")");
  }
  if (markers.reel) {
    svg.circle(projection.px(markers.reel->x()), projection.py(markers.reel->y()), 4.0, "black",
               R"(stroke="white" stroke-width="1")");
  }
  for (const TaskMarker& task : markers.tasks) {
    const double x = projection.px(task.point.x());
    const double y = projection.py(task.point.y());
    const double arrow = 0.5 * projection.scale();
    svg.line(x, y, x + arrow * std::cos(task.heading), y - arrow * std::sin(task.heading),
             "#d00000", 2.5);
    svg.circle(x, y, 5.0, "#d00000", R"(stroke="white" stroke-width="1.5")");
    svg.text(
        x + 8.0, y - 8.0, task.name, 13.0,
        R"(fill="#d00000" font-weight="bold" stroke="white" stroke-width="3" paint-order="stroke")");
  }
}

std::string picture_title(const MapPictureConfig& config, const std::string& suffix) {
  return config.title.empty() ? suffix : config.title + " — " + suffix;
}

}  // namespace

Rgb viridis(double t) {
  // Eight samples of matplotlib's viridis, interpolated linearly.
  static constexpr std::array<std::array<double, 3>, 8> kStops = {{{68, 1, 84},
                                                                   {70, 50, 127},
                                                                   {54, 92, 141},
                                                                   {39, 127, 142},
                                                                   {31, 161, 135},
                                                                   {74, 194, 109},
                                                                   {159, 218, 58},
                                                                   {253, 231, 37}}};
  const double position = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0) * (kStops.size() - 1);
  const auto low = std::min(static_cast<std::size_t>(position), kStops.size() - 2);
  const double fraction = position - static_cast<double>(low);
  Rgb colour;
  for (std::size_t c = 0; c < 3; ++c) {
    colour[c] = static_cast<std::uint8_t>(
        std::lround(kStops[low][c] + fraction * (kStops[low + 1][c] - kStops[low][c])));
  }
  return colour;
}

std::string render_map_top_down(const VoxelMap& map, const MapMarkers& markers,
                                const MapPictureConfig& config) {
  const GridGeometry& geometry = map.geometry();
  const TopDownProjection projection(geometry, config.width_pixels);
  const double map_height = (geometry.max_corner().y() - geometry.origin.y()) * projection.scale();
  const double legend_rows = static_cast<double>(map.object_count()) * 20.0 + 200.0;
  SvgDocument svg(config.width_pixels + 2 * kMapMargin + kSideWidth,
                  std::max(map_height, legend_rows) + 2 * kMapMargin + kMapTitleHeight + 30.0);
  svg.text(kMapMargin, kMapMargin + 8.0, picture_title(config, "top-down view"), 18.0,
           R"(font-weight="bold")");

  // Column tops: the highest occupied voxel of each (i, j), drawn in its object's colour,
  // lighter the higher it stands.
  const double z_span = std::max(geometry.dims.z() - 1, 1);
  detail::draw_cell_runs(svg, cell_raster(geometry, projection),
                         [&](int i, int j) -> std::optional<Rgb> {
                           for (int k = geometry.dims.z() - 1; k >= 0; --k) {
                             const ObjectId id = map.object_at(Index3(i, j, k));
                             if (id != kFreeSpace) {
                               return detail::shade(map.object(id).colour, 0.7 + 0.5 * k / z_span);
                             }
                           }
                           return std::nullopt;
                         });
  svg.rect(projection.px(geometry.origin.x()), projection.py(geometry.max_corner().y()),
           config.width_pixels, map_height, "none", R"(stroke="black" stroke-width="1")");
  draw_markers(svg, markers, projection);
  draw_scale_bar(svg, geometry, projection);

  // Legend: every object, then the height key.
  const double legend_x = kMapMargin + config.width_pixels + 25.0;
  double y = kMapMargin + kMapTitleHeight + 10.0;
  svg.text(legend_x, y, "objects (* tether may touch)", 13.0, R"(font-weight="bold")");
  y += 22.0;
  for (const MapObject& object : map.objects()) {
    detail::draw_legend_entry(svg, legend_x, y, to_hex(object.colour),
                              object.name + (object.tether_contact_allowed ? " *" : ""));
    y += 20.0;
  }
  y += 16.0;
  svg.text(legend_x, y, "height of the top voxel", 13.0, R"(font-weight="bold")");
  y += 10.0;
  const Rgb grey = {170, 170, 170};
  constexpr int kKeySteps = 5;
  for (int step = 0; step < kKeySteps; ++step) {
    const double fraction = static_cast<double>(step) / (kKeySteps - 1);
    svg.rect(legend_x + step * 28.0, y, 28.0, 14.0,
             to_hex(detail::shade(grey, 0.7 + 0.5 * fraction)));
  }
  svg.text(legend_x, y + 30.0, fmt::format("{:.1f} m", geometry.origin.z()), 11.0);
  svg.text(legend_x + kKeySteps * 28.0, y + 30.0,
           fmt::format("{:.1f} m", geometry.max_corner().z()), 11.0, R"(text-anchor="end")");
  y += 58.0;
  svg.text(legend_x, y, "markers", 13.0, R"(font-weight="bold")");
  svg.polygon(fmt::format("{0:.1f},{1:.1f} {2:.1f},{3:.1f} {2:.1f},{4:.1f}", legend_x + 14.0,
                          y + 17.0, legend_x, y + 10.0, y + 24.0),
              "#ff8c00", R"(stroke="black")");
  svg.text(legend_x + 20.0, y + 21.0, "UGV start and heading", 12.0);
  svg.circle(legend_x + 7.0, y + 40.0, 4.0, "black");
  svg.text(legend_x + 20.0, y + 44.0, "tether reel", 12.0);
  svg.circle(legend_x + 7.0, y + 62.0, 5.0, "#d00000");
  svg.text(legend_x + 20.0, y + 66.0, "task and its heading", 12.0);
  return svg.str();
}

std::string render_field_slice(const VoxelMap& map, const ScalarField& field, double z,
                               const std::string& field_label, const MapMarkers& markers,
                               const MapPictureConfig& config) {
  const GridGeometry& geometry = map.geometry();
  if (!(z >= geometry.origin.z() && z <= geometry.max_corner().z())) {
    throw std::invalid_argument(fmt::format("--z {} is outside the map's height range [{}, {}]", z,
                                            geometry.origin.z(), geometry.max_corner().z()));
  }
  const int k = std::min(static_cast<int>((z - geometry.origin.z()) / geometry.resolution),
                         geometry.dims.z() - 1);
  float low = std::numeric_limits<float>::infinity();
  float high = -std::numeric_limits<float>::infinity();
  for (int i = 0; i < geometry.dims.x(); ++i) {
    for (int j = 0; j < geometry.dims.y(); ++j) {
      const Index3 voxel(i, j, k);
      const float value = field.at(voxel);
      if (map.occupied(voxel) || !std::isfinite(value)) continue;
      low = std::min(low, value);
      high = std::max(high, value);
    }
  }
  if (!(high >= low)) {
    low = 0.0f;
    high = 1.0f;
  }
  const double span = std::max(static_cast<double>(high - low), 1e-9);

  const TopDownProjection projection(geometry, config.width_pixels);
  const double map_height = (geometry.max_corner().y() - geometry.origin.y()) * projection.scale();
  SvgDocument svg(config.width_pixels + 2 * kMapMargin + kSideWidth,
                  std::max(map_height, 320.0) + 2 * kMapMargin + kMapTitleHeight + 30.0);
  const double slice_z = geometry.origin.z() + (k + 0.5) * geometry.resolution;
  svg.text(kMapMargin, kMapMargin + 8.0,
           picture_title(config, fmt::format("{} at z = {:.2f} m", field_label, slice_z)), 18.0,
           R"(font-weight="bold")");
  detail::draw_cell_runs(svg, cell_raster(geometry, projection),
                         [&](int i, int j) -> std::optional<Rgb> {
                           const Index3 voxel(i, j, k);
                           if (map.occupied(voxel)) return Rgb{40, 40, 40};
                           return viridis((field.at(voxel) - low) / span);
                         });
  svg.rect(projection.px(geometry.origin.x()), projection.py(geometry.max_corner().y()),
           config.width_pixels, map_height, "none", R"(stroke="black" stroke-width="1")");
  draw_markers(svg, markers, projection);
  draw_scale_bar(svg, geometry, projection);

  // Colour bar, high values at the top.
  const double bar_x = kMapMargin + config.width_pixels + 25.0;
  const double bar_top = kMapMargin + kMapTitleHeight + 30.0;
  constexpr int kBarSteps = 48;
  constexpr double kBarHeight = 240.0;
  svg.text(bar_x, bar_top - 12.0, field_label, 13.0, R"(font-weight="bold")");
  for (int step = 0; step < kBarSteps; ++step) {
    const double t = 1.0 - (step + 0.5) / kBarSteps;
    svg.rect(bar_x, bar_top + step * kBarHeight / kBarSteps, 24.0, kBarHeight / kBarSteps + 0.3,
             to_hex(viridis(t)));
  }
  svg.text(bar_x + 30.0, bar_top + 10.0, fmt::format("{:.2f}", high), 12.0);
  svg.text(bar_x + 30.0, bar_top + kBarHeight, fmt::format("{:.2f}", low), 12.0);
  detail::draw_legend_entry(svg, bar_x, bar_top + kBarHeight + 30.0, "#282828", "obstacle");
  return svg.str();
}

}  // namespace tava
