#include "tava/core/point_text.hpp"

#include <fmt/format.h>

namespace tava {

std::string describe_point(const Vec3& point) {
  return fmt::format("({:.3f}, {:.3f}, {:.3f})", point.x(), point.y(), point.z());
}

}  // namespace tava
