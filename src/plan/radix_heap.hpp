// A monotone priority queue of (cost, component) entries for the searches in `plan` (a radix
// heap: buckets by the highest bit in which a key differs from the last one popped). It pops
// in the order of std::priority_queue over std::pair<double, std::uint32_t> with
// std::greater: least cost first, equal costs (0 and -0 alike) by the smaller component, as
// long as no cost pushed is below the last one popped, which a Dijkstra search with
// non-negative step costs guarantees. Pushing one below throws std::invalid_argument.
// Private to `plan`.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace tava::plan_detail {

class RadixHeap {
 public:
  struct Entry {
    double cost = 0.0;
    std::uint32_t component = 0;
    std::uint32_t payload = 0;  // carried along, never compared
  };

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  // `cost` must be a number >= 0 and not below the last cost popped.
  void push(double cost, std::uint32_t component, std::uint32_t payload = 0) {
    if (!(cost >= 0.0)) throw std::invalid_argument("RadixHeap: a cost below zero or NaN");
    const std::uint64_t key = key_of(cost);
    if (key < last_) throw std::invalid_argument("RadixHeap: a cost below the last one popped");
    place({cost, component, payload}, key);
    ++size_;
  }

  // Removes and returns the least entry; the heap must not be empty.
  Entry pop() {
    std::vector<Entry>& ties = buckets_[0];
    if (ties.empty()) {
      std::size_t bucket = 1;
      while (buckets_[bucket].empty()) ++bucket;
      std::vector<Entry>& spill = buckets_[bucket];
      std::uint64_t least = key_of(spill.front().cost);
      for (const Entry& entry : spill) least = std::min(least, key_of(entry.cost));
      last_ = least;
      // Every entry of the bucket goes to a lower one; those equal to the least to bucket 0.
      for (const Entry& entry : spill) place(entry, key_of(entry.cost));
      spill.clear();
    }
    std::pop_heap(ties.begin(), ties.end(), LaterComponent{});
    const Entry least = ties.back();
    ties.pop_back();
    --size_;
    return least;
  }

 private:
  static constexpr std::size_t kBuckets = 65;  // bucket b > 0: the keys whose highest bit
                                               // differing from the last key is bit b - 1
  // Non-negative doubles order as their bit patterns; + 0.0 makes -0 into 0.
  static std::uint64_t key_of(double cost) { return std::bit_cast<std::uint64_t>(cost + 0.0); }
  // Bucket 0 is a heap by component (all its keys are equal), the others unordered.
  struct LaterComponent {
    bool operator()(const Entry& a, const Entry& b) const { return a.component > b.component; }
  };
  void place(const Entry& entry, std::uint64_t key) {
    const auto bucket = static_cast<std::size_t>(std::bit_width(key ^ last_));
    buckets_[bucket].push_back(entry);
    if (bucket == 0) std::push_heap(buckets_[0].begin(), buckets_[0].end(), LaterComponent{});
  }

  std::array<std::vector<Entry>, kBuckets> buckets_;
  std::uint64_t last_ = 0;  // the key of the last entry popped (the least key, initially)
  std::size_t size_ = 0;
};

}  // namespace tava::plan_detail
