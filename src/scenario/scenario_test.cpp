#include "tava/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "scenario/scenario_test_support.hpp"
#include "scenario/yaml_document.hpp"
#include "tava/core/error.hpp"
#include "tava/io/file_bytes.hpp"

namespace tava {
namespace {

using testing_support::kValidScenario;
using testing_support::rejects;
using testing_support::with_line;

TEST(ParseScenario, ReadsEverySection) {
  const Scenario scenario = parse_scenario(kValidScenario, "scenarios/test.yaml");
  EXPECT_EQ(scenario.name, "test");
  EXPECT_EQ(scenario.source, "scenarios/test.yaml");
  EXPECT_EQ(scenario.map.min_corner, Vec3(0, 0, -0.1));
  EXPECT_EQ(scenario.map.max_corner, Vec3(4, 3, 2));
  EXPECT_DOUBLE_EQ(scenario.map.resolution, 0.1);
  EXPECT_EQ(scenario.map.visibility.ray_count, 32);
  EXPECT_DOUBLE_EQ(scenario.map.visibility.max_range, 6.0);

  ASSERT_EQ(scenario.map.objects.size(), 4U);
  const ObjectSpec& column = scenario.map.objects[1];
  EXPECT_EQ(column.object.name, "column");
  EXPECT_EQ(column.object.colour, (Rgb{0x1f, 0x5f, 0xd0}));
  EXPECT_TRUE(column.object.tether_contact_allowed);
  EXPECT_EQ(column.line, 8);
  ASSERT_TRUE(column.primitive.has_value());
  const auto& box = std::get<BoxPrimitive>(*column.primitive);
  EXPECT_EQ(box.center, Vec3(2, 1.5, 1));
  EXPECT_EQ(box.size, Vec3(0.4, 0.4, 2));
  EXPECT_DOUBLE_EQ(box.yaw, std::numbers::pi / 2);  // degrees in the file, radians inside

  const ObjectSpec& floor = scenario.map.objects[0];
  EXPECT_EQ(floor.object.colour, (Rgb{128, 128, 128}));  // the default grey
  EXPECT_FALSE(floor.object.tether_contact_allowed);     // contact is opt-in
  EXPECT_DOUBLE_EQ(std::get<GroundPrimitive>(*floor.primitive).height, 0.0);
  const auto& bin = std::get<CylinderPrimitive>(*scenario.map.objects[2].primitive);
  EXPECT_EQ(bin.base_center, Vec3(1, 1, 0));
  EXPECT_DOUBLE_EQ(bin.radius, 0.2);
  EXPECT_DOUBLE_EQ(bin.height, 0.6);
  EXPECT_DOUBLE_EQ(std::get<SpherePrimitive>(*scenario.map.objects[3].primitive).radius, 0.3);

  EXPECT_EQ(scenario.ugv.start.position, Vec3(0.5, 1.5, 0));
  EXPECT_DOUBLE_EQ(scenario.ugv.start.yaw, std::numbers::pi / 2);
  EXPECT_TRUE(scenario.ugv.reel_position().isApprox(Vec3(0.5, 1.3, 0.45)));
  EXPECT_DOUBLE_EQ(scenario.uav.radius, 0.25);
  EXPECT_DOUBLE_EQ(scenario.uav.max_tether_length, 8.0);
  EXPECT_DOUBLE_EQ(scenario.uav.max_elevation_rate, UavSpec{}.max_elevation_rate);  // default

  ASSERT_EQ(scenario.tasks.size(), 2U);
  EXPECT_EQ(scenario.tasks[0].name, "reach");
  EXPECT_EQ(scenario.tasks[0].affordance, "reachability");
  EXPECT_EQ(scenario.tasks[0].point, Vec3(3, 1, 0.5));
  EXPECT_DOUBLE_EQ(scenario.tasks[0].heading, std::numbers::pi / 4);
  EXPECT_EQ(scenario.tasks[0].line, 22);
  EXPECT_DOUBLE_EQ(scenario.tasks[1].heading, 0.0);
  EXPECT_EQ(scenario.find_task("pass"), &scenario.tasks[1]);
  EXPECT_EQ(scenario.find_task("fly"), nullptr);
}

TEST(ParseScenario, OptionalSectionsTakeDefaults) {
  const std::string minimal =
      "name: bare\n"
      "map: {bounds: {min: [0, 0, 0], max: [1, 1, 1]}, resolution: 0.5}\n"
      "ugv: {position: [0.5, 0.5, 0]}\n";
  const Scenario scenario = parse_scenario(minimal, "bare.yaml");
  EXPECT_TRUE(scenario.map.objects.empty());
  EXPECT_TRUE(scenario.tasks.empty());
  EXPECT_EQ(scenario.map.visibility.ray_count, VisibilityConfig{}.ray_count);
  EXPECT_DOUBLE_EQ(scenario.ugv.start.yaw, 0.0);
  EXPECT_EQ(scenario.ugv.reel_offset, Vec3::Zero());
  EXPECT_DOUBLE_EQ(scenario.uav.max_tether_length, UavSpec{}.max_tether_length);
}

// A scenario's risk section picks a profile and overrides parts of it; without one it plans
// with the default, the field profile.
TEST(ParseScenario, RiskSelectsAProfileWithOverrides) {
  EXPECT_EQ(parse_scenario(kValidScenario, "test.yaml").risk.max_risk, RiskConfig{}.max_risk);
  const Scenario paper = parse_scenario(kValidScenario +
                                            "risk:\n"
                                            "  profile: paper\n"
                                            "  max_risk: 0.99\n"
                                            "  elements: {contact_count: {enabled: false}}\n",
                                        "test.yaml");
  const RiskConfig profile = risk_profile(RiskProfile::kPaper);
  EXPECT_EQ(paper.risk.calibration_step, profile.calibration_step);
  EXPECT_EQ(paper.risk.action_length.mapping, profile.action_length.mapping);
  EXPECT_EQ(paper.risk.max_risk, 0.99);
  EXPECT_FALSE(paper.risk.contact_count.enabled);
  EXPECT_TRUE(rejects(kValidScenario + "risk:\n  profile: papr\n", 25,
                      {"key 'risk.profile'", "unknown risk profile 'papr'", "field, paper"}));
  EXPECT_TRUE(rejects(kValidScenario + "risk: {max_risk: 0}\n", 24, {"key 'risk.max_risk'"}));
}

TEST(ParseScenario, ResolvesMapFilesAgainstTheScenarioFolder) {
  const std::string text =
      with_line(13, "    - {name: rubble, file: {path: scans/Rubble.PCD, offset: [1, 2, 3]}}");
  const Scenario scenario = parse_scenario(text, "scenarios/site/test.yaml");
  const ObjectSpec& rubble = scenario.map.objects[3];
  ASSERT_TRUE(rubble.file.has_value());
  EXPECT_FALSE(rubble.primitive.has_value());
  EXPECT_EQ(rubble.file->path, "scans/Rubble.PCD");
  EXPECT_EQ(rubble.file->resolved_path, "scenarios/site/scans/Rubble.PCD");
  EXPECT_EQ(rubble.file->format, "pcd");
  EXPECT_EQ(rubble.file->offset, Vec3(1, 2, 3));
  EXPECT_EQ(rubble.file->line, 13);

  const Scenario absolute =
      parse_scenario(with_line(13, "    - {name: tree, file: {path: /data/site.bt}}"), "a/b.yaml");
  EXPECT_EQ(absolute.map.objects[3].file->resolved_path, "/data/site.bt");
  EXPECT_EQ(absolute.map.objects[3].file->format, "bt");
  EXPECT_EQ(absolute.map.objects[3].file->offset, Vec3::Zero());
}

TEST(ParseScenario, LoadsFromAFile) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "tava_scenario_test_load.yaml";
  std::ofstream(path) << kValidScenario;
  EXPECT_EQ(load_scenario(path.string()).source, path.string());
  std::filesystem::remove(path);
  EXPECT_THROW(load_scenario(path.string()), InputError);  // gone: a clear error, no crash
}

// --- Bad input: every error names the file, the line and the key. ---

TEST(ParseScenarioErrors, EmptyOrCommentOnly) {
  EXPECT_TRUE(rejects("", 1, {"no scenario", "name, map and ugv"}));
  EXPECT_TRUE(rejects("# just a comment\n\n", 1, {"no scenario"}));
  EXPECT_TRUE(rejects("---\n", 1, {"no scenario"}));
}

TEST(ParseScenarioErrors, TopLevelNotAMapping) {
  EXPECT_TRUE(rejects("- a\n- b\n", 1, {"must be a mapping", "got a list"}));
  EXPECT_TRUE(rejects("just words\n", 1, {"must be a mapping", "'just words'"}));
}

TEST(ParseScenarioErrors, YamlSyntax) {
  EXPECT_TRUE(rejects("name: x\nmap: [1, 2\n", 3, {"YAML syntax error"}));
  EXPECT_TRUE(rejects("name: x\n  bad: indent\n", 2, {"YAML syntax error"}));
  EXPECT_TRUE(rejects(kValidScenario + "---\nname: second\n", 24, {"a second document"}));
  // A stray comma once made yaml-cpp's LoadAll loop forever (jbeder/yaml-cpp#1040).
  EXPECT_TRUE(rejects(",", 1, {"stray token"}));
  EXPECT_TRUE(rejects("'x',", 1, {"stray token"}));
}

TEST(ParseScenarioErrors, UnknownKeysAtEveryLevel) {
  EXPECT_TRUE(rejects(kValidScenario + "colr: red\n", 24,
                      {"key 'colr'", "unknown key", "name, map, ugv, uav, tasks"}));
  EXPECT_TRUE(rejects(with_line(4, "  resolutoin: 0.1"), 4,
                      {"key 'map.resolutoin'", "did you mean 'resolution'"}));
  EXPECT_TRUE(rejects(with_line(3, "  bounds: {min: [0, 0, 0], max: [4, 3, 2], mid: [1, 1, 1]}"), 3,
                      {"key 'map.bounds.mid'", "min, max"}));
  EXPECT_TRUE(rejects(with_line(5, "  visibility: {rays: 32, range: 6}"), 5,
                      {"key 'map.visibility.range'", "rays, max_range"}));
  EXPECT_TRUE(rejects(with_line(7, "    - {name: floor, ground: {height: 0}, color: \"#ffffff\"}"),
                      7, {"key 'map.objects[0].color'", "did you mean 'colour'"}));
  EXPECT_TRUE(rejects(with_line(9, "      box: {center: [2, 1.5, 1], size: [1, 1, 1], yaw: 9}"), 9,
                      {"key 'map.objects[1].box.yaw'", "center, size, yaw_deg"}));
  EXPECT_TRUE(rejects(with_line(12, "    - {name: bin, cylinder: {base: [1, 1, 0], r: 0.2}}"), 12,
                      {"key 'map.objects[2].cylinder.r'"}));
  EXPECT_TRUE(rejects(with_line(16, "  yaw: 90"), 16, {"key 'ugv.yaw'", "did you mean 'yaw_deg'"}));
  EXPECT_TRUE(rejects(with_line(19, "  radius_m: 0.25"), 19, {"key 'uav.radius_m'"}));
  EXPECT_TRUE(rejects(with_line(23,
                                "  - {name: pass, affordance: passability, point: [1, 2, 0.5], "
                                "heading: 3}"),
                      23, {"key 'tasks[1].heading'", "did you mean 'heading_deg'"}));
}

TEST(ParseScenarioErrors, DuplicateKeys) {
  EXPECT_TRUE(rejects(with_line(5, "  resolution: 0.2"), 5,
                      {"key 'map.resolution'", "written twice", "line 4"}));
}

TEST(ParseScenarioErrors, WrongTypes) {
  EXPECT_TRUE(rejects(with_line(4, "  resolution: fine"), 4,
                      {"key 'map.resolution'", "must be a number", "'fine'"}));
  EXPECT_TRUE(rejects(with_line(4, "  resolution: \"0.1\""), 4,
                      {"key 'map.resolution'", "must be a number"}));
  EXPECT_TRUE(
      rejects(with_line(4, "  resolution: [0.1]"), 4, {"key 'map.resolution'", "got a list"}));
  EXPECT_TRUE(rejects(with_line(4, "  resolution:"), 4, {"key 'map.resolution'", "got nothing"}));
  EXPECT_TRUE(rejects(with_line(11, "      tether_contact: yes"), 11,
                      {"key 'map.objects[1].tether_contact'", "true or false"}));
  EXPECT_TRUE(rejects(with_line(15, "  position: [0.5, 1.5]"), 15,
                      {"key 'ugv.position'", "three numbers"}));
  EXPECT_TRUE(rejects(with_line(15, "  position: [0.5, 1.5, zero]"), 15,
                      {"key 'ugv.position[2]'", "must be a number"}));
  EXPECT_TRUE(rejects(with_line(1, "name: [a, b]"), 1, {"key 'name'", "non-empty text"}));
  EXPECT_TRUE(rejects(with_line(1, "name: \"\""), 1, {"key 'name'", "non-empty text"}));
  EXPECT_TRUE(rejects(with_line(1, "name: \"a\\tb\""), 1, {"key 'name'", "control characters"}));
  const std::string map_line = "map: {bounds: {min: [0, 0, 0], max: [1, 1, 1]}, resolution: 1";
  const std::string ugv_line = "ugv: {position: [0, 0, 0]}\n";
  EXPECT_TRUE(rejects("name: x\nmap: 5\n" + ugv_line, 2, {"key 'map'", "must be a mapping"}));
  EXPECT_TRUE(rejects("name: x\n" + map_line + "}\n" + ugv_line + "tasks: {reach: 1}\n", 4,
                      {"key 'tasks'", "must be a list"}));
  EXPECT_TRUE(rejects("name: x\n" + map_line + ", objects: 5}\n" + ugv_line, 2,
                      {"key 'map.objects'", "must be a list"}));
  EXPECT_TRUE(rejects(with_line(5, "  visibility: {rays: 1.5}"), 5,
                      {"key 'map.visibility.rays'", "whole number"}));
  EXPECT_TRUE(rejects(with_line(5, "  visibility: {rays: 0}"), 5,
                      {"key 'map.visibility.rays'", "from 1 to"}));
  EXPECT_TRUE(rejects(with_line(7, "    - {? [a]: b, name: floor, ground: {height: 0}}"), 7,
                      {"key 'map.objects[0]'", "plain names"}));
}

TEST(ParseScenarioErrors, ColoursAreQuotedHex) {
  EXPECT_TRUE(rejects(with_line(10, "      colour: \"#1f5fd\""), 10,
                      {"key 'map.objects[1].colour'", "#rrggbb"}));
  EXPECT_TRUE(rejects(with_line(10, "      colour: \"#1f5fzz\""), 10,
                      {"key 'map.objects[1].colour'", "#rrggbb"}));
  // Unquoted, '#' starts a YAML comment and the value is empty: say so.
  EXPECT_TRUE(rejects(with_line(10, "      colour: #1f5fd0"), 10,
                      {"key 'map.objects[1].colour'", "in quotes", "got nothing"}));
}

TEST(ParseScenarioErrors, NonFiniteNumbers) {
  EXPECT_TRUE(rejects(with_line(4, "  resolution: .nan"), 4, {"key 'map.resolution'", "finite"}));
  EXPECT_TRUE(rejects(with_line(4, "  resolution: .inf"), 4, {"key 'map.resolution'", "finite"}));
  EXPECT_TRUE(rejects(with_line(9, "      box: {center: [nan, 1.5, 1], size: [1, 1, 1]}"), 9,
                      {"key 'map.objects[1].box.center[0]'", "finite"}));
  EXPECT_TRUE(rejects(with_line(16, "  yaw_deg: -.inf"), 16, {"key 'ugv.yaw_deg'", "finite"}));
  EXPECT_TRUE(rejects(with_line(19, "  radius: 1e999"), 19, {"key 'uav.radius'", "number"}));
}

TEST(ParseScenarioErrors, NegativeOrZeroSizes) {
  EXPECT_TRUE(rejects(
      with_line(12, "    - {name: bin, cylinder: {base: [1, 1, 0], radius: -0.2, height: 1}}"), 12,
      {"key 'map.objects[2].cylinder.radius'", "positive", "-0.2"}));
  EXPECT_TRUE(rejects(with_line(13, "    - {name: ball, sphere: {center: [3, 2, 0.5], radius: 0}}"),
                      13, {"key 'map.objects[3].sphere.radius'", "positive"}));
  EXPECT_TRUE(rejects(with_line(9, "      box: {center: [2, 1.5, 1], size: [0.4, -0.4, 2]}"), 9,
                      {"key 'map.objects[1].box.size[1]'", "positive"}));
  EXPECT_TRUE(rejects(with_line(4, "  resolution: -1"), 4,
                      {"key 'map.resolution': must be a positive number, got -1"}));
  EXPECT_TRUE(
      rejects(with_line(19, "  radius: -0.3"), 19, {"key 'uav.radius'", "zero or positive"}));
  EXPECT_TRUE(rejects(with_line(20, "  max_tether_length: 0"), 20,
                      {"key 'uav.max_tether_length'", "positive"}));
}

TEST(ParseScenarioErrors, HugeOrInvertedGrids) {
  // A units slip must be an error, not an attempt to allocate the grid.
  EXPECT_TRUE(rejects(with_line(4, "  resolution: 1e-6"), 4, {"key 'map.resolution'", "voxels"}));
  EXPECT_TRUE(rejects(with_line(3, "  bounds: {min: [0, 0, 0], max: [1e300, 1e300, 1e300]}"), 4,
                      {"key 'map.resolution'", "voxels"}));
  EXPECT_TRUE(rejects(with_line(3, "  bounds: {min: [0, 0, 0], max: [4, 3, -1]}"), 3,
                      {"key 'map.bounds.max'", "exceed min", "on z"}));
  EXPECT_TRUE(rejects(with_line(3, "  bounds: {min: [0, 0, 0], max: [0, 3, 1]}"), 3,
                      {"key 'map.bounds.max'", "on x"}));
}

TEST(ParseScenarioErrors, DuplicateNames) {
  EXPECT_TRUE(
      rejects(with_line(13, "    - {name: bin, sphere: {center: [3, 2, 0.5], radius: 0.3}}"), 13,
              {"key 'map.objects[3].name'", "'bin' already names map.objects[2]", "line 12"}));
  EXPECT_TRUE(rejects(with_line(23, "  - {name: reach, affordance: passability, point: [1, 2, 0]}"),
                      23, {"key 'tasks[1].name'", "'reach' already names tasks[0]", "line 22"}));
}

TEST(ParseScenarioErrors, MissingRequiredKeys) {
  EXPECT_TRUE(rejects(with_line(1, "# no name"), 2, {"key 'name'", "required"}));
  EXPECT_TRUE(rejects(with_line(4, "  # no resolution"), 2, {"key 'map.resolution'", "required"}));
  EXPECT_TRUE(rejects(with_line(3, "  # no bounds"), 2, {"key 'map.bounds'", "required"}));
  EXPECT_TRUE(rejects(with_line(15, "  # no position"), 14, {"key 'ugv.position'", "required"}));
  EXPECT_TRUE(rejects(with_line(23, "  - {name: pass, affordance: passability}"), 23,
                      {"key 'tasks[1].point'", "required"}));
  EXPECT_TRUE(rejects(with_line(12, "    - {name: bin}"), 12,
                      {"key 'map.objects[2]'", "needs a shape", "box, cylinder, sphere"}));
  EXPECT_TRUE(rejects(with_line(12, "    - {ground: {height: 0}}"), 12,
                      {"key 'map.objects[2].name'", "required"}));
  EXPECT_TRUE(rejects(with_line(12,
                                "    - {name: bin, ground: {height: 0}, sphere: "
                                "{center: [1, 1, 1], radius: 1}}"),
                      12, {"key 'map.objects[2]'", "two shapes", "give exactly one"}));
  EXPECT_TRUE(rejects(with_line(7, "    - {name: floor, ground: {}}"), 7,
                      {"key 'map.objects[0].ground.height'", "required"}));
}

TEST(ParseScenarioErrors, BadValues) {
  EXPECT_TRUE(rejects(with_line(22, "  - {name: reach, affordance: grasping, point: [3, 1, 0.5]}"),
                      22,
                      {"key 'tasks[0].affordance'",
                       "reachability, passability, manipulability or traversability"}));
  EXPECT_TRUE(rejects(with_line(13, "    - {name: scan, file: {path: scan.xyz}}"), 13,
                      {"key 'map.objects[3].file.path'", ".bt, .ot", ".pcd, .ply"}));
  EXPECT_TRUE(rejects(with_line(13, "    - {name: scan, file: {path: noextension}}"), 13,
                      {"key 'map.objects[3].file.path'"}));
}

TEST(ParseScenarioErrors, HostileTextIsEscapedInMessages) {
  const std::string long_key(500, 'k');
  try {
    parse_scenario(kValidScenario + long_key + ": 1\n", "test.yaml");
    FAIL() << "accepted an unknown key";
  } catch (const InputError& error) {
    EXPECT_LT(std::string(error.what()).size(), 400U) << error.what();
  }
}

TEST(ParseScenarioErrors, DeepNestingIsRefusedBeforeParsing) {
  const std::string deep_flow = "name: " + std::string(100000, '[');
  EXPECT_TRUE(rejects(deep_flow, 1, {"nest deeper than 64"}));
  std::string deep_block = "name: x\nmap:\n";
  for (int level = 0; level < 100; ++level) {
    deep_block += std::string(static_cast<std::size_t>(level + 1), ' ') + "a:\n";
  }
  EXPECT_TRUE(rejects(deep_block, 102, {"nest deeper than 64"}));  // the deepest line
  // Quotes hide brackets from the estimate only while they are open ('' is an escaped quote).
  EXPECT_TRUE(rejects(
      "name: ['a'' ', '[', \"\\\"[\", " + std::string(100, '[') + std::string(101, ']') + "\n", 1,
      {"nest deeper than 64"}));
  EXPECT_EQ(estimate_yaml_nesting("a: ['[[[[', \"]]]]\", {b: [1]}]  # [[[[\n"), 4);
  // A plain scalar that looks like the start of a quote hides the brackets after it from the
  // estimate; yaml-cpp's own depth limit still stops the parser, with the same kind of error.
  EXPECT_TRUE(
      rejects("[a:'x, " + std::string(5000, '[') + std::string(5001, ']'), 1, {"nest too deeply"}));
  std::string compact = "tasks:\n";
  for (int level = 0; level < 100; ++level) {
    compact += "- ";
  }
  EXPECT_TRUE(rejects(compact + "x\n", 2, {"nest deeper than 64"}));
}

TEST(ParseScenarioErrors, OversizeInputIsRefused) {
  const std::string big = kValidScenario + "#" + std::string(2 << 20, 'x') + "\n";
  try {
    parse_scenario(big, "big.yaml");
    FAIL() << "accepted a 2 MiB scenario";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("at most"), std::string::npos) << error.what();
  }
}

TEST(ParseScenarioErrors, NulBytesAreRefused) {
  EXPECT_TRUE(rejects(with_line(3, std::string("  \0", 3)), 3, {"NUL byte"}));
}

// Every prefix of a valid scenario (or every `stride`-th) either loads or is an InputError: never a
// crash, never another exception type.
void expect_every_prefix_loads_or_fails_cleanly(const std::string& text, const std::string& source,
                                                std::size_t stride = 1) {
  int rejected = 0;
  for (std::size_t length = 0; length <= text.size(); length += stride) {
    try {
      parse_scenario(text.substr(0, length), source);
    } catch (const InputError& error) {
      ++rejected;
      ASSERT_EQ(std::string(error.what()).rfind(source + ":", 0), 0U) << error.what();
    }
  }
  EXPECT_GT(rejected, 0);
}

TEST(ParseScenarioErrors, EveryPrefixLoadsOrFailsCleanly) {
  expect_every_prefix_loads_or_fails_cleanly(kValidScenario, "test.yaml");
}

TEST(ParseScenarioErrors, EveryPrefixOfAShippedScenarioLoadsOrFailsCleanly) {
  const std::string path = std::string(TAVA_SOURCE_DIR) + "/scenarios/staircase.yaml";
  // Every third prefix keeps the test quick under the sanitizers; the cuts still land on every
  // kind of token boundary.
  expect_every_prefix_loads_or_fails_cleanly(read_file_bytes(path, 1 << 20), path, 3);
}

TEST(ParseScenario, ViewpointStudyPathsAreResolvedAgainstTheScenarioFolder) {
  const std::string text = kValidScenario +
                           "viewpoint_study:\n"
                           "  viewpoints: ../data/viewpoints.csv\n"
                           "  trials: /abs/trials.csv\n";
  const Scenario scenario = parse_scenario(text, "scenarios/test.yaml");
  ASSERT_TRUE(scenario.viewpoint_study);
  EXPECT_EQ(scenario.viewpoint_study->viewpoints, "data/viewpoints.csv");
  EXPECT_EQ(scenario.viewpoint_study->trials, "/abs/trials.csv");
  EXPECT_EQ(scenario.viewpoint_study->line, 25);
  EXPECT_FALSE(parse_scenario(kValidScenario, "test.yaml").viewpoint_study);
  EXPECT_TRUE(rejects(kValidScenario + "viewpoint_study: {viewpoints: a.csv}\n", 24,
                      {"viewpoint_study", "trials"}));
  EXPECT_TRUE(rejects(
      kValidScenario + "viewpoint_study: {viewpoints: a.csv, trials: b.csv, x: 1}\n", 24, {"x"}));
}

}  // namespace
}  // namespace tava

namespace tava {
namespace {

using testing_support::kValidScenario;
using testing_support::rejects;
using testing_support::with_line;

TEST(ParseScenario, TheAirframeDefaultsWithinTheTolerance) {
  const Scenario scenario = parse_scenario(kValidScenario, "scenarios/test.yaml");
  EXPECT_DOUBLE_EQ(scenario.uav.body_radius, 0.2);  // radius 0.25 there
  EXPECT_DOUBLE_EQ(scenario.uav.tether_margin, UavSpec{}.tether_margin);
  EXPECT_DOUBLE_EQ(scenario.uav.wrap_margin, UavSpec{}.wrap_margin);
  EXPECT_DOUBLE_EQ(scenario.uav.approach_wrap_margin, UavSpec{}.approach_wrap_margin);
  EXPECT_DOUBLE_EQ(scenario.uav.edge_end_margin, UavSpec{}.edge_end_margin);
  const Scenario small = parse_scenario(with_line(19, "  radius: 0.1"), "scenarios/test.yaml");
  EXPECT_DOUBLE_EQ(small.uav.body_radius, 0.1);  // never larger than the tolerance
  const Scenario given =
      parse_scenario(with_line(19,
                               "  radius: 0.4\n  body_radius: 0.15\n  tether_margin: 0\n"
                               "  wrap_margin: 0.05\n  approach_wrap_margin: 0.02\n"
                               "  edge_end_margin: 0"),
                     "scenarios/test.yaml");
  EXPECT_DOUBLE_EQ(given.uav.radius, 0.4);
  EXPECT_DOUBLE_EQ(given.uav.body_radius, 0.15);
  EXPECT_DOUBLE_EQ(given.uav.tether_margin, 0.0);
  EXPECT_DOUBLE_EQ(given.uav.wrap_margin, 0.05);
  EXPECT_DOUBLE_EQ(given.uav.approach_wrap_margin, 0.02);
  EXPECT_DOUBLE_EQ(given.uav.edge_end_margin, 0.0);
  // The default approach margin shrinks under a smaller wrap margin.
  const Scenario tight =
      parse_scenario(with_line(19, "  radius: 0.4\n  wrap_margin: 0.01"), "scenarios/test.yaml");
  EXPECT_DOUBLE_EQ(tight.uav.approach_wrap_margin, 0.01);
  // Contacts on level edges: refused unless the scenario allows them.
  EXPECT_FALSE(scenario.uav.level_edge_contacts);
  const Scenario level = parse_scenario(with_line(19, "  radius: 0.4\n  level_edge_contacts: true"),
                                        "scenarios/test.yaml");
  EXPECT_TRUE(level.uav.level_edge_contacts);
  EXPECT_TRUE(rejects(with_line(19, "  radius: 0.4\n  level_edge_contacts: 2"), 20,
                      {"key 'uav.level_edge_contacts'"}));
}

TEST(ParseScenarioErrors, AirframeAndTetherMargin) {
  EXPECT_TRUE(rejects(with_line(19, "  radius: 0.25\n  body_radius: 0.3"), 20,
                      {"key 'uav.body_radius'", "must not exceed radius"}));
  EXPECT_TRUE(rejects(with_line(19, "  radius: 0.25\n  body_radius: 0"), 20,
                      {"key 'uav.body_radius'", "positive"}));
  EXPECT_TRUE(rejects(with_line(19, "  radius: 0.25\n  tether_margin: -0.1"), 20,
                      {"key 'uav.tether_margin'"}));
  EXPECT_TRUE(rejects(with_line(19, "  radius: 0.25\n  wrap_margin: -0.01"), 20,
                      {"key 'uav.wrap_margin'"}));
  EXPECT_TRUE(rejects(with_line(19, "  radius: 0.25\n  approach_wrap_margin: nan"), 20,
                      {"key 'uav.approach_wrap_margin'"}));
  EXPECT_TRUE(rejects(with_line(19, "  radius: 0.25\n  edge_end_margin: -1"), 20,
                      {"key 'uav.edge_end_margin'"}));
  EXPECT_TRUE(
      rejects(with_line(19, "  radius: 0.25\n  wrap_margin: 0.05\n  approach_wrap_margin: 0.1"), 21,
              {"key 'uav.approach_wrap_margin'", "must not exceed wrap_margin"}));
}

}  // namespace
}  // namespace tava
