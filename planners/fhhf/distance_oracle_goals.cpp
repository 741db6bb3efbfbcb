// DistanceOracle::set_goal, for lifelong MAPF: a per-goal cache of reverse resumable A*
// searches, so that an agent whose goal changes neither throws away a search another agent may
// need next nor repeats one that was already done. Kept apart from the search itself: a goal
// change only moves a search between an agent and the cache.
#include <list>
#include <unordered_map>

#include "planners/fhhf/distance_oracle.hpp"

namespace mapfbench::fhhf {

struct DistanceOracle::GoalCache {
  // Memory the cached searches may hold (their tables and open lists).
  static constexpr size_t kMaxBytes = size_t(256) << 20;
  struct Entry {
    Search search;
    std::list<int32_t>::iterator use;  // position in `lru`
    size_t bytes = 0;
  };
  std::unordered_map<int32_t, Entry> by_goal;
  std::list<int32_t> lru;  // most recently stored first
  size_t bytes = 0;
  int64_t hits = 0;

  static size_t bytes_of(const Search& s) {
    return s.owned.capacity() * sizeof(Slot) + s.open.capacity() * sizeof(uint64_t);
  }
};

void DistanceOracle::set_goal(int agent, int32_t goal) {
  if (goals_[size_t(agent)] == goal) return;
  if (!goal_cache_) goal_cache_ = std::make_shared<GoalCache>();
  GoalCache& cache = *goal_cache_;
  Search& s = searches_[size_t(agent)];
  const int32_t old_goal = goals_[size_t(agent)];
  retired_expansions_ += s.expanded;
  s.expanded = 0;
  retired_local_answers_ += s.local_answers;
  retired_local_expanded_ += s.local_expanded;
  s.local_answers = s.local_expanded = 0;
  if (s.table != nullptr && !cache.by_goal.count(old_goal)) {
    // The agent's first table is a slice of the shared slab, which stays the agent's: a cached
    // search owns its table.
    if (s.owned.empty()) {
      s.owned.assign(s.table, s.table + size_t(s.mask) + 1);
      s.table = s.owned.data();
    }
    const size_t bytes = GoalCache::bytes_of(s);
    cache.lru.push_front(old_goal);
    cache.by_goal.emplace(old_goal, GoalCache::Entry{std::move(s), cache.lru.begin(), bytes});
    cache.bytes += bytes;
    while (cache.bytes > GoalCache::kMaxBytes && cache.lru.size() > 1) {
      const auto it = cache.by_goal.find(cache.lru.back());
      cache.bytes -= it->second.bytes;
      cache.by_goal.erase(it);
      cache.lru.pop_back();
    }
  }
  s = Search{};
  goals_[size_t(agent)] = goal;
  if (const auto it = cache.by_goal.find(goal); it != cache.by_goal.end()) {
    s = std::move(it->second.search);
    cache.bytes -= it->second.bytes;
    cache.lru.erase(it->second.use);
    cache.by_goal.erase(it);
    ++cache.hits;
  }
  // Otherwise the next query starts a fresh search for the new goal in the agent's slab slice.
}

size_t DistanceOracle::cached_goals() const {
  return goal_cache_ ? goal_cache_->by_goal.size() : 0;
}

int64_t DistanceOracle::goal_cache_hits() const { return goal_cache_ ? goal_cache_->hits : 0; }

}  // namespace mapfbench::fhhf
