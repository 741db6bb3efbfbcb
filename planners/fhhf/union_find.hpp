// Disjoint sets over dense ids, with path halving; used by the groupers to close conflicts and
// reachability overlaps transitively.
#pragma once

#include <algorithm>
#include <numeric>
#include <span>
#include <utility>
#include <vector>

namespace mapfbench::fhhf {

class UnionFind {
 public:
  void reset(int n) {
    parent_.resize(size_t(n));
    std::iota(parent_.begin(), parent_.end(), 0);
    sets_ = n;
  }
  int sets() const { return sets_; }  // disjoint sets left
  int find(int x) {
    while (parent_[size_t(x)] != x) {
      parent_[size_t(x)] = parent_[size_t(parent_[size_t(x)])];
      x = parent_[size_t(x)];
    }
    return x;
  }
  // The smaller root wins, so the representative of a set is its smallest id (deterministic).
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (b < a) std::swap(a, b);
    parent_[size_t(b)] = a;
    --sets_;
  }
  // Unites the positions of both agents of every conflicting pair inside `agents` (sorted
  // agent ids; the sets are over positions in it). Pairs with an agent outside are skipped.
  void unite_conflicts(std::span<const int> agents,
                       std::span<const std::pair<int, int>> conflicts) {
    for (const auto& [a, b] : conflicts) {
      const auto ia = std::lower_bound(agents.begin(), agents.end(), a);
      const auto ib = std::lower_bound(agents.begin(), agents.end(), b);
      if (ia != agents.end() && *ia == a && ib != agents.end() && *ib == b)
        unite(int(ia - agents.begin()), int(ib - agents.begin()));
    }
  }

 private:
  std::vector<int> parent_;
  int sets_ = 0;
};

}  // namespace mapfbench::fhhf
