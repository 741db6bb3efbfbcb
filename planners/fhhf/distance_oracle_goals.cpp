// DistanceOracle::set_goal, for lifelong MAPF: a per-goal cache of reverse resumable A*
// searches, so that an agent whose goal changes neither throws away a search another agent may
// need next nor repeats one that was already done. Kept apart from the search itself: a goal
// change only moves a search between an agent and the cache.
#include <algorithm>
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
    return s.owned.capacity() * sizeof(Slot) + s.open.capacity() * sizeof(uint64_t) +
           s.bfs_owned.capacity() * sizeof(uint16_t) + s.frontier.capacity() * sizeof(int32_t);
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
  if ((s.table != nullptr || s.bfs != nullptr) && !cache.by_goal.count(old_goal)) {
    own_bfs(s);
    // The agent's first table is a slice of the shared slab, which stays the agent's: a cached
    // search owns its table.
    if (s.table != nullptr && s.owned.empty()) {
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
    return;
  }
  // Otherwise a fresh search: a lazy BFS where the tables fit, else the reverse A* in the
  // agent's slab slice at its next query.
  if (bfs_allowed_) init_bfs(s, goal, bfs_first_ ? agent : -1);
}

void DistanceOracle::own_bfs(Search& s) const {
  if (s.bfs == nullptr || s.queue == nullptr) return;
  s.bfs_owned.assign(s.bfs, s.bfs + passable_count_);
  s.bfs = s.bfs_owned.data();
  s.frontier.assign(s.queue + s.head, s.queue + s.tail);
  s.queue = nullptr;
  s.head = s.tail = 0;
}

void DistanceOracle::init_bfs(Search& s, int32_t goal, int agent) {
  s.table = nullptr;
  s.owned = {};
  s.open = {};
  s.exhausted = false;
  s.head = s.tail = 0;
  if (agent >= 0) {
    s.bfs_owned = {};
    s.frontier = {};
    s.bfs = bfs_slab_base_ + size_t(agent) * size_t(passable_count_);
    s.queue = queue_slab_base_ + size_t(agent) * size_t(passable_count_);
    std::fill(s.bfs, s.bfs + passable_count_, kUnseen16);
  } else {
    s.bfs_owned.assign(size_t(passable_count_), kUnseen16);
    s.bfs = s.bfs_owned.data();
    s.queue = nullptr;
    s.frontier.clear();
  }
  s.goal = s.target = goal;
  const int32_t i = passable_index_[size_t(goal)];
  if (i < 0) {  // a blocked goal reaches nothing
    s.exhausted = true;
    return;
  }
  s.bfs[size_t(i)] = 0;
  if (s.queue != nullptr)
    s.queue[s.tail++] = i;
  else
    s.frontier.push_back(i);
}

int32_t DistanceOracle::bfs_known(const Search& s, int32_t cell) const {
  const int32_t i = passable_index_[size_t(cell)];
  if (i < 0) return kInf;
  const uint16_t d = s.bfs[size_t(i)];
  if (d != kUnseen16) return d;
  return s.exhausted ? kInf : -1;
}

namespace {

// The BFS queue in the agent's slab slice: room for every passable cell.
struct SlabQueue {
  int32_t* q;
  size_t& head;
  size_t& tail;
  bool empty() const { return head == tail; }
  int32_t pop() { return q[head++]; }
  void push(int32_t i) { q[tail++] = i; }
  void compact() {}
};

// The BFS queue in the agent's own vector: expanded entries dropped from the front now and
// then, so it holds about one layer.
struct VectorQueue {
  std::vector<int32_t>& q;
  size_t& head;
  bool empty() const { return head == q.size(); }
  int32_t pop() { return q[head++]; }
  void push(int32_t i) { q.push_back(i); }
  void compact() {
    if (head >= 4096 && head * 2 >= q.size()) {
      q.erase(q.begin(), q.begin() + std::ptrdiff_t(head));
      head = 0;
    }
  }
};

}  // namespace

template <class Queue>
void DistanceOracle::bfs_expand(Search& s, Queue& queue, size_t want) {
  uint16_t* bfs = s.bfs;
  const int32_t* offsets = passable_offsets_.data();
  const int32_t* adjacency = passable_adjacency_.data();
  int64_t expanded = 0;
  while (!queue.empty() && bfs[want] == kUnseen16) {
    const int32_t c = queue.pop();
    const uint16_t next = uint16_t(bfs[size_t(c)] + 1);
    if (next >= kUnseen16 - 1) {  // beyond 16 bits: the caller falls back to the reverse A*
      s.no_bfs = true;
      break;
    }
    ++expanded;
    for (int32_t k = offsets[c]; k < offsets[c + 1]; ++k) {
      const int32_t n = adjacency[k];
      if (bfs[size_t(n)] != kUnseen16) continue;
      bfs[size_t(n)] = next;
      queue.push(n);
    }
    queue.compact();
  }
  s.expanded += expanded;
}

// Expands the BFS until `cell` is reached (a cell's distance is final when it is discovered).
// A distance that does not fit 16 bits sends the agent back to the reverse A* for this goal.
int32_t DistanceOracle::bfs_get(int agent, Search& s, int32_t cell) {
  if (const int32_t d = bfs_known(s, cell); d >= 0) return d;
  const size_t want = size_t(passable_index_[size_t(cell)]);
  if (s.queue != nullptr) {
    SlabQueue q{s.queue, s.head, s.tail};
    bfs_expand(s, q, want);
  } else {
    VectorQueue q{s.frontier, s.head};
    bfs_expand(s, q, want);
  }
  if (s.no_bfs) {
    const int64_t expanded = s.expanded;
    s = Search{};
    s.expanded = expanded;
    s.no_bfs = true;
    return get(agent, cell);
  }
  if (s.bfs[want] != kUnseen16) return s.bfs[want];
  s.exhausted = true;
  return kInf;
}

int DistanceOracle::bfs_searches() const {
  return int(std::count_if(searches_.begin(), searches_.end(),
                           [](const Search& s) { return s.bfs != nullptr; }));
}

size_t DistanceOracle::cached_goals() const {
  return goal_cache_ ? goal_cache_->by_goal.size() : 0;
}

int64_t DistanceOracle::goal_cache_hits() const { return goal_cache_ ? goal_cache_->hits : 0; }

}  // namespace mapfbench::fhhf
