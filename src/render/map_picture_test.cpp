#include "tava/render/map_picture.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tava/render/svg.hpp"

namespace tava {
namespace {

VoxelMap two_object_map() {
  GridGeometry geometry;
  geometry.resolution = 0.5;
  geometry.dims = {8, 6, 4};
  VoxelMap map(geometry);
  const ObjectId wall = map.add_object({"wall & <door>", {200, 30, 30}, true});
  const ObjectId crate = map.add_object({"crate", {30, 30, 200}, false});
  for (int j = 0; j < 6; ++j) map.set(Index3(2, j, 0), wall);
  map.set(Index3(5, 3, 3), crate);
  return map;
}

std::size_t count_occurrences(const std::string& text, const std::string& needle) {
  std::size_t count = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size())) {
    ++count;
  }
  return count;
}

TEST(MapPicture, DrawsObjectsMarkersAndLegend) {
  const VoxelMap map = two_object_map();
  MapMarkers markers;
  markers.ugv = PlanarPose{{1.0, 1.0, 0.0}, 0.3};
  markers.reel = Vec3(1.0, 1.0, 0.4);
  markers.tasks.push_back({"grasp", {3.0, 2.0, 0.2}, 0.0});
  const std::string svg = render_map_top_down(map, markers, {480.0, "test map"});
  EXPECT_EQ(svg.rfind("<svg", 0), 0U);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("wall &amp; &lt;door&gt; *"), std::string::npos);  // escaped, contact mark
  EXPECT_NE(svg.find(">crate<"), std::string::npos);
  EXPECT_NE(svg.find(">grasp<"), std::string::npos);
  EXPECT_NE(svg.find(">UGV<"), std::string::npos);
  EXPECT_NE(svg.find(" m</text>"), std::string::npos);  // scale bar
  // The wall is one column of six cells in y; each row holds one run: six wall rectangles,
  // drawn in the wall's colour shaded for the lowest layer.
  EXPECT_EQ(count_occurrences(svg, "fill=\"#8c1515\""), 6U);
}

TEST(MapPicture, FieldSliceHasColourBarAndRejectsHeightsOffTheMap) {
  const VoxelMap map = two_object_map();
  ScalarField field{map.geometry(), std::vector<float>(map.geometry().voxel_count(), 1.0f)};
  field.values[map.geometry().index(Index3(0, 0, 0))] = 3.0f;
  const std::string svg = render_field_slice(map, field, 0.2, "distance (m)", {}, {480.0, ""});
  EXPECT_NE(svg.find("distance (m) at z = 0.25 m"), std::string::npos);
  EXPECT_NE(svg.find(">3.00<"), std::string::npos);
  EXPECT_NE(svg.find(">1.00<"), std::string::npos);
  EXPECT_THROW(render_field_slice(map, field, 9.0, "d", {}, {}), std::invalid_argument);
  EXPECT_THROW(render_field_slice(map, field, -0.1, "d", {}, {}), std::invalid_argument);
}

TEST(Viridis, EndsAndMonotoneLightness) {
  EXPECT_EQ(viridis(0.0), (Rgb{68, 1, 84}));
  EXPECT_EQ(viridis(1.0), (Rgb{253, 231, 37}));
  EXPECT_EQ(viridis(-5.0), viridis(0.0));
  EXPECT_EQ(viridis(5.0), viridis(1.0));
  int previous_green = -1;
  for (int step = 0; step <= 20; ++step) {
    const int green = viridis(step / 20.0)[1];
    EXPECT_GE(green, previous_green);
    previous_green = green;
  }
}

TEST(Svg, EscapesText) {
  EXPECT_EQ(escape_xml("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
  EXPECT_EQ(to_hex({255, 0, 16}), "#ff0010");
}

}  // namespace
}  // namespace tava
