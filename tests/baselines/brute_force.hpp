// The exact optimal SOC of a tiny instance by exhaustive joint search, for checking LaCAM*'s
// eventual optimality: Dijkstra over (configuration, set of agents that have finished), where an
// agent on its goal may finish at zero cost and must then stay, and every step costs the number
// of unfinished agents. That is mapfbench's SOC exactly (cost = last arrival at the goal).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <unordered_map>
#include <vector>

#include "mapfbench/instance.hpp"

namespace mapfbench::testing {

// nullopt when no solution exists. Only for a handful of agents on a handful of cells.
inline std::optional<int64_t> brute_force_optimal_soc(const Instance& inst) {
  const Grid& g = *inst.grid;
  const int n = inst.num_agents();
  const uint64_t cells = uint64_t(g.size());
  auto encode = [&](const Config& c, uint32_t mask) {
    uint64_t k = mask;
    for (int i = 0; i < n; ++i) k = k * cells + uint64_t(c[size_t(i)]);
    return k;
  };
  struct Item {
    int64_t cost;
    Config c;
    uint32_t mask;
    bool operator>(const Item& o) const { return cost > o.cost; }
  };
  const uint32_t all = (1u << n) - 1;
  std::unordered_map<uint64_t, int64_t> best;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto push = [&](int64_t cost, const Config& c, uint32_t mask) {
    const uint64_t k = encode(c, mask);
    auto it = best.find(k);
    if (it != best.end() && it->second <= cost) return;
    best[k] = cost;
    open.push({cost, c, mask});
  };
  push(0, inst.starts, 0);
  while (!open.empty()) {
    Item it = open.top();
    open.pop();
    if (best[encode(it.c, it.mask)] < it.cost) continue;
    if (it.mask == all) return it.cost;
    for (int i = 0; i < n; ++i)  // finishing is free
      if (!(it.mask >> i & 1) && it.c[size_t(i)] == inst.goals[size_t(i)])
        push(it.cost, it.c, it.mask | (1u << i));
    const int64_t step = n - __builtin_popcount(it.mask);
    Config next(static_cast<size_t>(n));
    std::function<void(int)> rec = [&](int i) {
      if (i == n) {
        for (int a = 0; a < n; ++a)
          for (int b = a + 1; b < n; ++b) {
            if (next[size_t(a)] == next[size_t(b)]) return;
            if (next[size_t(a)] == it.c[size_t(b)] && next[size_t(b)] == it.c[size_t(a)]) return;
          }
        push(it.cost + step, next, it.mask);
        return;
      }
      next[size_t(i)] = it.c[size_t(i)];
      rec(i + 1);
      if (it.mask >> i & 1) return;  // finished agents stay
      for (int32_t u : g.neighbors(it.c[size_t(i)])) {
        next[size_t(i)] = u;
        rec(i + 1);
      }
    };
    rec(0);
  }
  return std::nullopt;
}

}  // namespace mapfbench::testing
