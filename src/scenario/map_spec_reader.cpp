#include "scenario/map_spec_reader.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>

#include "tava/core/angles.hpp"
#include "tava/io/file_bytes.hpp"
#include "tava/map/grid_geometry.hpp"

namespace tava {
namespace {

constexpr std::array<const char*, 5> kShapeKeys = {"box", "cylinder", "sphere", "ground", "file"};
constexpr std::array<const char*, 4> kMapFileFormats = {"bt", "ot", "pcd", "ply"};
constexpr int kMaxVisibilityRays = 10000;

// Three positive numbers: a box's edge lengths.
Vec3 positive_vec3(const YamlReader& value) {
  value.vec3();  // shape and finiteness first, for the clearer message
  const std::vector<YamlReader> components = value.items();
  return {components[0].positive_number(), components[1].positive_number(),
          components[2].positive_number()};
}

Primitive read_box(const YamlReader& box) {
  box.expect_keys({"center", "size", "yaw_deg"});
  return BoxPrimitive{
      box.required("center").vec3(), positive_vec3(box.required("size")),
      deg_to_rad(box.optional_or("yaw_deg", 0.0, std::mem_fn(&YamlReader::number)))};
}

Primitive read_cylinder(const YamlReader& cylinder) {
  cylinder.expect_keys({"base", "radius", "height"});
  return CylinderPrimitive{cylinder.required("base").vec3(),
                           cylinder.required("radius").positive_number(),
                           cylinder.required("height").positive_number()};
}

Primitive read_sphere(const YamlReader& sphere) {
  sphere.expect_keys({"center", "radius"});
  return SpherePrimitive{sphere.required("center").vec3(),
                         sphere.required("radius").positive_number()};
}

Primitive read_ground(const YamlReader& ground) {
  ground.expect_keys({"height"});
  return GroundPrimitive{ground.required("height").number()};
}

MapFileSource read_file_source(const YamlReader& file, const std::string& scenario_folder) {
  file.expect_keys({"path", "offset"});
  const YamlReader path = file.required("path");
  MapFileSource source;
  source.path = path.text();
  source.format = file_extension(source.path);
  if (std::find(kMapFileFormats.begin(), kMapFileFormats.end(), source.format) ==
      kMapFileFormats.end()) {
    path.fail(
        "must name an OctoMap (.bt, .ot) or point cloud (.pcd, .ply) file; the format "
        "comes from the extension, got '" +
        source.path + "'");
  }
  source.resolved_path = resolve_scenario_path(scenario_folder, source.path);
  source.offset = file.optional_or("offset", Vec3(Vec3::Zero()), std::mem_fn(&YamlReader::vec3));
  source.line = file.line();
  return source;
}

ObjectSpec read_object(const YamlReader& entry, const std::string& scenario_folder) {
  entry.expect_keys(
      {"name", "colour", "tether_contact", "box", "cylinder", "sphere", "ground", "file"});
  ObjectSpec spec;
  spec.line = entry.line();
  spec.object.name = entry.required("name").text();
  spec.object.colour =
      entry.optional_or("colour", spec.object.colour, std::mem_fn(&YamlReader::colour));
  spec.object.tether_contact_allowed =
      entry.optional_or("tether_contact", false, std::mem_fn(&YamlReader::boolean));

  std::vector<const char*> shapes;
  for (const char* key : kShapeKeys) {
    if (entry.has(key)) {
      shapes.push_back(key);
    }
  }
  if (shapes.size() != 1) {
    entry.fail(shapes.empty() ? "needs a shape: one of box, cylinder, sphere, ground or file"
                              : std::string("has two shapes, ") + shapes[0] + " and " + shapes[1] +
                                    "; give exactly one");
  }
  const std::string shape = shapes.front();
  const YamlReader value = entry.required(shapes.front());
  if (shape == "box") {
    spec.primitive = read_box(value);
  } else if (shape == "cylinder") {
    spec.primitive = read_cylinder(value);
  } else if (shape == "sphere") {
    spec.primitive = read_sphere(value);
  } else if (shape == "ground") {
    spec.primitive = read_ground(value);
  } else {
    spec.file = read_file_source(value, scenario_folder);
  }
  return spec;
}

std::vector<ObjectSpec> read_objects(const YamlReader& objects,
                                     const std::string& scenario_folder) {
  const std::vector<YamlReader> entries = objects.items();
  if (entries.size() > kMaxMapObjects) {
    objects.fail("lists " + std::to_string(entries.size()) + " objects; a map holds at most " +
                 std::to_string(kMaxMapObjects));
  }
  std::vector<ObjectSpec> specs;
  std::map<std::string, std::size_t> index_of_name;
  for (const YamlReader& entry : entries) {
    specs.push_back(read_object(entry, scenario_folder));
    const auto [earlier, inserted] =
        index_of_name.emplace(specs.back().object.name, specs.size() - 1);
    if (!inserted) {
      entry.required("name").fail("'" + specs.back().object.name + "' already names map.objects[" +
                                  std::to_string(earlier->second) + "] (line " +
                                  std::to_string(specs[earlier->second].line) +
                                  "); object names must be unique");
    }
  }
  return specs;
}

VisibilityConfig read_visibility(const YamlReader& visibility) {
  visibility.expect_keys({"rays", "max_range"});
  VisibilityConfig config;
  config.ray_count = visibility.optional_or("rays", config.ray_count, [](const YamlReader& rays) {
    return rays.integer(1, kMaxVisibilityRays);
  });
  config.max_range = visibility.optional_or("max_range", config.max_range,
                                            std::mem_fn(&YamlReader::positive_number));
  return config;
}

}  // namespace

MapSpec read_map_spec(const YamlReader& map, const std::string& scenario_folder) {
  map.expect_keys({"bounds", "resolution", "visibility", "objects"});
  MapSpec spec;
  const YamlReader bounds = map.required("bounds");
  bounds.expect_keys({"min", "max"});
  spec.min_corner = bounds.required("min").vec3();
  const YamlReader max_corner = bounds.required("max");
  spec.max_corner = max_corner.vec3();
  for (int axis = 0; axis < 3; ++axis) {
    if (!(spec.max_corner[axis] > spec.min_corner[axis])) {
      max_corner.fail("must exceed min on every axis, but on " + std::string(1, "xyz"[axis]) +
                      " max is " + std::to_string(spec.max_corner[axis]) + " and min " +
                      std::to_string(spec.min_corner[axis]));
    }
  }
  const YamlReader resolution = map.required("resolution");
  spec.resolution = resolution.positive_number();
  try {
    make_grid_geometry(spec.min_corner, spec.max_corner, spec.resolution);
  } catch (const std::invalid_argument& error) {
    resolution.fail(error.what());  // too many voxels: a units slip, not a real map
  }
  if (const auto visibility = map.optional("visibility")) {
    spec.visibility = read_visibility(*visibility);
  }
  if (const auto objects = map.optional("objects")) {
    spec.objects = read_objects(*objects, scenario_folder);
  }
  return spec;
}

std::string resolve_scenario_path(const std::string& scenario_folder, const std::string& written) {
  const std::filesystem::path path(written);
  return path.is_absolute()
             ? written
             : (std::filesystem::path(scenario_folder) / path).lexically_normal().string();
}

}  // namespace tava
