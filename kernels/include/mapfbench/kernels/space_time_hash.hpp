// An open-addressing map (cell, k) -> agent for offsets k = 0..horizon: the storage of the horizon
// reservation table, of FHHF's conflict detector and the closed set of the space-time A*. Flat
// arrays, linear probing, cleared by walking the slots it used, so a timestep (or a search)
// allocates nothing once the table has grown to the working size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mapfbench::kernels {

class SpaceTimeHash {
 public:
  static constexpr int32_t kNone = -1;

  // `horizon` fixes the key layout (cell * (H + 1) + k).
  void reset(int horizon, size_t expected_entries) {
    width_ = horizon + 1;
    size_t cap = 64;
    while (cap < expected_entries * 2) cap *= 2;
    if (keys_.size() < cap) {
      keys_.assign(cap, -1);
      vals_.assign(cap, kNone);
      mask_ = uint32_t(cap - 1);
      used_.clear();
    } else {
      clear();
    }
  }
  void clear() {
    for (uint32_t i : used_) keys_[i] = -1;
    used_.clear();
  }
  size_t size() const { return used_.size(); }

  int32_t get(int32_t cell, int k) const {
    const int64_t key = int64_t(cell) * width_ + k;
    uint32_t i = hash(key) & mask_;
    while (true) {
      const int64_t kk = keys_[i];
      if (kk == key) return vals_[i];
      if (kk < 0) return kNone;
      i = (i + 1) & mask_;
    }
  }
  // Inserts if absent (or erased); returns the previous occupant (kNone if it was free).
  int32_t insert(int32_t cell, int k, int32_t agent) {
    if ((used_.size() + 1) * 2 > keys_.size()) grow();
    const int64_t key = int64_t(cell) * width_ + k;
    uint32_t i = hash(key) & mask_;
    while (true) {
      const int64_t kk = keys_[i];
      if (kk == key) {
        if (vals_[i] != kNone) return vals_[i];
        vals_[i] = agent;  // an erased entry is free again
        return kNone;
      }
      if (kk < 0) {
        keys_[i] = key;
        vals_[i] = agent;
        used_.push_back(i);
        return kNone;
      }
      i = (i + 1) & mask_;
    }
  }

  // Frees (cell, k). The key stays as a tombstone (its probe chain must not break); get() then
  // answers kNone, and insert() takes the slot again.
  void erase(int32_t cell, int k) {
    const int64_t key = int64_t(cell) * width_ + k;
    uint32_t i = hash(key) & mask_;
    while (true) {
      const int64_t kk = keys_[i];
      if (kk == key) {
        vals_[i] = kNone;
        return;
      }
      if (kk < 0) return;
      i = (i + 1) & mask_;
    }
  }

 private:
  static uint32_t hash(int64_t key) {
    return uint32_t((uint64_t(key) * 0x9e3779b97f4a7c15ULL) >> 32);
  }
  void grow() {
    std::vector<int64_t> keys(keys_.size() * 2, -1);
    std::vector<int32_t> vals(keys.size(), kNone);
    std::vector<uint32_t> used;
    used.reserve(used_.size() * 2);
    const uint32_t mask = uint32_t(keys.size() - 1);
    for (uint32_t s : used_) {
      uint32_t i = hash(keys_[s]) & mask;
      while (keys[i] >= 0) i = (i + 1) & mask;
      keys[i] = keys_[s];
      vals[i] = vals_[s];
      used.push_back(i);
    }
    keys_.swap(keys);
    vals_.swap(vals);
    used_.swap(used);
    mask_ = mask;
  }

  int width_ = 1;
  uint32_t mask_ = 0;
  std::vector<int64_t> keys_;
  std::vector<int32_t> vals_;
  std::vector<uint32_t> used_;
};

}  // namespace mapfbench::kernels
