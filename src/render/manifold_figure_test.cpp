#include "tava/render/manifold_figure.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "tava/render/map_picture.hpp"
#include "tava/render/svg.hpp"

namespace tava {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Two viewpoints in front (manifold 1) and one behind (manifold 2).
ManifoldPanel front_and_back(const std::string& title) {
  ManifoldPanel panel;
  panel.title = title;
  panel.viewpoints = {{20 * kDeg, -10 * kDeg, 1, -0.5},
                      {20 * kDeg, 10 * kDeg, 1, -0.4},
                      {20 * kDeg, 180 * kDeg, 2, 0.8}};
  panel.manifolds = {{1, -0.45}, {2, 0.8}};
  return panel;
}

TEST(ManifoldFigure, LabelsColoursAndEscapes) {
  ManifoldFigureConfig config;
  config.title = "study <A&B>";
  const std::string svg =
      render_manifold_figure({front_and_back("reach & pass"), front_and_back("two")}, config);
  EXPECT_EQ(svg.rfind("<svg", 0), 0U);
  EXPECT_NE(svg.find("study &lt;A&amp;B&gt;"), std::string::npos);
  EXPECT_NE(svg.find("reach &amp; pass — 2 manifolds"), std::string::npos);
  // Each viewpoint labelled M<rank>(<value>), each manifold on the colour bar.
  EXPECT_NE(svg.find(">M1(-0.50)<"), std::string::npos);
  EXPECT_NE(svg.find(">M2(0.80)<"), std::string::npos);
  EXPECT_NE(svg.find(">M1 -0.45<"), std::string::npos);
  // The best manifold takes the dark end of viridis, the worst the bright end.
  EXPECT_NE(svg.find(to_hex(viridis(0.0))), std::string::npos);
  EXPECT_NE(svg.find(to_hex(viridis(1.0))), std::string::npos);
  EXPECT_NE(svg.find("front (heading)"), std::string::npos);
}

TEST(ManifoldFigure, HeadingPointsUpAndLeftIsLeft) {
  // One panel; the viewpoint at azimuth +90 (left of the task) must be drawn left of the
  // task, and the one at azimuth 0 above it.
  ManifoldPanel panel;
  panel.title = "p";
  panel.viewpoints = {{0.0, 90 * kDeg, 1, 0.1}, {0.0, 0.0, 2, 0.2}};
  panel.manifolds = {{1, 0.1}, {2, 0.2}};
  const std::string svg = render_manifold_figure({panel});
  // The x and y of the <text> element that holds `label`.
  const auto label_position = [&](const std::string& label) {
    const std::size_t at = svg.find(">" + label + "<");
    EXPECT_NE(at, std::string::npos) << label;
    const std::size_t element = svg.rfind("<text x=\"", at);
    const std::size_t y_at = svg.find("y=\"", element);
    return std::pair{std::stod(svg.substr(element + 9)), std::stod(svg.substr(y_at + 3))};
  };
  const auto left = label_position("M1(0.10)");
  const auto front = label_position("M2(0.20)");
  EXPECT_LT(left.first, front.first - 100.0);    // far to the left
  EXPECT_LT(front.second, left.second - 100.0);  // far up the page
}

TEST(ManifoldFigure, RefusesAViewpointOfAnUnknownManifold) {
  ManifoldPanel panel = front_and_back("p");
  panel.viewpoints[0].manifold = 7;
  EXPECT_THROW(render_manifold_figure({panel}), std::invalid_argument);
}

}  // namespace
}  // namespace tava
