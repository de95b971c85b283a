#include "radix_heap.hpp"

#include <gtest/gtest.h>

#include <queue>
#include <random>
#include <utility>

#include "tava/core/random.hpp"

namespace tava::plan_detail {
namespace {

using Pair = std::pair<double, std::uint32_t>;
using PairQueue = std::priority_queue<Pair, std::vector<Pair>, std::greater<>>;

void expect_same_top(RadixHeap& heap, PairQueue& expected) {
  const RadixHeap::Entry got = heap.pop();
  EXPECT_EQ(got.cost, expected.top().first);
  EXPECT_EQ(got.component, expected.top().second);
  expected.pop();
}

// Against std::priority_queue on random Dijkstra-like runs (each push at least the last cost
// popped), with coarse costs so that many are equal and the tie order is exercised, and with
// fine ones spread over many binades.
TEST(RadixHeap, PopsInTheOrderOfAPriorityQueueOfPairs) {
  auto rng = make_rng(31);
  std::uniform_int_distribution<std::uint32_t> component(0, 500);
  std::uniform_int_distribution<int> action(0, 2);
  for (int trial = 0; trial < 40; ++trial) {
    const bool coarse = trial % 2 == 0;
    std::uniform_int_distribution<int> coarse_step(0, 3);
    std::exponential_distribution<double> fine_step(trial % 4 == 1 ? 1.0 : 1e6);
    RadixHeap heap;
    PairQueue expected;
    double last = 0.0;
    for (int n = 0; n < 3000; ++n) {
      if (action(rng) > 0 || expected.empty()) {
        const double cost = coarse ? last + 0.25 * coarse_step(rng) : last + fine_step(rng);
        const std::uint32_t id = component(rng);
        heap.push(cost, id);
        expected.emplace(cost, id);
      } else {
        last = expected.top().first;
        expect_same_top(heap, expected);
      }
      ASSERT_EQ(heap.size(), expected.size());
    }
    while (!expected.empty()) expect_same_top(heap, expected);
    EXPECT_TRUE(heap.empty());
  }
}

TEST(RadixHeap, ZeroAndNegativeZeroAreTiesByComponent) {
  RadixHeap heap;
  heap.push(0.0, 7);
  heap.push(-0.0, 3);
  heap.push(0.0, 5);
  EXPECT_EQ(heap.pop().component, 3U);
  EXPECT_EQ(heap.pop().component, 5U);
  EXPECT_EQ(heap.pop().component, 7U);
}

TEST(RadixHeap, RejectsCostsBelowTheLastPopped) {
  RadixHeap heap;
  heap.push(2.0, 1);
  heap.push(3.0, 2);
  EXPECT_EQ(heap.pop().cost, 2.0);
  EXPECT_THROW(heap.push(1.5, 3), std::invalid_argument);
  EXPECT_THROW(heap.push(-1.0, 3), std::invalid_argument);
  EXPECT_THROW(heap.push(std::nan(""), 3), std::invalid_argument);
  heap.push(2.0, 4);
  EXPECT_EQ(heap.pop().component, 4U);
}

}  // namespace
}  // namespace tava::plan_detail
