#include "tava/io/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tava {
namespace {

TEST(NumberText, RealsAreStrict) {
  EXPECT_EQ(parse_real("1"), 1.0);
  EXPECT_EQ(parse_real("-2.5e3"), -2500.0);
  EXPECT_EQ(parse_real("+0.25"), 0.25);
  EXPECT_TRUE(std::isnan(*parse_real("nan")));
  EXPECT_TRUE(std::isinf(*parse_real("inf")));
  EXPECT_FALSE(parse_real(""));
  EXPECT_FALSE(parse_real("1.5m"));
  EXPECT_FALSE(parse_real(" 1"));
  EXPECT_FALSE(parse_real("1,5"));
  EXPECT_FALSE(parse_real("++1"));
  EXPECT_FALSE(parse_real("1e999"));
}

TEST(NumberText, IntegersRefuseOverflowAndSigns) {
  EXPECT_EQ(parse_signed("-42"), -42);
  EXPECT_EQ(parse_unsigned("18446744073709551615"), UINT64_MAX);
  EXPECT_FALSE(parse_unsigned("18446744073709551616"));
  EXPECT_FALSE(parse_unsigned("-1"));
  EXPECT_FALSE(parse_signed("3.0"));
}

TEST(NumberText, QuotedTextIsShortAndPrintable) {
  const std::string quoted_text = tava::quoted(std::string("a\0b\x01", 4) + std::string(500, 'x'));
  EXPECT_LT(quoted_text.size(), 200U);
  EXPECT_EQ(quoted_text.find('\0'), std::string::npos);
  EXPECT_EQ(quoted_text.find('\x01'), std::string::npos);
}

}  // namespace
}  // namespace tava
