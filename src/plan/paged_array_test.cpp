#include "tava/plan/paged_array.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "tava/core/random.hpp"

namespace tava {
namespace {

TEST(PagedArray, ReadsTheFillUntilWrittenAndAllocatesOnlyWrittenPages) {
  const double unreached = std::numeric_limits<double>::infinity();
  PagedArray<double, 8> array(30, unreached);  // 4 pages, the last one short
  EXPECT_EQ(array.size(), 30U);
  for (std::size_t index = 0; index < array.size(); ++index) {
    EXPECT_EQ(array.get(index), unreached);
    EXPECT_FALSE(array.allocated(index));
  }
  array.at(9) = 1.5;
  EXPECT_EQ(array.get(9), 1.5);
  EXPECT_TRUE(array.allocated(8));
  EXPECT_TRUE(array.allocated(15));
  EXPECT_EQ(array.get(8), unreached);  // the rest of the page is filled
  EXPECT_FALSE(array.allocated(7));
  EXPECT_FALSE(array.allocated(16));
  // A run within a page, through one pointer.
  double* const run = array.run(24);
  for (int offset = 0; offset < 6; ++offset) {
    run[offset] = offset;
  }
  EXPECT_EQ(array.get(29), 5.0);
  EXPECT_EQ(array.get(23), unreached);
}

TEST(PagedArray, BehavesAsAFilledVectorUnderRandomWrites) {
  Rng rng = make_rng(8);
  std::uniform_int_distribution<std::size_t> index(0, 999);
  std::uniform_int_distribution<std::uint32_t> value(0, 1000);
  std::vector<std::uint32_t> plain(1000, 7);
  PagedArray<std::uint32_t, 27 * 4> paged(1000, 7);
  for (int write = 0; write < 300; ++write) {
    const std::size_t at = index(rng);
    const std::uint32_t written = value(rng);
    plain[at] = written;
    paged.at(at) = written;
  }
  for (std::size_t at = 0; at < plain.size(); ++at) {
    ASSERT_EQ(paged.get(at), plain[at]) << at;
  }
  // Copies are deep.
  PagedArray<std::uint32_t, 27 * 4> copy = paged;
  copy.at(0) = 12345;
  EXPECT_EQ(paged.get(0), plain[0]);
}

}  // namespace
}  // namespace tava
