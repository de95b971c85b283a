#include "tava/core/point_text.hpp"

#include <gtest/gtest.h>

namespace tava {
namespace {

TEST(PointText, WritesMillimetres) {
  EXPECT_EQ(describe_point(Vec3(1.0, -2.5, 0.0004)), "(1.000, -2.500, 0.000)");
  EXPECT_EQ(describe_point(Vec3(0.0125, 3.14159, -0.0006)), "(0.013, 3.142, -0.001)");
}

}  // namespace
}  // namespace tava
