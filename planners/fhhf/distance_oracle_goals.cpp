// DistanceOracle::set_goal, for lifelong MAPF: a per-goal cache of reverse resumable A*
// searches, so that an agent whose goal changes neither throws away a search another agent may
// need next nor repeats one that was already done. Kept apart from the search itself: a goal
// change only moves a search between an agent and the cache.
#include <algorithm>
#include <bit>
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
    return s.dir_owned.capacity() * sizeof(uint32_t) + s.tiles_owned.capacity() * sizeof(int32_t) +
           s.open.capacity() * sizeof(uint64_t) + s.bfs_owned.capacity() * sizeof(uint16_t) +
           s.frontier.capacity() * sizeof(int32_t);
  }
};

void DistanceOracle::set_goal(int agent, int32_t goal) {
  if (goals_[size_t(agent)] == goal) return;
  if (all_free_) {  // Manhattan from the coordinates: nothing searched, nothing to keep
    goals_[size_t(agent)] = goal;
    return;
  }
  if (!goal_cache_) goal_cache_ = std::make_shared<GoalCache>();
  GoalCache& cache = *goal_cache_;
  Search& s = searches_[size_t(agent)];
  const int32_t old_goal = goals_[size_t(agent)];
  retired_expansions_ += s.expanded;
  s.expanded = 0;
  retired_local_answers_ += s.local_answers;
  retired_local_expanded_ += s.local_expanded;
  s.local_answers = s.local_expanded = 0;
  if ((s.dir != nullptr || s.bfs != nullptr) && !cache.by_goal.count(old_goal)) {
    own_bfs(s);
    // The agent's first directory and tiles are slices of the shared slabs, which stay the
    // agent's: a cached search owns its tables.
    if (s.dir != nullptr) own_tiles(s, std::max<size_t>(1, s.num_tiles), true);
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

void DistanceOracle::own_bfs(Search& s) {
  if (s.bits == nullptr) {
    // A queue BFS in its slice of queue_slab_: the distances move into a vector of its own.
    if (s.bfs != nullptr && s.bfs_owned.empty() && queue_slab_base_ != nullptr) {
      s.bfs_owned.assign(s.bfs, s.bfs + passable_count_);
      s.bfs = s.bfs_owned.data();
    }
    if (s.queue != nullptr) {  // and the cells still to expand
      s.frontier.assign(s.queue + s.head, s.queue + s.tail);
      s.queue = nullptr;
      s.head = s.tail = 0;
    }
    return;
  }
  build_passable_adjacency();  // what the queue BFS it becomes expands over (between steps)
  // Distances per passable cell, and the current frontier (discovered, not expanded) is what
  // the queue holds.
  s.bfs_owned.assign(size_t(passable_count_), kUnseen16);
  for (int32_t c = 0; c < grid_->size(); ++c)
    if (const int32_t i = passable_index_[size_t(c)]; i >= 0) s.bfs_owned[size_t(i)] = s.bfs[c];
  s.bfs = s.bfs_owned.data();
  s.frontier.clear();
  s.head = 0;
  const uint64_t* front = s.bits + size_t(1 + s.bit_cur) * passable_bits_.size();
  for (int32_t r = s.bit_lo; r <= s.bit_hi; ++r)
    for (int32_t w = 0; w < bit_words_; ++w)
      for (uint64_t m = front[size_t(r) * size_t(bit_words_) + size_t(w)]; m != 0; m &= m - 1) {
        const int32_t cell = grid_->id(w * 64 + std::countr_zero(m), r);
        s.frontier.push_back(passable_index_[size_t(cell)]);
      }
  s.bits = nullptr;
}

// One BFS layer over row bitsets: the next frontier is every passable, unvisited cell beside
// the current one (left/right by shifts carried across words, up/down by the rows around).
// Each new cell gets its distance in the 16-bit table, so queries read it as before.
void DistanceOracle::bit_layer(Search& s) {
  const size_t words = passable_bits_.size();
  const size_t wpr = size_t(bit_words_);
  const int32_t rows = grid_->height();
  uint64_t* visited = s.bits;
  const uint64_t* front = s.bits + size_t(1 + s.bit_cur) * words;
  const int next_buffer = s.bit_cur ^ 1;
  uint64_t* next = s.bits + size_t(1 + next_buffer) * words;
  int32_t(&old_rows)[2] = s.bit_rows[next_buffer];
  if (wpr == 1) {  // one store a row, not a memset call
    for (int32_t r = old_rows[0]; r <= old_rows[1]; ++r) next[r] = 0;
  } else {
    for (int32_t r = old_rows[0]; r <= old_rows[1]; ++r)
      std::fill(next + size_t(r) * wpr, next + size_t(r + 1) * wpr, 0);
  }
  const int32_t lo = std::max(0, s.bit_lo - 1), hi = std::min(rows - 1, s.bit_hi + 1);
  const uint16_t d = uint16_t(s.bit_dist + 1);
  int32_t new_lo = rows, new_hi = -1;
  int64_t found = 0;
  if (wpr == 1) {
    // Maps at most 64 wide (all the small benchmark maps): a row is one word, so the loop
    // below without its word loop and edge tests, the same cells and distances.
    const int32_t width = grid_->width();
    const uint64_t* pass = passable_bits_.data();
    for (int32_t r = lo; r <= hi; ++r) {
      const uint64_t f = front[r];
      uint64_t reach = (f << 1) | (f >> 1);
      if (r > 0) reach |= front[r - 1];
      if (r + 1 < rows) reach |= front[r + 1];
      // Branch-free but for the distance writes: whether a row gains cells is data-dependent.
      const uint64_t fresh = reach & pass[r] & ~visited[r];
      next[r] = fresh;
      visited[r] |= fresh;
      uint16_t* row = s.bfs + size_t(r) * size_t(width);
      // Counted in the loop: std::popcount is a library call on the baseline x86-64 target.
      for (uint64_t m = fresh; m != 0; m &= m - 1) {
        row[std::countr_zero(m)] = d;
        ++found;
      }
      new_lo = fresh != 0 && r < new_lo ? r : new_lo;
      new_hi = fresh != 0 ? r : new_hi;
    }
  } else {
    for (int32_t r = lo; r <= hi; ++r) {
      const uint64_t* f = front + size_t(r) * wpr;
      const uint64_t* up = r > 0 ? f - wpr : nullptr;
      const uint64_t* down = r + 1 < rows ? f + wpr : nullptr;
      bool any = false;
      for (size_t w = 0; w < wpr; ++w) {
        uint64_t reach = (f[w] << 1) | (f[w] >> 1);
        if (w > 0) reach |= f[w - 1] >> 63;
        if (w + 1 < wpr) reach |= f[w + 1] << 63;
        if (up != nullptr) reach |= up[w];
        if (down != nullptr) reach |= down[w];
        const size_t k = size_t(r) * wpr + w;
        const uint64_t fresh = reach & passable_bits_[k] & ~visited[k];
        if (fresh == 0) continue;
        any = true;
        next[k] = fresh;
        visited[k] |= fresh;
        uint16_t* row = s.bfs + size_t(r * grid_->width()) + w * 64;
        for (uint64_t m = fresh; m != 0; m &= m - 1) {
          row[std::countr_zero(m)] = d;
          ++found;
        }
      }
      if (any) {
        new_lo = std::min(new_lo, r);
        new_hi = r;
      }
    }
  }
  old_rows[0] = new_lo;
  old_rows[1] = new_hi;
  s.expanded += found;
  s.bit_cur = uint8_t(next_buffer);
  s.bit_lo = new_lo;
  s.bit_hi = new_hi;
  s.bit_dist = d;
}

void DistanceOracle::init_bfs(Search& s, int32_t goal, int agent) {
  s.dir = nullptr;
  s.tiles = nullptr;
  s.num_tiles = s.tile_cap = 0;
  s.dir_owned = {};
  s.tiles_owned = {};
  s.open = {};
  s.exhausted = false;
  s.head = s.tail = 0;
  s.queue = nullptr;
  s.frontier.clear();
  s.goal = s.target = goal;
  const int32_t i = passable_index_[size_t(goal)];
  if (agent >= 0 && bit_bfs_) {
    s.bfs_owned = {};
    s.frontier = {};
    s.bfs = bfs_slab_base_ + size_t(agent) * size_t(grid_->size());
    std::fill(s.bfs, s.bfs + grid_->size(), kUnseen16);
    const size_t words = passable_bits_.size();
    s.bits = bits_slab_base_ + size_t(agent) * 3 * words;
    std::fill(s.bits, s.bits + 3 * words, 0);
    s.bit_cur = 0;
    s.bit_dist = 0;
    s.bit_rows[0][0] = s.bit_rows[1][0] = 0;
    s.bit_rows[0][1] = s.bit_rows[1][1] = -1;
    s.bit_lo = 0;
    s.bit_hi = -1;
    if (i < 0) {  // a blocked goal reaches nothing
      s.exhausted = true;
      return;
    }
    s.bfs[size_t(goal)] = 0;
    const size_t k = size_t(grid_->y(goal)) * size_t(bit_words_) + size_t(grid_->x(goal) / 64);
    const uint64_t bit = uint64_t(1) << (grid_->x(goal) % 64);
    s.bits[k] |= bit;          // visited
    s.bits[words + k] |= bit;  // frontier buffer 0
    s.bit_lo = s.bit_hi = grid_->y(goal);
    s.bit_rows[0][0] = s.bit_rows[0][1] = grid_->y(goal);
    return;
  }
  if (agent >= 0 && queue_slab_base_ != nullptr) {
    s.bfs_owned = {};
    s.bfs = queue_slab_base_ + size_t(agent) * size_t(passable_count_);
    std::fill(s.bfs, s.bfs + passable_count_, kUnseen16);
  } else {
    s.bfs_owned.assign(size_t(passable_count_), kUnseen16);
    s.bfs = s.bfs_owned.data();
  }
  s.bits = nullptr;
  if (i < 0) {
    s.exhausted = true;
    return;
  }
  s.bfs[size_t(i)] = 0;
  if (agent >= 0 && queue_cells_ != nullptr) {
    s.queue = queue_cells_ + size_t(agent) * size_t(passable_count_);
    s.queue[s.tail++] = i;
    return;
  }
  s.frontier.push_back(i);
}

int32_t DistanceOracle::bfs_known(const Search& s, int32_t cell) const {
  const int32_t i = passable_index_[size_t(cell)];
  if (i < 0) return kInf;
  const uint16_t d = s.bfs[s.bits != nullptr ? size_t(cell) : size_t(i)];
  if (d != kUnseen16) return d;
  return s.exhausted ? kInf : -1;
}

// Expanded entries are dropped from the front of the queue now and then, so it holds about one
// layer.
void DistanceOracle::bfs_expand(Search& s, size_t want) {
  uint16_t* bfs = s.bfs;
  std::vector<int32_t>& q = s.frontier;
  const int32_t* offsets = passable_offsets_.data();
  const int32_t* adjacency = passable_adjacency_.data();
  int64_t expanded = 0;
  if (s.queue != nullptr) {  // a slice with room for every passable cell: no compaction
    int32_t* slice = s.queue;
    size_t tail = s.tail;
    while (s.head < tail && bfs[want] == kUnseen16) {
      const int32_t c = slice[s.head++];
      const uint16_t next = uint16_t(bfs[size_t(c)] + 1);
      if (next >= kUnseen16 - 1) {  // as below
        s.no_bfs = true;
        break;
      }
      ++expanded;
      for (int32_t k = offsets[c]; k < offsets[c + 1]; ++k) {
        const int32_t n = adjacency[k];
        if (bfs[size_t(n)] != kUnseen16) continue;
        bfs[size_t(n)] = next;
        slice[tail++] = n;
      }
    }
    s.tail = tail;
    s.expanded += expanded;
    return;
  }
  while (s.head < q.size() && bfs[want] == kUnseen16) {
    const int32_t c = q[s.head++];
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
      q.push_back(n);
    }
    if (s.head >= 4096 && s.head * 2 >= q.size()) {
      q.erase(q.begin(), q.begin() + std::ptrdiff_t(s.head));
      s.head = 0;
    }
  }
  s.expanded += expanded;
}

// Expands the BFS until `cell` is reached (a cell's distance is final when it is discovered).
// A distance that does not fit 16 bits sends the agent back to the reverse A* for this goal.
int32_t DistanceOracle::bfs_get(int agent, Search& s, int32_t cell) {
  if (const int32_t d = bfs_known(s, cell); d >= 0) return d;
  if (const int32_t d = free_box(cell, s.goal); d >= 0) return d;
  if (s.bits != nullptr) {
    while (s.bfs[size_t(cell)] == kUnseen16 && s.bit_lo <= s.bit_hi) bit_layer(s);
    if (s.bfs[size_t(cell)] != kUnseen16) return s.bfs[size_t(cell)];
    s.exhausted = true;
    return kInf;
  }
  const size_t want = size_t(passable_index_[size_t(cell)]);
  bfs_expand(s, want);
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
