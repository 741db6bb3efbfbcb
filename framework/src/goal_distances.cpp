// Per-goal lazy BFS tables with a bounded cache of idle ones.
#include "mapfbench/goal_distances.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "mapfbench/error.hpp"

namespace mapfbench {

GoalDistances::GoalDistances(const Grid& grid, std::span<const int32_t> goals, size_t cache_bytes)
    : grid_(&grid),
      compact_(grid.num_passable() < int32_t(kUnknown16)),
      index_(grid.passable_index_data()),
      slot_(goals.size(), kNone),
      slot_of_goal_(size_t(grid.size()), kNone) {
  const size_t table_bytes =
      std::max<size_t>(1, size_t(grid.num_passable()) * (compact_ ? sizeof(uint16_t) : 4));
  idle_cap_ = std::max<size_t>(16, cache_bytes / table_bytes);
  for (size_t a = 0; a < goals.size(); ++a) slot_[a] = acquire(goals[a]);
  // Starting tables is not a cache hit or miss of the run.
  hits_ = misses_ = 0;
}

void GoalDistances::start(Table& t, int32_t goal) {
  t.goal = goal;
  const size_t n = size_t(grid_->num_passable());
  if (compact_)
    t.dist16.assign(n, kUnknown16);
  else
    t.dist32.assign(n, kUnknown);
  const size_t i = size_t(index_[size_t(goal)]);
  if (compact_)
    t.dist16[i] = 0;
  else
    t.dist32[i] = 0;
  t.layer.assign(1, goal);
  t.depth = 0;
  t.complete = false;
  t.refs = 0;
  t.prev = t.next = kNone;
}

int32_t GoalDistances::acquire(int32_t goal) {
  if (goal < 0 || goal >= grid_->size() || !grid_->passable(goal))
    throw Error(fmt::format("goal distances: goal cell {} is not a passable cell", goal));
  int32_t s = slot_of_goal_[size_t(goal)];
  if (s != kNone) {
    ++hits_;
    if (tables_[size_t(s)].refs == 0) unlink_idle(s);
  } else {
    ++misses_;
    if (!free_slots_.empty()) {
      s = free_slots_.back();
      free_slots_.pop_back();
    } else {
      s = int32_t(tables_.size());
      tables_.emplace_back();
    }
    start(tables_[size_t(s)], goal);
    slot_of_goal_[size_t(goal)] = s;
  }
  ++tables_[size_t(s)].refs;
  return s;
}

void GoalDistances::unlink_idle(int32_t s) {
  Table& t = tables_[size_t(s)];
  if (t.prev != kNone)
    tables_[size_t(t.prev)].next = t.next;
  else
    idle_head_ = t.next;
  if (t.next != kNone)
    tables_[size_t(t.next)].prev = t.prev;
  else
    idle_tail_ = t.prev;
  t.prev = t.next = kNone;
  --idle_;
}

void GoalDistances::release(int32_t s) {
  Table& t = tables_[size_t(s)];
  if (--t.refs > 0) return;
  // Most recently used first: eviction takes the tail.
  t.prev = kNone;
  t.next = idle_head_;
  if (idle_head_ != kNone) tables_[size_t(idle_head_)].prev = s;
  idle_head_ = s;
  if (idle_tail_ == kNone) idle_tail_ = s;
  ++idle_;
  while (idle_ > idle_cap_) evict_idle();
}

void GoalDistances::evict_idle() {
  const int32_t s = idle_tail_;
  unlink_idle(s);
  Table& t = tables_[size_t(s)];
  slot_of_goal_[size_t(t.goal)] = kNone;
  t.goal = kNone;
  free_slots_.push_back(s);
  ++evictions_;
}

void GoalDistances::set_goal(int agent, int32_t goal) {
  const int32_t old = slot_[size_t(agent)];
  if (tables_[size_t(old)].goal == goal) return;
  // Acquire before releasing: the new goal's table may be the idle one eviction would take.
  slot_[size_t(agent)] = acquire(goal);
  release(old);
}

template <class D>
void GoalDistances::expand_layer(Table& t, D* dist, D unknown) {
  const D d1 = D(t.depth + 1);
  next_layer_.clear();
  for (const int32_t u : t.layer)
    for (const int32_t v : grid_->neighbors(u)) {
      D& dv = dist[size_t(index_[size_t(v)])];
      if (dv == unknown) {
        dv = d1;
        next_layer_.push_back(v);
      }
    }
  // The buffers trade places, so neither side allocates once both have grown.
  std::swap(t.layer, next_layer_);
  ++t.depth;
  if (t.layer.empty()) t.complete = true;
}

int32_t GoalDistances::expand_until(Table& t, int32_t cell) {
  const size_t i = size_t(index_[size_t(cell)]);
  if (compact_) {
    while (!t.complete && t.dist16[i] == kUnknown16) expand_layer(t, t.dist16.data(), kUnknown16);
    const uint16_t d = t.dist16[i];
    return d == kUnknown16 ? kInf : int32_t(d);
  }
  while (!t.complete && t.dist32[i] == kUnknown) expand_layer(t, t.dist32.data(), kUnknown);
  const int32_t d = t.dist32[i];
  return d == kUnknown ? kInf : d;
}

GoalDistances::Counters GoalDistances::counters() const {
  Counters c;
  c.hits = hits_;
  c.misses = misses_;
  c.evictions = evictions_;
  c.tables = tables_.size() - free_slots_.size();
  c.idle = idle_;
  return c;
}

}  // namespace mapfbench
