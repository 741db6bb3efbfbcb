// The closed set of a space-time search over complete paths (plan_to_goal): which (cell, t) were
// expanded. A flat bit array gives every passable cell the times 0..times()-1 (1024, in two cache
// lines, unless the map is so large that this would pass kMaxWords); later times go to a
// SpaceTimeHash. A cell's bits are valid only when its stamp is the current
// search's (they are cleared on the search's first visit), so a new search costs O(1). Where a
// hash over the same nodes probes a fresh cache line per lookup, the searches of one path mostly
// touch a few cells' lines: a search that waits (a goal still crossed by others) closes one cell
// at many consecutive times.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "mapfbench/grid.hpp"
#include "mapfbench/kernels/space_time_hash.hpp"

namespace mapfbench::kernels {

class SpaceTimeClosedSet {
 public:
  static constexpr int kMaxTimes = 1024;                // per cell: 16 words, 128 bytes
  static constexpr size_t kMaxWords = size_t(1) << 20;  // 8 MB for the whole bit array

  // Empties the set for a search on `grid` with times 0..max_t.
  void reset(const Grid& grid, int max_t) {
    const int32_t cells = grid.num_passable();
    index_ = grid.passable_index_data();
    if (cells_ != cells) {
      cells_ = cells;
      words_per_cell_ = kMaxTimes / 64;
      while (words_per_cell_ > 1 && size_t(cells) * size_t(words_per_cell_) > kMaxWords)
        words_per_cell_ /= 2;
      // Over-allocated by one line so that each cell's words start on a 64-byte boundary.
      storage_ = std::make_unique<uint64_t[]>(size_t(cells) * size_t(words_per_cell_) + 8);
      const auto addr = reinterpret_cast<uintptr_t>(storage_.get());
      words_ = storage_.get() + ((64 - addr % 64) % 64) / sizeof(uint64_t);
      stamps_.assign(size_t(cells), 0);
      stamp_ = 0;
    }
    if (++stamp_ == 0) {  // wrapped after 2^32 searches: forget every stamp
      std::fill(stamps_.begin(), stamps_.end(), 0);
      stamp_ = 1;
    }
    if (max_t >= times() || overflow_.size() > 0) overflow_.reset(max_t, 64);
  }
  // The times each cell holds in the bit array (the rest go to the hash).
  int times() const { return words_per_cell_ * 64; }

  // Adds (cell, t); false when it was already there.
  bool insert(int32_t cell, int t) {
    if (t >= times()) return overflow_.insert(cell, t, 0) == SpaceTimeHash::kNone;
    const auto i = size_t(index_[size_t(cell)]);
    uint64_t* words = words_ + i * size_t(words_per_cell_);
    if (stamps_[i] != stamp_) {
      stamps_[i] = stamp_;
      std::fill(words, words + words_per_cell_, 0);
    }
    uint64_t& w = words[t >> 6];
    const uint64_t bit = uint64_t(1) << (t & 63);
    if (w & bit) return false;
    w |= bit;
    return true;
  }

  bool contains(int32_t cell, int t) const {
    if (t >= times()) return overflow_.size() > 0 && overflow_.get(cell, t) != SpaceTimeHash::kNone;
    const auto i = size_t(index_[size_t(cell)]);
    if (stamps_[i] != stamp_) return false;
    return (words_[i * size_t(words_per_cell_) + size_t(t >> 6)] >> (t & 63)) & 1;
  }

  // Entries at times beyond the bit array (for tests and measurements).
  size_t overflow_size() const { return overflow_.size(); }

 private:
  int32_t cells_ = -1;
  int words_per_cell_ = 1;
  const int32_t* index_ = nullptr;  // the grid's passable index: cell -> bit array row
  std::unique_ptr<uint64_t[]> storage_;
  uint64_t* words_ = nullptr;
  std::vector<uint32_t> stamps_;  // per passable cell: the search whose times its bits hold
  uint32_t stamp_ = 0;
  SpaceTimeHash overflow_;
};

}  // namespace mapfbench::kernels
