// Resumable backward BFS per goal.
#include "mapfbench/distance_table.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <cstdlib>
#include <cstring>
#include <new>

#include "mapfbench/parallel.hpp"
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mapfbench {

DistanceTable::DistanceTable(const Grid& grid, std::span<const int32_t> goals)
    : grid_(&grid),
      compact_(grid.num_passable() < int32_t(kUnreachable16)),
      index_(double(grid.num_passable()) <= kIndexedShare * double(grid.size())
                 ? grid.passable_index_data()
                 : nullptr),
      goals_(goals.begin(), goals.end()),
      tables_(goals.size()) {}

void DistanceTable::FreeDeleter::operator()(void* p) const { std::free(p); }

namespace {

void* allocate(size_t bytes, size_t alignment) {
  bytes = (bytes + alignment - 1) / alignment * alignment;
  void* p = std::aligned_alloc(alignment, bytes);
  if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Huge pages where the kernel allows them: the tables are written once, front to back.
  if (alignment >= (size_t(2) << 20)) madvise(p, bytes, MADV_HUGEPAGE);
#endif
  return p;
}

}  // namespace

void DistanceTable::start(Table& t, int agent, void* storage) {
  const int32_t g = goals_[size_t(agent)];
  const auto k = size_t(entry(g));
  if (compact_) {
    t.dist16 = static_cast<uint16_t*>(storage);
    std::memset(t.dist16, 0xFF, entries() * sizeof(uint16_t));  // kUnknown16
    t.dist16[k] = 0;
  } else {
    t.dist32 = static_cast<int32_t*>(storage);
    std::memset(t.dist32, 0xFF, entries() * sizeof(int32_t));  // kUnknown == -1
    t.dist32[k] = 0;
  }
  if (t.queue.size() < size_t(grid_->num_passable())) t.queue.resize(size_t(grid_->num_passable()));
  t.queue[0] = g;
  t.head = 0;
  t.tail = 1;
  t.settled = 1;
}

void DistanceTable::init(int agent) {
  Table& t = tables_[size_t(agent)];
  // Allocated on the first query, so agents never queried cost nothing.
  t.own.reset(allocate(entries() * entry_bytes(), 64));
  start(t, agent, t.own.get());
}

template <class D, bool kIndexed>
void DistanceTable::expand(D* dist, Table& t, int32_t target, D unknown) {
  // Unit weights: a cell's distance is final when it is pushed. Expand frontier cells until
  // the target has one (target < 0: until the frontier is empty). Every cell is pushed at most
  // once, so the queue (sized to the passable cells) never overflows; the loop keeps its state
  // in locals so the hot path is loads and stores only. The queue holds cells; `at` is where a
  // cell's entry is (itself, or its passable index).
  const int32_t* ix = index_;
  auto at = [ix](int32_t c) { return kIndexed ? size_t(ix[size_t(c)]) : size_t(c); };
  int32_t* q = t.queue.data();
  size_t head = t.head, tail = t.tail;
  const size_t target_at = target >= 0 ? at(target) : 0;
  while (head < tail) {
    if (target >= 0 && dist[target_at] != unknown) break;
    const int32_t u = q[head++];
    const D du1 = D(dist[at(u)] + 1);
    for (int32_t v : grid_->neighbors(u)) {
      D& dv = dist[at(v)];
      if (dv == unknown) {
        dv = du1;
        q[tail++] = v;
      }
    }
  }
  t.head = head;
  t.tail = tail;
  t.settled = int64_t(tail);
  if (head == tail) {
    t.complete = true;
    // Unknown now means unreachable (the caller frees the queue).
    // Only maps with several components have passable cells left unknown; an indexed table
    // holds passable cells only, a direct one blocked cells too (never queried past get()).
    if constexpr (sizeof(D) == 2)
      if (t.settled < int64_t(grid_->num_passable())) {
        const size_t n = entries();
        for (size_t c = 0; c < n; ++c)
          if (dist[c] == unknown) dist[c] = kUnreachable16;
      }
  }
}

template <class D>
void DistanceTable::expand(D* dist, Table& t, int32_t target, D unknown) {
  if (index_ != nullptr)
    expand<D, true>(dist, t, target, unknown);
  else
    expand<D, false>(dist, t, target, unknown);
}

int32_t DistanceTable::expand_until(int agent, int32_t cell) {
  Table& t = tables_[size_t(agent)];
  if (t.dist16 == nullptr && t.dist32 == nullptr) init(agent);
  // A complete table is only read here, so concurrent queries of one complete table are safe.
  if (!t.complete) {
    if (compact_)
      expand(t.dist16, t, cell, kUnknown16);
    else
      expand(t.dist32, t, cell, kUnknown);
    if (t.complete) std::vector<int32_t>().swap(t.queue);
  }
  const auto k = size_t(entry(cell));
  if (compact_) {
    const uint16_t d = t.dist16[k];
    return d >= kUnreachable16 ? kInf : int32_t(d);
  }
  const int32_t d = t.dist32[k];
  return d == kUnknown ? kInf : d;  // still unknown after the BFS ran out: unreachable
}

void DistanceTable::complete(int agent, std::vector<int32_t>& scratch) {
  Table& t = tables_[size_t(agent)];
  if (t.complete) return;
  if (compact_)
    expand(t.dist16, t, -1, kUnknown16);
  else
    expand(t.dist32, t, -1, kUnknown);
  // The table needs no queue any more; the thread keeps the larger buffer for the next one.
  if (t.queue.capacity() > scratch.capacity()) std::swap(scratch, t.queue);
  std::vector<int32_t>().swap(t.queue);
  t.head = t.tail = 0;
}

void DistanceTable::complete_all() {
  complete_all([] { return false; });
}

void DistanceTable::complete_all(const std::function<bool()>& stop) {
  // Tables nobody started get slices of one arena (see Table).
  const size_t stride = (entries() * entry_bytes() + 63) / 64 * 64;
  std::vector<int> fresh;
  for (int a = 0; a < num_agents(); ++a)
    if (tables_[size_t(a)].dist16 == nullptr && tables_[size_t(a)].dist32 == nullptr)
      fresh.push_back(a);
  char* arena = nullptr;
  if (!fresh.empty()) {
    // Huge pages only pay off for big arenas; a small one would risk a compaction stall (the
    // kernel defragments synchronously for madvised regions) to save a handful of faults.
    const size_t bytes = stride * fresh.size();
    arenas_.emplace_back(allocate(bytes, bytes >= (size_t(16) << 20) ? size_t(2) << 20 : 64));
    arena = static_cast<char*>(arenas_.back().get());
  }
  auto one = [&](int a, int slot, std::vector<int32_t>& q) {
    Table& t = tables_[size_t(a)];
    if (slot >= 0) {
      // A fresh table runs its BFS in the thread's queue (900 tables never hold 900 queues).
      std::swap(q, t.queue);  // stale contents are fine: only [head, tail) is ever read
      start(t, a, arena + stride * size_t(slot));
    }
    complete(a, q);
  };
  // Below about a millisecond of BFS work, waking worker threads costs more than it saves (and
  // on a loaded machine a descheduled worker can hold everybody up).
  const int64_t work = int64_t(num_agents()) * grid_->num_passable();
  std::vector<int> slot_of(static_cast<size_t>(num_agents()), -1);
  for (size_t k = 0; k < fresh.size(); ++k) slot_of[size_t(fresh[k])] = int(k);
  if (work < (int64_t(1) << 20)) {
    std::vector<int32_t> q(size_t(grid_->num_passable()));
    for (int a = 0; a < num_agents(); ++a) {
      if (stop()) return;
      one(a, slot_of[size_t(a)], q);
    }
    return;
  }
  tbb::enumerable_thread_specific<std::vector<int32_t>> scratch(
      [&] { return std::vector<int32_t>(size_t(grid_->num_passable())); });
  parallel_for(tbb::blocked_range<int>(0, num_agents(), 1), [&](const tbb::blocked_range<int>& r) {
    auto& q = scratch.local();
    for (int a = r.begin(); a != r.end(); ++a) {
      if (stop()) return;
      one(a, slot_of[size_t(a)], q);
    }
  });
}

int64_t DistanceTable::settled(int agent) const { return tables_[size_t(agent)].settled; }

}  // namespace mapfbench
