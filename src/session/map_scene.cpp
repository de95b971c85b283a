#include "tava/session/map_scene.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <type_traits>
#include <variant>
#include <vector>

#include "tava/runtime/foxglove_messages.hpp"

namespace tava {
namespace {

constexpr double kGroundSlab = 0.02;  // m: how thick the ground is drawn

FoxgloveColor color_of(const MapObject& object) {
  return {object.colour[0] / 255.0, object.colour[1] / 255.0, object.colour[2] / 255.0, 1.0};
}

void add_primitive(const Primitive& primitive, const MapSpec& spec, const FoxgloveColor& color,
                   ScenePrimitives& out) {
  std::visit(
      [&](const auto& shape) {
        using Shape = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<Shape, BoxPrimitive>) {
          out.cubes.push_back(cube_primitive(shape.center, shape.size, shape.yaw, color));
        } else if constexpr (std::is_same_v<Shape, CylinderPrimitive>) {
          out.cylinders.push_back(
              cylinder_primitive(shape.base_center + Vec3(0.0, 0.0, 0.5 * shape.height),
                                 2.0 * shape.radius, shape.height, color));
        } else if constexpr (std::is_same_v<Shape, SpherePrimitive>) {
          out.spheres.push_back(sphere_primitive(shape.center, 2.0 * shape.radius, color));
        } else {
          const Vec3 extent = spec.max_corner - spec.min_corner;
          const Vec3 center = 0.5 * (spec.min_corner + spec.max_corner);
          out.cubes.push_back(
              cube_primitive(Vec3(center.x(), center.y(), shape.height - 0.5 * kGroundSlab),
                             Vec3(extent.x(), extent.y(), kGroundSlab), 0.0, color));
        }
      },
      primitive);
}

// The voxels of object `id` with at least one face on a voxel that is not the object's.
void add_surface_voxels(const VoxelMap& map, ObjectId id, const FoxgloveColor& color,
                        std::size_t max_cubes, const std::string& name, ScenePrimitives& out) {
  const GridGeometry& grid = map.geometry();
  const std::array<Index3, 6> faces = {Index3(1, 0, 0),  Index3(-1, 0, 0), Index3(0, 1, 0),
                                       Index3(0, -1, 0), Index3(0, 0, 1),  Index3(0, 0, -1)};
  std::size_t left_out = 0;
  for (int k = 0; k < grid.dims.z(); ++k) {
    for (int j = 0; j < grid.dims.y(); ++j) {
      for (int i = 0; i < grid.dims.x(); ++i) {
        const Index3 voxel(i, j, k);
        if (map.object_at(voxel) != id) continue;
        bool surface = false;
        for (const Index3& face : faces) {
          const Index3 next = voxel + face;
          surface = surface || !grid.contains(next) || map.object_at(next) != id;
        }
        if (!surface) continue;
        if (out.cubes.size() >= max_cubes) {
          ++left_out;
          continue;
        }
        out.cubes.push_back(
            cube_primitive(grid.center(voxel), Vec3::Constant(grid.resolution), 0.0, color));
      }
    }
  }
  if (left_out > 0) {
    spdlog::warn("map scene: {} shows {} surface voxels; {} more are left out", name, max_cubes,
                 left_out);
  }
}

}  // namespace

nlohmann::json map_scene(const MapSpec& spec, const VoxelMap& map, std::size_t max_voxel_cubes) {
  std::vector<nlohmann::json> entities;
  for (const ObjectSpec& object : spec.objects) {
    ScenePrimitives primitives;
    const FoxgloveColor color = color_of(object.object);
    if (object.primitive) {
      add_primitive(*object.primitive, spec, color, primitives);
    } else {
      for (std::size_t n = 0; n < map.object_count(); ++n) {
        if (map.objects()[n].name != object.object.name) continue;
        add_surface_voxels(map, static_cast<ObjectId>(n + 1), color, max_voxel_cubes,
                           object.object.name, primitives);
      }
    }
    entities.push_back(scene_entity(0.0, "map/" + object.object.name, primitives));
  }
  return scene_update(entities);
}

}  // namespace tava
