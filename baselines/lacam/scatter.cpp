// Space-utilisation paths (Engineering LaCAM*, AAMAS-24): collision-averse bounded A* passes.
#include "baselines/lacam/scatter.hpp"

#include <algorithm>
#include <numeric>
#include <queue>

#include "baselines/lacam/collision_counter.hpp"
#include "mapfbench/rng.hpp"

namespace mapfbench::baselines {

Scatter::Scatter(const Instance& instance, DistanceTable& dist, int margin, uint64_t seed)
    : instance_(&instance),
      dist_(&dist),
      margin_(margin),
      seed_(seed),
      next_(size_t(instance.num_agents())),
      parent_(size_t(instance.grid->size()), -1),
      closed_stamp_(size_t(instance.grid->size()), 0) {}

bool Scatter::plan(int agent, const CollisionCounter& table, Path& out, const Budget& budget) {
  const Grid& g = *instance_->grid;
  const int32_t start = instance_->starts[size_t(agent)];
  const int32_t goal = instance_->goals[size_t(agent)];
  const int32_t bound = dist_->get(agent, start) + margin_;
  // Spatial A* (one visit per cell) ordered by collisions, then f, then depth.
  struct Node {
    int32_t collisions, f, g, cell, parent;
  };
  auto worse = [](const Node& a, const Node& b) {
    if (a.collisions != b.collisions) return a.collisions > b.collisions;
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.cell > b.cell;
  };
  std::priority_queue<Node, std::vector<Node>, decltype(worse)> open(worse);
  if (++stamp_ == 0) {
    std::fill(closed_stamp_.begin(), closed_stamp_.end(), 0);
    stamp_ = 1;
  }
  open.push({0, dist_->get(agent, start), 0, start, -1});
  int64_t expanded = 0;
  while (!open.empty()) {
    const Node n = open.top();
    open.pop();
    if (closed_stamp_[size_t(n.cell)] == stamp_) continue;
    closed_stamp_[size_t(n.cell)] = stamp_;
    parent_[size_t(n.cell)] = n.parent;
    if (n.cell == goal) {
      out.clear();
      for (int32_t c = goal; c != -1; c = parent_[size_t(c)]) out.push_back(c);
      std::reverse(out.begin(), out.end());
      return true;
    }
    if ((++expanded & 255) == 0 && budget.expired()) return false;
    for (int32_t u : g.neighbors(n.cell)) {
      if (u == start || closed_stamp_[size_t(u)] == stamp_) continue;
      const int32_t du = dist_->get(agent, u);
      if (n.g + 1 + du > bound) continue;
      open.push({n.collisions + table.cost(n.cell, u, n.g), n.g + 1 + du, n.g + 1, u, n.cell});
    }
  }
  return false;
}

void Scatter::build(const Budget& budget, int max_passes) {
  build_some(budget, max_passes);
  finish();
}

bool Scatter::build_some(const Budget& budget, int max_passes) {
  const int n = instance_->num_agents();
  if (!started_) {
    started_ = true;
    paths_.assign(static_cast<size_t>(n), Path{});
    table_.emplace(*instance_->grid);
    rng_.emplace(counter_hash(seed_, 0, 0, RngPurpose::lacam, 7));
    order_.resize(static_cast<size_t>(n));
    std::iota(order_.begin(), order_.end(), 0);
    passes_ = 0;
  }
  if (done_) return true;
  for (; passes_ < max_passes; ++passes_) {
    if (!shuffled_) {
      std::shuffle(order_.begin(), order_.end(), *rng_);
      shuffled_ = true;
    }
    for (; next_agent_ < order_.size(); ++next_agent_) {
      if (budget.expired()) return false;
      const int i = order_[next_agent_];
      table_->remove(i, paths_[size_t(i)]);
      const bool planned = plan(i, *table_, fresh_, budget);
      if (planned) paths_[size_t(i)] = fresh_;
      table_->add(i, paths_[size_t(i)]);
      if (!planned && budget.expired()) return false;  // cut inside its search: again next call
    }
    next_agent_ = 0;
    shuffled_ = false;
    const int64_t c = table_->collisions();
    if (initial_collisions_ == -1) initial_collisions_ = c;
    if (best_collisions_ == -1 || c < best_collisions_) {
      best_collisions_ = c;
      best_ = paths_;
    }
    // Stop once a pass (after the second) no longer reduces collisions, or none are left.
    if (c == 0 || (passes_ >= 1 && c >= last_)) {
      ++passes_;
      break;
    }
    last_ = c;
  }
  done_ = true;
  return true;
}

void Scatter::finish() {
  const int n = instance_->num_agents();
  if (best_.empty()) best_ = paths_;  // cut in the first pass: use what exists
  final_collisions_ = best_collisions_;
  for (int i = 0; i < n; ++i) {
    auto& nx = next_[size_t(i)];
    nx.clear();
    const Path& p = best_[size_t(i)];
    for (size_t t = 0; t + 1 < p.size(); ++t) nx.push_back({p[t], p[t + 1]});
    std::sort(nx.begin(), nx.end());
  }
}

int32_t Scatter::preferred(int agent, int32_t cell) const {
  const auto& nx = next_[size_t(agent)];
  auto it = std::lower_bound(nx.begin(), nx.end(), std::pair<int32_t, int32_t>{cell, -1});
  return it != nx.end() && it->first == cell ? it->second : -1;
}

}  // namespace mapfbench::baselines
