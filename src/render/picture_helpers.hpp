// Drawing helpers shared by the render module's pictures (map pictures, the mission figure),
// so that every picture shades, rasterizes and labels in the same house style. Private to the
// render module.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "tava/map/voxel_map.hpp"
#include "tava/render/svg.hpp"

namespace tava::detail {

// A colour scaled by `factor` (below 1 darker, above 1 lighter), each channel clamped.
inline Rgb shade(const Rgb& colour, double factor) {
  Rgb shaded;
  for (std::size_t c = 0; c < 3; ++c) {
    shaded[c] = static_cast<std::uint8_t>(std::clamp(colour[c] * factor, 0.0, 255.0));
  }
  return shaded;
}

// A grid of square cells on the page: cell (column, row) has its left edge at
// left + column * cell_pixels, and row 0 is the bottom row (world y or z grows up the page).
struct CellRaster {
  double left = 0.0;         // page x of the left edge of column 0
  double top = 0.0;          // page y of the top edge of row `rows - 1`
  double cell_pixels = 1.0;  // edge length of a cell on the page
  int columns = 0;
  int rows = 0;
};

// Draws the cells row by row, merging runs of equal colour into one rectangle so the picture
// stays small. `colour_of(column, row)` returns nothing for a cell left blank.
inline void draw_cell_runs(SvgDocument& svg, const CellRaster& raster,
                           const std::function<std::optional<Rgb>(int, int)>& colour_of) {
  // A hair of overlap hides anti-aliasing seams between neighbouring runs.
  constexpr double kSeamOverlap = 0.3;
  for (int row = 0; row < raster.rows; ++row) {
    const double y = raster.top + (raster.rows - 1 - row) * raster.cell_pixels;
    int run_start = 0;
    std::optional<Rgb> run_colour = raster.columns > 0 ? colour_of(0, row) : std::nullopt;
    for (int column = 1; column <= raster.columns; ++column) {
      const std::optional<Rgb> colour =
          column < raster.columns ? colour_of(column, row) : std::optional<Rgb>();
      if (column < raster.columns && colour == run_colour) continue;
      if (run_colour) {
        svg.rect(raster.left + run_start * raster.cell_pixels, y,
                 (column - run_start) * raster.cell_pixels + kSeamOverlap,
                 raster.cell_pixels + kSeamOverlap, to_hex(*run_colour));
      }
      run_start = column;
      run_colour = colour;
    }
  }
}

// A scale bar of a round length (1, 2 or 5 times a power of ten metres) near a fifth of
// `extent_metres`, its left end at page (x, y).
inline void draw_scale_bar(SvgDocument& svg, double x, double y, double extent_metres,
                           double pixels_per_metre) {
  const double target = extent_metres / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(target)));
  double length = magnitude;
  for (const double step : {2.0, 5.0, 10.0}) {
    if (magnitude * step <= target) length = magnitude * step;
  }
  const double pixels = length * pixels_per_metre;
  svg.rect(x, y, pixels, 6.0, "black");
  svg.text(x + pixels + 6.0, y + 7.0, fmt::format("{:g} m", length), 12.0);
}

// A square swatch and its label, for legends; (x, y) is the label's baseline start.
inline void draw_legend_entry(SvgDocument& svg, double x, double y, const std::string& fill,
                              const std::string& label, const std::string& extra = "") {
  svg.rect(x, y - 10.0, 14.0, 14.0, fill, R"(stroke="black" stroke-width="0.5" )" + extra);
  svg.text(x + 20.0, y + 1.0, label, 12.0);
}

}  // namespace tava::detail
