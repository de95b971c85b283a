// An array of fixed size whose pages are allocated, and filled, on the first write (the storage
// of RiskField).
//
// The min-risk search keeps 27 components per voxel (about 200 MB on disaster-city's grid),
// but a search that stops early touches a few hundred voxels: filling the whole arrays up
// front cost it most of its time in page faults. Reads of a page never written return the
// fill value without allocating it.
#pragma once

#include <cstddef>
#include <vector>

namespace tava {

template <typename T, std::size_t kPageSize>
class PagedArray {
 public:
  PagedArray() = default;
  PagedArray(std::size_t size, const T& fill)
      : size_(size), fill_(fill), pages_((size + kPageSize - 1) / kPageSize) {}

  std::size_t size() const { return size_; }
  static constexpr std::size_t page_size() { return kPageSize; }

  // The value at `index` (< size()); the fill value where nothing was written.
  T get(std::size_t index) const {
    const std::vector<T>& page = pages_[index / kPageSize];
    return page.empty() ? fill_ : page[index % kPageSize];
  }
  // The element at `index`, its page allocated and filled if it was not.
  T& at(std::size_t index) { return page_of(index)[index % kPageSize]; }
  // A pointer to `index`'s element valid up to the end of its page: a run of elements that
  // does not cross a page boundary can be read and written through it.
  T* run(std::size_t index) { return page_of(index).data() + index % kPageSize; }
  // Whether the page holding `index` was ever written.
  bool allocated(std::size_t index) const { return !pages_[index / kPageSize].empty(); }

 private:
  std::vector<T>& page_of(std::size_t index) {
    std::vector<T>& page = pages_[index / kPageSize];
    if (page.empty()) {
      page.assign(kPageSize, fill_);
    }
    return page;
  }

  std::size_t size_ = 0;
  T fill_{};
  std::vector<std::vector<T>> pages_;
};

}  // namespace tava
