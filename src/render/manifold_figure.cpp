#include "tava/render/manifold_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include "tava/render/map_picture.hpp"
#include "tava/render/svg.hpp"

namespace tava {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMargin = 24.0;
constexpr double kTitleHeight = 34.0;
constexpr double kPanelTitleHeight = 30.0;
constexpr double kRimLabelRoom = 22.0;  // room around the disc for "front", "left", ...
constexpr double kBarGap = 34.0;        // between the disc and the colour bar
constexpr double kBarWidth = 16.0;
constexpr double kBarLabelRoom = 92.0;  // right of the bar, for its tick labels
constexpr double kLabelGap = 12.0;      // least vertical distance between colour bar labels

// Where a direction of the hemisphere lands on the page: azimuthal equidistant from the
// zenith, heading up, azimuth counter-clockwise as seen from above.
class DiscProjection {
 public:
  DiscProjection(double centre_x, double centre_y, double radius)
      : cx_(centre_x), cy_(centre_y), radius_(radius) {}

  // Distance from the centre for an elevation; the rim for the horizon and below.
  double rho(double elevation) const {
    return radius_ * std::clamp(1.0 - elevation / (kPi / 2.0), 0.0, 1.0);
  }
  double x(double rho, double azimuth) const { return cx_ - rho * std::sin(azimuth); }
  double y(double rho, double azimuth) const { return cy_ - rho * std::cos(azimuth); }
  std::string point(double rho, double azimuth) const {
    return fmt::format("{:.1f},{:.1f} ", x(rho, azimuth), y(rho, azimuth));
  }
  // Points along the circle of radius rho from one azimuth to another, a few degrees apart;
  // `separator` goes after the first point (an SVG path's "L").
  std::string arc(double rho, double from, double to, const std::string& separator = "") const {
    constexpr double kStep = 6.0 * std::numbers::pi / 180.0;
    const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(to - from) / kStep)));
    std::string points = point(rho, from) + separator;
    for (int k = 1; k <= steps; ++k) points += point(rho, from + (to - from) * k / steps);
    return points;
  }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  double radius() const { return radius_; }

 private:
  double cx_;
  double cy_;
  double radius_;
};

double angle_between(double elevation_a, double azimuth_a, double elevation_b, double azimuth_b) {
  const double cosine =
      std::sin(elevation_a) * std::sin(elevation_b) +
      std::cos(elevation_a) * std::cos(elevation_b) * std::cos(azimuth_a - azimuth_b);
  return std::acos(std::clamp(cosine, -1.0, 1.0));
}

// The manifold rank of the viewpoint nearest to a direction (the first of equals).
int nearest_rank(const std::vector<FigureViewpoint>& viewpoints, double elevation, double azimuth) {
  double nearest = std::numeric_limits<double>::infinity();
  int rank = 0;
  for (const FigureViewpoint& viewpoint : viewpoints) {
    const double angle =
        angle_between(elevation, azimuth, std::max(viewpoint.elevation, 0.0), viewpoint.azimuth);
    if (angle < nearest) {
      nearest = angle;
      rank = viewpoint.manifold;
    }
  }
  return rank;
}

// A marker shape per manifold, so manifolds stay apart where their colours are alike.
void draw_marker(SvgDocument& svg, int rank, double x, double y) {
  constexpr double kSize = 5.5;
  const std::string style = R"(stroke="white" stroke-width="1.2")";
  const auto polygon = [&](int corners, double rotation, double inner) {
    std::string points;
    const int vertices = inner > 0.0 ? 2 * corners : corners;
    for (int k = 0; k < vertices; ++k) {
      const double radius = (inner > 0.0 && k % 2 == 1) ? kSize * inner : kSize * 1.15;
      const double angle = rotation + 2.0 * kPi * k / vertices;
      points +=
          fmt::format("{:.2f},{:.2f} ", x + radius * std::sin(angle), y - radius * std::cos(angle));
    }
    svg.polygon(points, "black", style);
  };
  switch ((rank - 1) % 9) {
    case 0:
      svg.circle(x, y, kSize, "black", style);
      break;
    case 1:
      polygon(4, kPi / 4.0, 0.0);  // square
      break;
    case 2:
      polygon(3, 0.0, 0.0);  // triangle up
      break;
    case 3:
      polygon(4, 0.0, 0.0);  // diamond
      break;
    case 4:
      polygon(3, kPi, 0.0);  // triangle down
      break;
    case 5:
      polygon(5, 0.0, 0.0);  // pentagon
      break;
    case 6:
      polygon(5, 0.0, 0.45);  // star
      break;
    case 7:
      polygon(4, kPi / 4.0, 0.35);  // cross
      break;
    default:
      polygon(6, 0.0, 0.0);  // hexagon
  }
}

// Draws one panel with its top-left corner at (left, top).
void draw_panel(SvgDocument& svg, const ManifoldPanel& panel, const ManifoldFigureConfig& config,
                double left, double top) {
  std::map<int, double> value_of;
  for (const FigureManifold& manifold : panel.manifolds) value_of[manifold.rank] = manifold.value;
  for (const FigureViewpoint& viewpoint : panel.viewpoints) {
    if (value_of.count(viewpoint.manifold) == 0) {
      throw std::invalid_argument(
          fmt::format("manifold figure '{}': viewpoint names manifold {}, "
                      "which the panel does not list",
                      panel.title, viewpoint.manifold));
    }
  }
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (const auto& [rank, value] : value_of) {
    low = std::min(low, value);
    high = std::max(high, value);
  }
  const auto colour_of = [&](double value) {
    return to_hex(viridis(high > low ? (value - low) / (high - low) : 0.5));
  };

  const double radius = config.panel_pixels / 2.0;
  const DiscProjection disc(left + kRimLabelRoom + radius,
                            top + kPanelTitleHeight + kRimLabelRoom + radius, radius);
  svg.text(left + kRimLabelRoom, top + 20.0,
           fmt::format("{} — {} manifold{}", panel.title, panel.manifolds.size(),
                       panel.manifolds.size() == 1 ? "" : "s"),
           16.0, R"(font-weight="bold")");

  // The colouring: a polar raster, runs of equal manifold in a ring drawn as one polygon.
  const int rings = std::max(1, config.raster_rings);
  const int sectors = std::max(4, config.raster_sectors);
  const double sector_angle = 2.0 * kPi / sectors;
  std::vector<std::vector<int>> rank_at(rings, std::vector<int>(sectors, 0));
  for (int ring = 0; ring < rings; ++ring) {
    const double elevation = kPi / 2.0 * (1.0 - (ring + 0.5) / rings);
    for (int sector = 0; sector < sectors; ++sector) {
      rank_at[ring][sector] =
          panel.viewpoints.empty()
              ? 0
              : nearest_rank(panel.viewpoints, elevation, (sector + 0.5) * sector_angle);
    }
  }
  const auto ring_rho = [&](int ring) { return radius * ring / rings; };
  // Runs of equal manifold around a ring, drawn as one polygon each. A run starts where the
  // manifold changes, so none wraps across sector 0 unless the whole ring is one manifold.
  for (int ring = 0; ring < rings; ++ring) {
    const std::vector<int>& row = rank_at[ring];
    int start = 0;
    while (start < sectors && row[start] == row[(start + sectors - 1) % sectors]) ++start;
    if (start == sectors) start = 0;
    for (int done = 0; done < sectors;) {
      const int first = start + done;
      int length = 1;
      while (done + length < sectors && row[(first + length) % sectors] == row[first % sectors]) {
        ++length;
      }
      const double from = first * sector_angle;
      const double to = (first + length) * sector_angle;
      const double outer = ring_rho(ring + 1) + 0.4;  // a hair of overlap hides seams
      std::string points = disc.arc(outer, from, to);
      points += ring == 0 ? disc.point(0.0, 0.0) : disc.arc(ring_rho(ring), to, from);
      const int rank = row[first % sectors];
      svg.polygon(points, rank == 0 ? "#dddddd" : colour_of(value_of.at(rank)), R"(stroke="none")");
      done += length;
    }
  }

  // Borders between manifolds, as one path: radial pieces along sector edges, arcs along
  // ring edges, each merged over the cells it runs past.
  std::string borders;
  for (int sector = 0; sector < sectors; ++sector) {
    const int before = (sector + sectors - 1) % sectors;
    for (int ring = 0; ring < rings;) {
      if (rank_at[ring][before] == rank_at[ring][sector]) {
        ++ring;
        continue;
      }
      const int first = ring;
      while (ring < rings && rank_at[ring][before] != rank_at[ring][sector]) ++ring;
      const double angle = sector * sector_angle;
      borders += fmt::format("M{}L{}", disc.point(ring_rho(first), angle),
                             disc.point(ring_rho(ring), angle));
    }
  }
  for (int ring = 0; ring + 1 < rings; ++ring) {
    for (int sector = 0; sector < sectors;) {
      if (rank_at[ring][sector] == rank_at[ring + 1][sector]) {
        ++sector;
        continue;
      }
      const int first = sector;
      while (sector < sectors && rank_at[ring][sector] != rank_at[ring + 1][sector]) ++sector;
      borders += fmt::format(
          "M{}", disc.arc(ring_rho(ring + 1), first * sector_angle, sector * sector_angle, "L"));
    }
  }
  if (!borders.empty()) {
    svg.raw(fmt::format(R"(<path d="{}" fill="none" stroke="white" stroke-width="1.2" )"
                        R"(stroke-opacity="0.85"/>)",
                        borders));
  }

  // Elevation circles, the rim and the directions of the task frame.
  for (const double elevation_deg : {30.0, 60.0}) {
    const double rho = disc.rho(elevation_deg * kPi / 180.0);
    svg.circle(disc.cx(), disc.cy(), rho, "none",
               R"(stroke="white" stroke-opacity="0.5" stroke-dasharray="3,4")");
    svg.text(disc.cx() + 3.0, disc.cy() - rho - 2.0, fmt::format("{:.0f}°", elevation_deg), 9.0,
             R"(fill="white" fill-opacity="0.8")");
  }
  svg.circle(disc.cx(), disc.cy(), radius, "none", R"(stroke="#333333" stroke-width="1.5")");
  const double label_rho = radius + 12.0;
  svg.text(disc.x(label_rho, 0.0), disc.y(label_rho, 0.0) + 4.0, "front (heading)", 11.0,
           R"(text-anchor="middle")");
  svg.text(disc.x(label_rho, kPi), disc.y(label_rho, kPi) + 4.0, "back", 11.0,
           R"(text-anchor="middle")");
  svg.text(disc.x(label_rho, kPi / 2.0) + 8.0, disc.y(label_rho, kPi / 2.0) + 4.0, "left", 11.0,
           R"(text-anchor="end")");
  svg.text(disc.x(label_rho, -kPi / 2.0) - 8.0, disc.y(label_rho, -kPi / 2.0) + 4.0, "right", 11.0,
           R"(text-anchor="start")");

  // The task and its heading.
  const double arrow = 0.22 * radius;
  svg.line(disc.cx(), disc.cy(), disc.cx(), disc.cy() - arrow, "black", 3.5);
  svg.polygon(fmt::format("{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}", disc.cx(),
                          disc.cy() - arrow - 9.0, disc.cx() - 6.0, disc.cy() - arrow + 1.0,
                          disc.cx() + 6.0, disc.cy() - arrow + 1.0),
              "black");
  svg.circle(disc.cx(), disc.cy(), 6.0, "black", R"(stroke="white" stroke-width="1.5")");

  // Viewpoints, marked by manifold and labelled M<rank>(<value>).
  for (const FigureViewpoint& viewpoint : panel.viewpoints) {
    const double rho = disc.rho(viewpoint.elevation);
    const double x = disc.x(rho, viewpoint.azimuth);
    const double y = disc.y(rho, viewpoint.azimuth);
    draw_marker(svg, viewpoint.manifold, x, y);
    svg.text(x, y + 15.0, fmt::format("M{}({:.2f})", viewpoint.manifold, viewpoint.value), 10.0,
             R"(text-anchor="middle" stroke="white" stroke-width="2.5" paint-order="stroke")");
  }

  // The colour bar, with a tick per manifold; labels are spread apart where values crowd.
  const double bar_left = disc.cx() + radius + kBarGap;
  const double bar_top = disc.cy() - radius;
  const double bar_height = 2.0 * radius;
  const std::string gradient_id = fmt::format("bar{:.0f}x{:.0f}", left, top);
  std::string stops;
  for (int k = 0; k <= 10; ++k) {
    stops += fmt::format(R"(<stop offset="{:.2f}" stop-color="{}"/>)", k / 10.0,
                         to_hex(viridis(1.0 - k / 10.0)));
  }
  svg.raw(fmt::format(R"(<defs><linearGradient id="{}" x1="0" y1="0" x2="0" y2="1">{})"
                      R"(</linearGradient></defs>)",
                      gradient_id, stops));
  svg.rect(bar_left, bar_top, kBarWidth, bar_height, fmt::format("url(#{})", gradient_id),
           R"(stroke="#333333" stroke-width="0.8")");
  svg.text(bar_left + kBarWidth / 2.0, bar_top - 8.0, "manifold value (lower is better)", 10.0,
           R"(text-anchor="middle")");
  const auto bar_y = [&](double value) {
    return bar_top + bar_height * (high > low ? (high - value) / (high - low) : 0.5);
  };
  std::vector<std::pair<double, const FigureManifold*>> ticks;  // by label position, top down
  for (const FigureManifold& manifold : panel.manifolds) {
    ticks.emplace_back(bar_y(manifold.value), &manifold);
  }
  std::sort(ticks.begin(), ticks.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> label_y;
  label_y.reserve(ticks.size());
  for (const auto& [y, manifold] : ticks) {
    label_y.push_back(label_y.empty() ? y : std::max(y, label_y.back() + kLabelGap));
  }
  // Labels pushed below the bar's end move back up, keeping their spacing.
  double limit = bar_top + bar_height;
  for (std::size_t k = label_y.size(); k-- > 0;) {
    label_y[k] = std::min(label_y[k], limit);
    limit = label_y[k] - kLabelGap;
  }
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    const auto& [y, manifold] = ticks[k];
    const double text_x = bar_left + kBarWidth + 18.0;
    svg.line(bar_left, y, bar_left + kBarWidth + 4.0, y, "black", 1.0);
    svg.line(bar_left + kBarWidth + 4.0, y, text_x - 2.0, label_y[k], "#666666", 0.6);
    svg.text(text_x, label_y[k] + 3.5, fmt::format("M{} {:.2f}", manifold->rank, manifold->value),
             10.0);
  }
}

}  // namespace

std::string render_manifold_figure(const std::vector<ManifoldPanel>& panels,
                                   const ManifoldFigureConfig& config) {
  const int columns = std::max(1, config.columns);
  const int rows = std::max(1, static_cast<int>((panels.size() + columns - 1) / columns));
  const double cell_width =
      2.0 * kRimLabelRoom + config.panel_pixels + kBarGap + kBarWidth + kBarLabelRoom;
  const double cell_height = kPanelTitleHeight + 2.0 * kRimLabelRoom + config.panel_pixels + 12.0;
  const double title_height = config.title.empty() ? 0.0 : kTitleHeight;
  const int used_columns = std::min(columns, std::max(1, static_cast<int>(panels.size())));
  SvgDocument svg(2.0 * kMargin + used_columns * cell_width,
                  2.0 * kMargin + title_height + rows * cell_height);
  if (!config.title.empty()) {
    svg.text(kMargin, kMargin + 16.0, config.title, 18.0, R"(font-weight="bold")");
  }
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const std::size_t row = k / columns;  // panels fill the grid row by row
    const double left = kMargin + static_cast<double>(k % columns) * cell_width;
    const double top = kMargin + title_height + static_cast<double>(row) * cell_height;
    draw_panel(svg, panels[k], config, left, top);
  }
  return svg.str();
}

}  // namespace tava
