#include "tava/render/mission_figure.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tava/map/distance_field.hpp"
#include "tava/map/primitives.hpp"

namespace tava {
namespace {

// ---- A tiny XML reader: enough to say the figure is well formed and to query it. ----

// One element of the document, in document order.
struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;  // values as written (still escaped)
  std::string text;                               // the text right after the start tag, as written
  std::vector<std::string> groups;  // the class of each enclosing <g>, outermost first

  std::string operator[](const std::string& key) const {
    const auto found = attributes.find(key);
    return found == attributes.end() ? "" : found->second;
  }
  bool inside(const std::string& group_class) const {
    return std::find(groups.begin(), groups.end(), group_class) != groups.end();
  }
};

struct Document {
  std::string problem;  // empty when well formed
  std::vector<Element> elements;

  std::size_t count(const std::function<bool(const Element&)>& wanted) const {
    return static_cast<std::size_t>(std::count_if(elements.begin(), elements.end(), wanted));
  }
  // Elements named `name` of class `css_class` ("" for any) inside the group `group` ("" for
  // anywhere).
  std::size_t count(const std::string& name, const std::string& css_class,
                    const std::string& group = "") const {
    return count([&](const Element& element) {
      return element.name == name && (css_class.empty() || element["class"] == css_class) &&
             (group.empty() || element.inside(group));
    });
  }
  const Element* first(const std::function<bool(const Element&)>& wanted) const {
    const auto found = std::find_if(elements.begin(), elements.end(), wanted);
    return found == elements.end() ? nullptr : &*found;
  }
};

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == ':' ||
         c == '.';
}

// Whether every '&' in `text` starts one of XML's five entities or a character reference.
bool entities_ok(const std::string& text) {
  for (std::size_t at = text.find('&'); at != std::string::npos; at = text.find('&', at + 1)) {
    const std::size_t semicolon = text.find(';', at);
    if (semicolon == std::string::npos) return false;
    const std::string entity = text.substr(at + 1, semicolon - at - 1);
    const bool named =
        entity == "amp" || entity == "lt" || entity == "gt" || entity == "quot" || entity == "apos";
    const bool numeric = entity.size() > 1 && entity[0] == '#' &&
                         std::all_of(entity.begin() + 1, entity.end(), [](char c) {
                           return std::isxdigit(static_cast<unsigned char>(c)) != 0 || c == 'x';
                         });
    if (!named && !numeric) return false;
  }
  return true;
}

// Reads `xml`, noting the first thing that keeps it from being one well-formed element (after
// an optional declaration): unbalanced or crossed tags, bad or repeated attributes, a raw '<'
// or a bare '&' in text or values.
Document parse_xml(const std::string& xml) {
  Document document;
  std::vector<std::string> open;          // names of the open elements
  std::vector<std::string> open_classes;  // their classes, for Element::groups
  int roots = 0;
  std::size_t at = 0;
  const auto fail = [&](const std::string& problem) {
    document.problem = problem;
    return document;
  };
  while (at < xml.size()) {
    const std::size_t lt = xml.find('<', at);
    const std::string text = xml.substr(at, lt == std::string::npos ? std::string::npos : lt - at);
    if (!entities_ok(text)) return fail("bad entity in text: " + text);
    if (open.empty() && text.find_first_not_of(" \t\r\n") != std::string::npos) {
      return fail("text outside the root: " + text);
    }
    if (lt == std::string::npos) break;
    if (xml.compare(lt, 4, "<!--") == 0 || xml.compare(lt, 2, "<?") == 0) {
      const bool comment = xml[lt + 1] == '!';
      const std::size_t end = xml.find(comment ? "-->" : "?>", lt);
      if (end == std::string::npos) return fail("unclosed comment or declaration");
      at = end + (comment ? 3 : 2);
      continue;
    }
    const std::size_t gt = xml.find('>', lt);
    if (gt == std::string::npos) return fail("unclosed tag at " + std::to_string(lt));
    std::string tag = xml.substr(lt + 1, gt - lt - 1);
    if (tag.find('<') != std::string::npos) return fail("'<' inside tag: " + tag);
    at = gt + 1;
    if (!tag.empty() && tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return fail("unexpected </" + name + ">");
      open.pop_back();
      open_classes.pop_back();
      continue;
    }
    const bool self_closing = !tag.empty() && tag.back() == '/';
    if (self_closing) tag.pop_back();
    Element element;
    std::size_t i = 0;
    while (i < tag.size() && is_name_char(tag[i])) ++i;
    element.name = tag.substr(0, i);
    if (element.name.empty()) return fail("tag without a name: " + tag);
    // Attributes: name="value", separated by white space, each name once.
    while (true) {
      const std::size_t start = tag.find_first_not_of(" \t\r\n", i);
      if (start == std::string::npos) break;
      if (start == i) return fail("attribute not separated in <" + tag + ">");
      std::size_t end = start;
      while (end < tag.size() && is_name_char(tag[end])) ++end;
      const std::string key = tag.substr(start, end - start);
      if (key.empty() || end + 1 >= tag.size() || tag[end] != '=' ||
          (tag[end + 1] != '"' && tag[end + 1] != '\'')) {
        return fail("bad attribute in <" + tag + ">");
      }
      const std::size_t close = tag.find(tag[end + 1], end + 2);
      if (close == std::string::npos) return fail("unclosed attribute value in <" + tag + ">");
      const std::string value = tag.substr(end + 2, close - end - 2);
      if (!entities_ok(value)) return fail("bad entity in attribute of <" + tag + ">");
      if (!element.attributes.emplace(key, value).second) {
        return fail("repeated attribute " + key + " in <" + tag + ">");
      }
      i = close + 1;
    }
    if (open.empty()) ++roots;
    for (std::size_t level = 0; level < open.size(); ++level) {
      if (open[level] == "g") element.groups.push_back(open_classes[level]);
    }
    if (!self_closing) {
      element.text = xml.substr(at, xml.find('<', at) - at);
      open.push_back(element.name);
      open_classes.push_back(element["class"]);
    }
    document.elements.push_back(element);
  }
  if (!open.empty()) return fail("unclosed <" + open.back() + ">");
  if (roots != 1) return fail(fmt::format("{} root elements", roots));
  return document;
}

// ---- Reading the figure. ----

struct Translation {
  double x = std::numeric_limits<double>::quiet_NaN();
  double y = std::numeric_limits<double>::quiet_NaN();
};

// The translation of the panel group of class `panel`.
Translation panel_translation(const Document& document, const std::string& panel) {
  const Element* group =
      document.first([&](const Element& element) { return element["class"] == panel; });
  Translation translation;
  if (group != nullptr && std::sscanf(group->attributes.at("transform").c_str(),
                                      "translate(%lf,%lf)", &translation.x, &translation.y) != 2) {
    translation = {};
  }
  return translation;
}

// The points of the first polyline of class `css_class` in the panel.
std::string polyline_points(const Document& document, const std::string& css_class,
                            const std::string& panel) {
  const Element* line = document.first([&](const Element& element) {
    return element.name == "polyline" && element["class"] == css_class && element.inside(panel);
  });
  return line == nullptr ? "" : (*line)["points"];
}

std::size_t point_count(const std::string& points) {
  return static_cast<std::size_t>(std::count(points.begin(), points.end(), ','));
}

// Rectangles inside `group` filled with `fill`.
std::size_t rects_filled(const Document& document, const std::string& fill,
                         const std::string& group) {
  return document.count([&](const Element& element) {
    return element.name == "rect" && element["fill"] == fill && element.inside(group);
  });
}

bool has_text(const Document& document, const std::string& text) {
  return document.first([&](const Element& element) {
    return element.name == "text" && element.text == text;
  }) != nullptr;
}

// ---- The test map: 5 m x 4 m x 2.5 m at 0.5 m, origin (-1, -2, 0). ----

constexpr Rgb kFloorColour = {10, 200, 10};
constexpr Rgb kPillarColour = {200, 30, 30};

VoxelMap test_map() {
  GridGeometry geometry;
  geometry.origin = Vec3(-1.0, -2.0, 0.0);
  geometry.resolution = 0.5;
  geometry.dims = {10, 8, 5};
  VoxelMap map(geometry);
  const ObjectId floor = map.add_object({"floor", kFloorColour, false});
  const ObjectId pillar = map.add_object({"pillar & <post>", kPillarColour, true});
  const ObjectId box = map.add_object({"box", {30, 30, 200}, false});
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 8; ++j) map.set(Index3(i, j, 0), floor);
  }
  for (int k = 0; k < 4; ++k) map.set(Index3(4, 3, k), pillar);  // 79 of 80 floor cells remain
  map.set(Index3(7, 5, 1), box);
  return map;
}

MissionLeg out_leg() {
  MissionLeg leg;
  leg.label = "pass <gap> & \"look\"";
  leg.waypoints = {{-0.5, -1.5, 1.0}, {1.25, 0.5, 1.0}, {2.0, 1.0, 1.5}};
  leg.contacts = {{0.9, -0.1, 1.0}, {1.5, 0.9, 1.0}};
  leg.tether = {{-0.75, -1.75, 0.25}, {0.9, -0.1, 1.0}, {1.5, 0.9, 1.0}, {2.0, 1.0, 1.5}};
  leg.has_viewpoint = true;
  leg.viewpoint = {2.0, 1.0, 1.5};
  leg.task_point = {3.0, 1.5, 0.75};
  leg.task_name = "valve <3> & 'gauge'";
  return leg;
}

MissionLeg return_leg() {
  MissionLeg leg;
  leg.label = "return";
  leg.waypoints = {{2.0, 1.0, 1.5}, {0.5, 0.0, 1.0}, {-0.5, -1.5, 1.0}, {-0.75, -1.75, 0.5}};
  leg.contacts = {{1.5, 0.9, 1.0}, {0.2, 0.3, 1.2}, {0.2, 0.3, 1.2}};  // one shared, one twice
  return leg;
}

MissionFigureInput test_input(const VoxelMap& map) {
  MissionFigureInput input;
  input.map = &map;
  input.reel = {-0.75, -1.75, 0.25};
  input.legs = {out_leg(), return_leg()};
  input.title = "inspection <A> & B";
  return input;
}

MissionFigureConfig test_config() {
  MissionFigureConfig config;
  config.panel_width_pixels = 500.0;  // 100 pixels per metre on the top view
  return config;
}

// ---- Tests. ----

TEST(XmlReader, TellsWellFormedFromBroken) {
  const Document good =
      parse_xml(R"(<svg a="1"><g class="p"><rect b="2"/></g><text>x &amp; y</text></svg>)");
  EXPECT_EQ(good.problem, "");
  ASSERT_EQ(good.elements.size(), 4U);
  EXPECT_EQ(good.elements[2].name, "rect");
  EXPECT_EQ(good.elements[2]["b"], "2");
  EXPECT_TRUE(good.elements[2].inside("p"));
  EXPECT_FALSE(good.elements[3].inside("p"));
  EXPECT_EQ(good.elements[3].text, "x &amp; y");
  EXPECT_NE(parse_xml("<svg><g></svg></g>").problem, "");
  EXPECT_NE(parse_xml("<svg><g></svg>").problem, "");
  EXPECT_NE(parse_xml("<svg><text>a & b</text></svg>").problem, "");
  EXPECT_NE(parse_xml(R"(<svg a="1" a="2"/>)").problem, "");
  EXPECT_NE(parse_xml(R"(<svg a="x<y"/>)").problem, "");
  EXPECT_NE(parse_xml(R"(<svg a=1/>)").problem, "");
  EXPECT_NE(parse_xml("<svg/><svg/>").problem, "");
}

TEST(MissionFigure, IsWellFormedWithBothPanels) {
  const VoxelMap map = test_map();
  const std::string svg = render_mission_figure(test_input(map), test_config());
  const Document figure = parse_xml(svg);
  ASSERT_EQ(figure.problem, "");
  EXPECT_EQ(svg.rfind("<svg", 0), 0U);
  EXPECT_EQ(figure.elements.front().name, "svg");
  EXPECT_EQ(figure.count("svg", ""), 1U);
  EXPECT_EQ(figure.count("g", "top-view"), 1U);
  EXPECT_EQ(figure.count("g", "side-view"), 1U);
  // The mission spans y in [-1.75, 1.5]; widened by 1 m it covers the whole map.
  EXPECT_TRUE(has_text(figure, "side view (x right, z up), y in [-2.0, 2.0] m"));
  // The panels are stacked and the page holds both, and the legend right of them.
  const Translation top = panel_translation(figure, "top-view");
  const Translation side = panel_translation(figure, "side-view");
  EXPECT_DOUBLE_EQ(top.x, side.x);
  EXPECT_GE(side.y, top.y + 400.0);  // the top panel is 4 m x 100 px/m tall
  EXPECT_GE(std::stod(figure.elements.front()["width"]), top.x + 500.0);
  EXPECT_GE(std::stod(figure.elements.front()["height"]), side.y + 240.0);
  // A 1 m scale bar under each panel (a fifth of the 5 m map, rounded).
  EXPECT_EQ(figure.count([](const Element& element) {
    return element.name == "text" && element.text == "1 m" &&
           (element.inside("top-view") || element.inside("side-view"));
  }),
            2U);
}

TEST(MissionFigure, DrawsEachLegsWaypointsContactsTetherAndTask) {
  const VoxelMap map = test_map();
  const Document figure = parse_xml(render_mission_figure(test_input(map), test_config()));
  ASSERT_EQ(figure.problem, "");
  for (const std::string panel : {"top-view", "side-view"}) {
    SCOPED_TRACE(panel);
    EXPECT_EQ(figure.count("polyline", "waypoints", panel), 2U);  // one per leg
    EXPECT_EQ(figure.count("circle", "waypoint", panel), 3U + 4U);
    // Contacts (0.9, -0.1, 1), (1.5, 0.9, 1) and (0.2, 0.3, 1.2): three distinct.
    EXPECT_EQ(figure.count("polygon", "contact", panel), 3U);
    EXPECT_EQ(figure.count("polyline", "tether", panel), 1U);  // the return leg has none
    EXPECT_EQ(figure.count("polyline", "trajectory", panel), 0U);
    EXPECT_EQ(figure.count("polygon", "viewpoint", panel), 1U);
    EXPECT_EQ(figure.count("line", "line-of-sight", panel), 1U);
    EXPECT_EQ(figure.count("polygon", "task", panel), 1U);
    EXPECT_EQ(figure.count("text", "task-name", panel), 1U);
    EXPECT_EQ(figure.count("circle", "reel", panel), 1U);
  }
  // Each leg in its own colour: three waypoint dots in the first, four in the second.
  const auto in_colour = [&](const std::string& name, const std::string& css_class,
                             const std::string& attribute, const std::string& colour) {
    return figure.count([&](const Element& element) {
      return element.name == name && element["class"] == css_class &&
             element[attribute] == colour && element.inside("top-view");
    });
  };
  EXPECT_EQ(in_colour("circle", "waypoint", "fill", "#1f77b4"), 3U);
  EXPECT_EQ(in_colour("circle", "waypoint", "fill", "#d62728"), 4U);
  EXPECT_EQ(in_colour("polyline", "waypoints", "stroke", "#1f77b4"), 1U);
  EXPECT_EQ(in_colour("polyline", "waypoints", "stroke", "#d62728"), 1U);
  EXPECT_EQ(in_colour("polyline", "tether", "stroke-dasharray", "7 4"), 1U);
  // The shared contact takes the colour of the first leg that lists it.
  EXPECT_EQ(in_colour("polygon", "contact", "fill", "#1f77b4"), 2U);
  EXPECT_EQ(in_colour("polygon", "contact", "fill", "#d62728"), 1U);
}

TEST(MissionFigure, MapsWorldPointsToTheDocumentedPixels) {
  const VoxelMap map = test_map();
  const Document figure = parse_xml(render_mission_figure(test_input(map), test_config()));
  ASSERT_EQ(figure.problem, "");
  const auto waypoint_at = [&](const std::string& panel, const std::string& x,
                               const std::string& y) {
    return figure.count([&](const Element& element) {
      return element["class"] == "waypoint" && element.inside(panel) && element["cx"] == x &&
             element["cy"] == y;
    });
  };
  // Top view: s = 500 px / 5 m = 100 px/m; (1.25, 0.5) -> ((1.25 + 1) s, (2 - 0.5) s).
  EXPECT_EQ(waypoint_at("top-view", "225.00", "150.00"), 1U);
  // The first leg's polyline: (-0.5, -1.5) -> (50, 350), then (2, 1) -> (300, 100).
  EXPECT_EQ(polyline_points(figure, "waypoints", "top-view"),
            "50.00,350.00 225.00,150.00 300.00,100.00");
  // Side view: the top panel is 400 px tall, so 0.6 * 400 px over 2.5 m gives t = 96 px/m
  // (less than s); (1.25, z = 1) -> ((1.25 + 1) t, (2.5 - 1) t) = (216, 144).
  EXPECT_EQ(waypoint_at("side-view", "216.00", "144.00"), 1U);
  EXPECT_EQ(polyline_points(figure, "waypoints", "side-view"),
            "48.00,144.00 216.00,144.00 288.00,96.00");
  // The panel frames have the sizes the scales give.
  const auto frame = [&](const std::string& panel) {
    return figure.first([&](const Element& element) {
      return element["class"] == "panel-frame" && element.inside(panel);
    });
  };
  ASSERT_NE(frame("top-view"), nullptr);
  ASSERT_NE(frame("side-view"), nullptr);
  EXPECT_EQ((*frame("top-view"))["width"], "500.00");
  EXPECT_EQ((*frame("top-view"))["height"], "400.00");
  EXPECT_EQ((*frame("side-view"))["width"], "480.00");
  EXPECT_EQ((*frame("side-view"))["height"], "240.00");

  // Where the side panel may be as tall as the top one, it keeps the top view's scale.
  MissionFigureConfig tall = test_config();
  tall.side_view_height_ratio = 1.0;
  const Document same_scale = parse_xml(render_mission_figure(test_input(map), tall));
  EXPECT_EQ(polyline_points(same_scale, "waypoints", "side-view"),
            "50.00,150.00 225.00,150.00 300.00,100.00");
}

TEST(MissionFigure, LeavesTheFloorOutOfTheTopViewOnly) {
  const VoxelMap map = test_map();
  const Document figure = parse_xml(render_mission_figure(test_input(map), test_config()));
  ASSERT_EQ(figure.problem, "");
  // Top view shading: 0.7 at the bottom layer up to 1.2 at the top one (k = 4). The floor at
  // k = 0 would be 0.7 * (10, 200, 10) = #078c07; the pillar's top at k = 3 is drawn at
  // 1.075 * (200, 30, 30) = #d72020, the box at k = 1 at 0.825 * (30, 30, 200) = #1818a5.
  EXPECT_EQ(rects_filled(figure, "#078c07", "top-view"), 0U);
  EXPECT_EQ(rects_filled(figure, "#d72020", "top-view"), 1U);
  EXPECT_EQ(rects_filled(figure, "#1818a5", "top-view"), 1U);
  // Side view, shaded by nearness (1.2 at y's first layer): the floor's row is one run of ten
  // 48 px cells in the nearest colour 1.2 * (10, 200, 10) = #0cf00c.
  EXPECT_EQ(figure.count([](const Element& element) {
    return element.name == "rect" && element["fill"] == "#0cf00c" && element["width"] == "480.30" &&
           element.inside("side-view");
  }),
            1U);
  // The legend still names the floor.
  EXPECT_TRUE(has_text(figure, "floor"));

  // An object on the bottom layer that covers less of it is drawn.
  VoxelMap patch = test_map();
  const ObjectId rug = patch.add_object({"rug", {100, 100, 100}, false});
  for (int i = 0; i < 5; ++i) patch.set(Index3(i, 0, 0), rug);
  const Document with_rug = parse_xml(render_mission_figure(test_input(patch), test_config()));
  EXPECT_EQ(rects_filled(with_rug, "#464646", "top-view"), 1U);  // 0.7 * 100
  EXPECT_EQ(rects_filled(with_rug, "#078c07", "top-view"), 0U);  // the floor still left out
}

TEST(MissionFigure, DrawsTheInflatedSpaceButNotTheFloorsBand) {
  const VoxelMap map = test_map();
  InflatedMask mask{map.geometry(), std::vector<std::uint8_t>(map.geometry().voxel_count(), 0)};
  for (std::size_t index = 0; index < mask.blocked.size(); ++index) {
    mask.blocked[index] = map.occupied(index) ? 1 : 0;
  }
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 8; ++j) mask.blocked[map.geometry().index(i, j, 1)] = 1;  // floor band
  }
  mask.blocked[map.geometry().index(5, 3, 2)] = 1;  // beside the pillar
  MissionFigureInput input = test_input(map);
  input.inflated = &mask;
  const Document figure = parse_xml(render_mission_figure(input, test_config()));
  ASSERT_EQ(figure.problem, "");
  const auto band_cells = [&](const std::string& panel) {
    std::vector<const Element*> cells;
    for (const Element& element : figure.elements) {
      if (element.name == "rect" && element.inside("inflated") && element.inside(panel)) {
        cells.push_back(&element);
      }
    }
    return cells;
  };
  // Top: the band's full layer is left out, leaving the one cell beside the pillar, at
  // x = (1.5 + 1) * 100, y = (2 - 2) * 100.
  const std::vector<const Element*> top = band_cells("top-view");
  ASSERT_EQ(top.size(), 1U);
  EXPECT_EQ((*top[0])["x"], "250.00");
  EXPECT_EQ((*top[0])["y"], "200.00");
  // Side: the floor's band as one run the panel's width long, and the cell beside the pillar.
  const std::vector<const Element*> side = band_cells("side-view");
  ASSERT_EQ(side.size(), 2U);
  EXPECT_EQ((*side[0])["width"], "480.30");
  EXPECT_EQ((*side[1])["x"], "240.00");
  EXPECT_TRUE(has_text(figure, "inflated space"));

  InflatedMask wrong = mask;
  wrong.geometry.dims.x() += 1;
  input.inflated = &wrong;
  EXPECT_THROW(render_mission_figure(input, test_config()), std::invalid_argument);
}

// The colour of a "#rrggbb" fill, or nothing for any other fill.
std::optional<Rgb> fill_colour(const Element& element) {
  const std::string fill = element["fill"];
  unsigned red = 0;
  unsigned green = 0;
  unsigned blue = 0;
  if (fill.size() != 7 || std::sscanf(fill.c_str(), "#%2x%2x%2x", &red, &green, &blue) != 3) {
    return std::nullopt;
  }
  return Rgb{static_cast<std::uint8_t>(red), static_cast<std::uint8_t>(green),
             static_cast<std::uint8_t>(blue)};
}

// Map cells (rects outside the inflated band) in `panel` whose fill satisfies `wanted`.
std::size_t cells_where(const Document& document, const std::string& panel,
                        const std::function<bool(const Rgb&)>& wanted) {
  return document.count([&](const Element& element) {
    const std::optional<Rgb> colour = fill_colour(element);
    return element.name == "rect" && element.inside(panel) && !element.inside("inflated") &&
           colour && wanted(*colour);
  });
}

TEST(MissionFigure, SideViewShowsOnlyTheMissionsSlab) {
  // Three walls along x, 1 m tall above the floor: one at the map's near side (y layer j = 0),
  // one at j = 5, one at j = 7. Each colour is told apart from the others' by which channel
  // is zero, at any shade.
  VoxelMap map = test_map();
  const ObjectId near_wall = map.add_object({"near-wall", {250, 0, 250}, false});
  const ObjectId inner_wall = map.add_object({"inner-wall", {250, 250, 0}, false});
  const ObjectId far_wall = map.add_object({"far-wall", {0, 250, 250}, false});
  for (int i = 0; i < 10; ++i) {
    for (int k = 1; k <= 2; ++k) {
      map.set(Index3(i, 0, k), near_wall);
      map.set(Index3(i, 7, k), far_wall);
    }
  }
  for (int i = 0; i < 3; ++i) map.set(Index3(i, 5, 1), inner_wall);
  const auto is_near = [](const Rgb& c) { return c[0] > 0 && c[0] == c[2] && c[1] == 0; };
  const auto is_inner = [](const Rgb& c) { return c[0] > 0 && c[0] == c[1] && c[2] == 0; };
  const auto is_far = [](const Rgb& c) { return c[1] > 0 && c[1] == c[2] && c[0] == 0; };

  // The mission keeps to y in [0.3, 0.7]; with a 0.5 m margin the slab is y in [-0.2, 1.2],
  // which holds the layer centres y = 0.25 (j = 4) and 0.75 (j = 5) only.
  MissionLeg leg;
  leg.label = "narrow";
  leg.waypoints = {{0.0, 0.3, 1.0}, {1.0, 0.7, 1.0}};
  leg.tether = {{-0.5, 0.4, 0.25}, {1.0, 0.7, 1.0}};
  leg.has_viewpoint = true;
  leg.viewpoint = {1.0, 0.7, 1.0};
  leg.task_point = {2.0, 0.5, 0.75};
  leg.task_name = "valve";
  MissionFigureInput input;
  input.map = &map;
  input.reel = {-0.5, 0.4, 0.25};
  input.legs = {leg};
  MissionFigureConfig config = test_config();
  config.side_view_slab_margin = 0.5;

  // An inflated cell beside each outside wall and one inside the slab.
  InflatedMask mask{map.geometry(), std::vector<std::uint8_t>(map.geometry().voxel_count(), 0)};
  mask.blocked[map.geometry().index(2, 0, 3)] = 1;  // above the near wall
  mask.blocked[map.geometry().index(6, 7, 3)] = 1;  // above the far wall
  mask.blocked[map.geometry().index(8, 4, 3)] = 1;  // inside the slab
  input.inflated = &mask;

  const Document figure = parse_xml(render_mission_figure(input, config));
  ASSERT_EQ(figure.problem, "");
  EXPECT_TRUE(has_text(figure, "side view (x right, z up), y in [-0.2, 1.2] m"));
  // The top view shows every wall.
  EXPECT_GE(cells_where(figure, "top-view", is_near), 1U);
  EXPECT_GE(cells_where(figure, "top-view", is_inner), 1U);
  EXPECT_GE(cells_where(figure, "top-view", is_far), 1U);
  // The side view only the one inside the slab: one run of three cells at its back layer
  // (shade 0.7 of two layers: 0.7 * 250 = 175), on row k = 1, z in [0.5, 1].
  EXPECT_EQ(cells_where(figure, "side-view", is_near), 0U);
  EXPECT_EQ(cells_where(figure, "side-view", is_far), 0U);
  ASSERT_EQ(cells_where(figure, "side-view", is_inner), 1U);
  const Element* inner = figure.first([](const Element& element) {
    return element.name == "rect" && element["fill"] == "#afaf00" && element.inside("side-view");
  });
  ASSERT_NE(inner, nullptr);
  EXPECT_EQ((*inner)["x"], "0.00");
  EXPECT_EQ((*inner)["y"], "144.00");  // (2.5 - 1) * 96
  EXPECT_EQ((*inner)["width"], "144.30");
  // The pillar (j = 3) is outside the slab too, at any shade of (200, 30, 30); the box
  // (j = 5) is inside, at the back: 0.7 * (30, 30, 200).
  EXPECT_GE(
      cells_where(figure, "top-view", [](const Rgb& c) { return c[1] > 0 && c[0] > 6 * c[1]; }),
      1U);
  EXPECT_EQ(
      cells_where(figure, "side-view", [](const Rgb& c) { return c[1] > 0 && c[0] > 6 * c[1]; }),
      0U);
  EXPECT_EQ(rects_filled(figure, "#15158c", "side-view"), 1U);
  // The floor stays, at the slab's near layer: 1.2 * (10, 200, 10), one run the panel wide.
  EXPECT_EQ(figure.count([](const Element& element) {
    return element.name == "rect" && element["fill"] == "#0cf00c" && element["width"] == "480.30" &&
           element.inside("side-view");
  }),
            1U);
  // The inflated band follows the slab in the side view: only the cell at i = 8 (x = 384 px);
  // the top view shows all three.
  const auto band_cells = [&](const std::string& panel) {
    return figure.count([&](const Element& element) {
      return element.name == "rect" && element.inside("inflated") && element.inside(panel);
    });
  };
  EXPECT_EQ(band_cells("top-view"), 3U);
  ASSERT_EQ(band_cells("side-view"), 1U);
  const Element* band = figure.first([](const Element& element) {
    return element.name == "rect" && element.inside("inflated") && element.inside("side-view");
  });
  ASSERT_NE(band, nullptr);
  EXPECT_EQ((*band)["x"], "384.00");

  // A slab thinner than a layer shows the one layer holding it: y = 0.6 lies in j = 5.
  config.side_view_slab_margin = 0.0;
  input.reel = {-0.5, 0.6, 0.25};
  input.legs[0].waypoints = {{0.0, 0.6, 1.0}};
  input.legs[0].tether = {};
  input.legs[0].viewpoint = {0.0, 0.6, 1.0};
  input.legs[0].task_point = {1.0, 0.6, 1.0};
  const Document thin = parse_xml(render_mission_figure(input, config));
  ASSERT_EQ(thin.problem, "");
  EXPECT_TRUE(has_text(thin, "side view (x right, z up), y in [0.6, 0.6] m"));
  // One layer: everything is nearest, shade 1.2; the inner wall at 1.2 * 250 = 255 (clamped).
  EXPECT_EQ(rects_filled(thin, "#ffff00", "side-view"), 1U);
  EXPECT_EQ(cells_where(thin, "side-view", is_near), 0U);

  // A mission beyond the map's far side shows the map's last layer, j = 7.
  for (Vec3* point : {&input.reel, &input.legs[0].waypoints[0], &input.legs[0].viewpoint,
                      &input.legs[0].task_point}) {
    point->y() = 9.0;
  }
  const Document beyond = parse_xml(render_mission_figure(input, config));
  ASSERT_EQ(beyond.problem, "");
  EXPECT_TRUE(has_text(beyond, "side view (x right, z up), y in [2.0, 2.0] m"));
  EXPECT_GE(cells_where(beyond, "side-view", is_far), 1U);
  EXPECT_EQ(cells_where(beyond, "side-view", is_inner), 0U);
}

// A task name's box as the figure estimates it (bold 13 px letters 0.62 of the font size wide,
// 0.8 above and 0.25 below the baseline): left, top, right, bottom.
std::array<double, 4> name_box(const Element& name) {
  const double x = std::stod(name["x"]);
  const double y = std::stod(name["y"]);
  return {x, y - 0.8 * 13.0, x + 0.62 * 13.0 * static_cast<double>(name.text.size()),
          y + 0.25 * 13.0};
}

bool boxes_overlap(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

TEST(MissionFigure, KeepsTaskNamesApart) {
  const VoxelMap map = test_map();
  // Three tasks close together on one line, the last near the map's right edge (x = 4).
  MissionFigureInput input;
  input.map = &map;
  const std::vector<std::string> names = {"pass-gap", "grasp-sensor", "read-gauge"};
  const std::vector<double> task_x = {2.9, 3.3, 3.7};
  for (std::size_t task = 0; task < names.size(); ++task) {
    MissionLeg leg;
    leg.label = names[task];
    leg.has_viewpoint = true;
    leg.viewpoint = {0.0, 0.0, 1.5};
    leg.task_point = {task_x[task], 0.5, 1.0};
    leg.task_name = names[task];
    input.legs.push_back(leg);
  }
  const Document figure = parse_xml(render_mission_figure(input, test_config()));
  ASSERT_EQ(figure.problem, "");
  for (const std::string panel : {"top-view", "side-view"}) {
    SCOPED_TRACE(panel);
    std::vector<std::array<double, 4>> labels;
    std::vector<std::array<double, 2>> stars;  // the task stars' centres, from their points
    for (const Element& element : figure.elements) {
      if (!element.inside(panel)) continue;
      if (element["class"] == "task-name") labels.push_back(name_box(element));
      if (element["class"] == "task") {
        double x = 0.0;
        double y = 0.0;
        ASSERT_EQ(std::sscanf(element["points"].c_str(), "%lf,%lf", &x, &y), 2);
        stars.push_back({x, y + 8.0});  // the first corner is the top one, 8 px up
      }
    }
    ASSERT_EQ(labels.size(), 3U);
    ASSERT_EQ(stars.size(), 3U);
    const double panel_width = panel == "top-view" ? 500.0 : 480.0;
    for (std::size_t a = 0; a < labels.size(); ++a) {
      SCOPED_TRACE(names[a]);
      EXPECT_LE(labels[a][2], panel_width);  // the last one turns left of its task
      EXPECT_GE(labels[a][0], 0.0);
      for (std::size_t b = a + 1; b < labels.size(); ++b) {
        EXPECT_FALSE(boxes_overlap(labels[a], labels[b])) << names[b];
      }
      for (const std::array<double, 2>& star : stars) {
        EXPECT_FALSE(
            boxes_overlap(labels[a], {star[0] - 8.0, star[1] - 8.0, star[0] + 8.0, star[1] + 8.0}));
      }
    }
  }
  // One task alone keeps the usual place, above right of its star.
  input.legs.resize(1);
  const Document alone = parse_xml(render_mission_figure(input, test_config()));
  const Element* name = alone.first([](const Element& element) {
    return element["class"] == "task-name" && element.inside("top-view");
  });
  ASSERT_NE(name, nullptr);
  EXPECT_EQ((*name)["x"], "400.00");  // (2.9 + 1) * 100 + 10
  EXPECT_EQ((*name)["y"], "141.00");  // (2 - 0.5) * 100 - 9
}

TEST(MissionFigure, DecimatesTheTrajectoryByTravel) {
  const VoxelMap map = test_map();
  MissionFigureInput input = test_input(map);
  input.legs.resize(1);
  // 18 samples 0.125 m apart along x; with a 0.25 m stride every other one is kept, from the
  // first (x = -0.5) to the 17th, and the last sample too.
  for (int sample = 0; sample < 18; ++sample) {
    input.legs[0].trajectory.push_back({-0.5 + 0.125 * sample, 0.0, 1.0});
  }
  MissionFigureConfig config = test_config();
  config.trajectory_stride = 0.25;
  const std::string points =
      polyline_points(parse_xml(render_mission_figure(input, config)), "trajectory", "top-view");
  EXPECT_EQ(point_count(points), 10U);
  EXPECT_EQ(points.rfind("50.00,200.00 ", 0), 0U);
  EXPECT_NE(points.find(" 250.00,200.00 "), std::string::npos);  // x = 1.5, the 17th sample
  EXPECT_EQ(points.substr(points.size() - 14), " 262.50,200.00");

  config.trajectory_stride = 0.0;  // every sample
  EXPECT_EQ(point_count(polyline_points(parse_xml(render_mission_figure(input, config)),
                                        "trajectory", "top-view")),
            18U);
}

TEST(MissionFigure, EscapesNames) {
  const VoxelMap map = test_map();
  const std::string svg = render_mission_figure(test_input(map), test_config());
  const Document figure = parse_xml(svg);
  ASSERT_EQ(figure.problem, "");
  EXPECT_TRUE(has_text(figure, "pass &lt;gap&gt; &amp; &quot;look&quot;"));
  EXPECT_TRUE(has_text(figure, "inspection &lt;A&gt; &amp; B"));
  EXPECT_TRUE(has_text(figure, "pillar &amp; &lt;post&gt; *"));
  // The task name, in both panels.
  EXPECT_EQ(figure.count([](const Element& element) {
    return element["class"] == "task-name" &&
           element.text == "valve &lt;3&gt; &amp; &apos;gauge&apos;";
  }),
            2U);
  EXPECT_EQ(svg.find("<gap>"), std::string::npos);
  EXPECT_EQ(svg.find("<3>"), std::string::npos);
  EXPECT_EQ(svg.find("<post>"), std::string::npos);
}

TEST(MissionFigure, EmptyLegsGiveJustTheMap) {
  const VoxelMap map = test_map();
  MissionFigureInput input;
  input.map = &map;
  const Document figure = parse_xml(render_mission_figure(input, test_config()));
  ASSERT_EQ(figure.problem, "");
  EXPECT_EQ(figure.count("polyline", ""), 0U);
  EXPECT_EQ(figure.count("circle", "waypoint"), 0U);
  EXPECT_EQ(figure.count("polygon", "contact"), 1U);  // the legend's key only
  EXPECT_EQ(figure.count("circle", "reel"), 3U);      // both panels and the legend
  EXPECT_EQ(rects_filled(figure, "#d72020", "top-view"), 1U);
  EXPECT_TRUE(has_text(figure, "mission"));  // the default title
  EXPECT_TRUE(has_text(figure, "side view (x right, z up), y in [-2.0, 2.0] m"));  // whole map
  EXPECT_EQ(rects_filled(figure, "#0cf00c", "side-view"), 1U);  // the floor, nearest layer
  EXPECT_FALSE(has_text(figure, "legs"));
  EXPECT_TRUE(has_text(figure, "markers"));
}

TEST(MissionFigure, RejectsMisuse) {
  const VoxelMap map = test_map();
  EXPECT_THROW(render_mission_figure(MissionFigureInput{}), std::invalid_argument);
  MissionFigureInput input = test_input(map);
  MissionFigureConfig config = test_config();
  config.panel_width_pixels = 0.0;
  EXPECT_THROW(render_mission_figure(input, config), std::invalid_argument);
  config = test_config();
  config.trajectory_stride = -1.0;
  EXPECT_THROW(render_mission_figure(input, config), std::invalid_argument);
  config = test_config();
  config.side_view_height_ratio = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(render_mission_figure(input, config), std::invalid_argument);
  config = test_config();
  config.side_view_slab_margin = -0.1;
  EXPECT_THROW(render_mission_figure(input, config), std::invalid_argument);
  config.side_view_slab_margin = std::numeric_limits<double>::infinity();
  EXPECT_THROW(render_mission_figure(input, config), std::invalid_argument);
  input.legs[1].waypoints[2].y() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(render_mission_figure(input, test_config()), std::invalid_argument);
  const VoxelMap empty;
  input = test_input(empty);
  input.legs.clear();
  EXPECT_THROW(render_mission_figure(input, test_config()), std::invalid_argument);
}

TEST(MissionFigure, SampleMission) {
  const GridGeometry geometry = make_grid_geometry(Vec3(0.0, 0.0, 0.0), Vec3(6.0, 4.0, 2.5), 0.1);
  VoxelMap map(geometry);
  rasterize(GroundPrimitive{0.05}, map.add_object({"floor", {170, 170, 170}, false}), map);
  const ObjectId wall = map.add_object({"wall", {150, 110, 80}, false});
  rasterize(BoxPrimitive{{3.0, 0.9, 1.0}, {0.2, 1.8, 2.0}, 0.0}, wall, map);
  rasterize(BoxPrimitive{{3.0, 3.6, 1.0}, {0.2, 0.8, 2.0}, 0.0}, wall, map);
  rasterize(CylinderPrimitive{{2.2, 2.4, 0.0}, 0.2, 2.0},
            map.add_object({"blue-column", {40, 90, 200}, true}), map);
  rasterize(BoxPrimitive{{4.8, 1.0, 0.4}, {0.6, 0.6, 0.8}, 0.3},
            map.add_object({"crate", {200, 150, 40}, false}), map);
  const InflatedMask mask = inflate_obstacles(map, compute_distance_field(map), 0.25);

  const Vec3 reel(0.6, 0.6, 0.3);
  MissionLeg out;
  out.label = "pass-gap";
  out.waypoints = {
      {0.6, 0.6, 1.0}, {1.6, 1.6, 1.2}, {2.6, 2.75, 1.2}, {3.5, 2.75, 1.2}, {4.6, 2.4, 1.0}};
  out.contacts = {{2.35, 2.6, 1.1}};
  out.tether = {reel, {2.35, 2.6, 1.1}, out.waypoints.back()};
  out.has_viewpoint = true;
  out.viewpoint = out.waypoints.back();
  out.task_point = {5.2, 1.3, 0.8};
  out.task_name = "gauge";
  // The flown path: the waypoints every centimetre, wandering a few centimetres about them.
  for (std::size_t w = 0; w + 1 < out.waypoints.size(); ++w) {
    const Vec3 from = out.waypoints[w];
    const Vec3 to = out.waypoints[w + 1];
    const int steps = static_cast<int>(std::ceil((to - from).norm() / 0.01));
    for (int step = 0; step < steps; ++step) {
      const double t = static_cast<double>(step) / steps;
      const double wander = 0.05 * std::sin(2.0 * std::numbers::pi * 0.01 *
                                            static_cast<double>(out.trajectory.size()));
      out.trajectory.push_back(from + t * (to - from) + Vec3(wander, -wander, 0.5 * wander));
    }
  }
  MissionLeg back;
  back.label = "return";
  back.waypoints = {
      out.waypoints.back(), {3.6, 2.55, 1.5}, {2.7, 2.55, 1.5}, {1.4, 1.4, 1.3}, {0.6, 0.6, 1.0}};
  back.contacts = out.contacts;
  back.tether = {reel, back.waypoints.back()};

  MissionFigureInput input;
  input.map = &map;
  input.inflated = &mask;
  input.reel = reel;
  input.legs = {out, back};
  input.title = "mission: inspect the gauge behind the wall";
  const std::string svg = render_mission_figure(input);
  const Document figure = parse_xml(svg);
  EXPECT_EQ(figure.problem, "");
  EXPECT_EQ(figure.count("polygon", "contact", "top-view"), 1U);
  EXPECT_EQ(rects_filled(figure, "#777777", "top-view"), 0U);  // 0.7 * 170: no floor from above
  // 1.2 * 170: the floor, nearest the viewer, in two runs either side of the wall.
  EXPECT_EQ(rects_filled(figure, "#cccccc", "side-view"), 2U);
  if (const char* path = std::getenv("TAVA_FIGURE_SAMPLE")) {
    std::ofstream(path) << svg;
  }
}

}  // namespace
}  // namespace tava
