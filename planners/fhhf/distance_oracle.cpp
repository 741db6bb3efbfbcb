// Reverse Resumable A* per agent (Silver, AIIDE 2005), re-aimed at each query cell, with a small
// forward search in front of the re-aiming.
#include "planners/fhhf/distance_oracle.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <functional>
#include <limits>

#include "mapfbench/error.hpp"

namespace mapfbench::fhhf {
namespace {

constexpr int32_t kNew = -1;      // slot value of a freshly inserted cell
constexpr int32_t kClosed0 = -2;  // closed cells store kClosed0 - g

uint32_t hash_cell(int32_t c) { return uint32_t(c) * 2654435761u; }

// Packed heap key: f in the top 22 bits, (2^20 - 1 - g) in the next 20, the cell in the low 22;
// smaller is better, so among equal f the deeper node pops first.
constexpr int kCellBits = 22;
constexpr int kGBits = 20;
constexpr int32_t kNearTarget = 3;
constexpr size_t kReaimOpenMin = 4096;
// The local forward search: tried once the agent's search has an open list at least this long
// (below it, re-aiming is as cheap), and given up after this many expansions. A query next to
// the cells an agent's search has closed (an agent pushed off its path) needs a handful.
constexpr size_t kLocalOpenMin = 32;
constexpr int kLocalBudget = 768;
// Landmarks are kept only when the true distances from them exceed Manhattan by more than this
// factor on average (1.0: empty maps and warehouses; 1.05: Berlin_1_256; 4: mazes).
constexpr double kLandmarkGain = 1.02;
// Landmarks whose gain decides whether the rest are built at all (see build_landmarks).
constexpr int kLandmarkProbe = 1;
constexpr uint64_t kCellMask = (uint64_t(1) << kCellBits) - 1;
constexpr uint64_t kGMask = (uint64_t(1) << kGBits) - 1;
uint64_t pack(int32_t f, int32_t g, int32_t cell) {
  return (uint64_t(f) << (kCellBits + kGBits)) | ((kGMask - uint64_t(g)) << kCellBits) |
         uint64_t(cell);
}
int32_t unpack_cell(uint64_t key) { return int32_t(key & kCellMask); }
int32_t unpack_g(uint64_t key) { return int32_t(kGMask - ((key >> kCellBits) & kGMask)); }
// An open cell's g (without the exact mark), or -1 for new and closed cells.
int32_t open_g(int32_t v) { return v >= 0 ? v & ~DistanceOracle::kExact : -1; }

// Scratch of the local forward search, one per thread (queries of one agent come from one thread
// at a time, and the search leaves nothing behind): a node array, a cell -> node index with
// generation stamps instead of clearing, a heap, and the candidate answers ("terminals").
struct LocalScratch {
  static constexpr uint32_t kSlots = 8192;  // > 4 * kLocalBudget + 1 nodes, at half load
  struct Node {
    int32_t cell;
    int32_t g;
    int32_t parent;
    bool done;
  };
  struct Terminal {
    int32_t node;   // last node of the path from the queried cell
    int32_t extra;  // an open cell after it whose upper bound closes the path, or -1
    int32_t total;
  };
  std::vector<Node> nodes;
  std::vector<Terminal> terminals;
  // (f << 33) | (regular << 32) | ((kMaxG - g) << 20) | index: terminals first on ties, then the
  // deeper node (it heads straight for the exact cells instead of flooding every tie of f).
  std::vector<uint64_t> heap;
  std::vector<int32_t> index_cell = std::vector<int32_t>(kSlots);
  std::vector<int32_t> index_node = std::vector<int32_t>(kSlots);
  std::vector<uint32_t> stamp = std::vector<uint32_t>(kSlots, 0);
  uint32_t gen = 0;

  void reset() {
    nodes.clear();
    terminals.clear();
    heap.clear();
    if (++gen == 0) {
      std::fill(stamp.begin(), stamp.end(), 0);
      gen = 1;
    }
  }
  // The node of `cell`, created (g = -1) when new; -1 when the index is full.
  int32_t node(int32_t cell) {
    uint32_t i = hash_cell(cell) & (kSlots - 1);
    while (stamp[i] == gen) {
      if (index_cell[i] == cell) return index_node[i];
      i = (i + 1) & (kSlots - 1);
    }
    if (nodes.size() * 2 >= kSlots) return -1;
    stamp[i] = gen;
    index_cell[i] = cell;
    index_node[i] = int32_t(nodes.size());
    nodes.push_back({cell, -1, -1, false});
    return index_node[i];
  }
  static constexpr uint32_t kMaxG = 4095;  // > kLocalBudget + 1, the deepest node
  void push(int32_t f, bool regular, int32_t g, int32_t index) {
    heap.push_back((uint64_t(uint32_t(f)) << 33) | (uint64_t(regular) << 32) |
                   (uint64_t(kMaxG - uint32_t(g)) << 20) | uint64_t(index));
    std::push_heap(heap.begin(), heap.end(), std::greater<>{});
  }
};
thread_local LocalScratch local_scratch;

constexpr size_t kHuge = size_t(2) << 20;

// `count` elements of T, untouched, in `owner`, aligned to and advised onto huge pages when
// they fill at least one. A smaller array stays on ordinary pages: advised, its first touch
// would fault in (and zero) a whole 2 MiB page, tens of microseconds for a few KiB on the
// smallest maps (and three madvise calls per run).
template <class T>
T* huge_array(std::unique_ptr<T[]>& owner, size_t count) {
  if (count * sizeof(T) < kHuge) {
    owner = std::make_unique_for_overwrite<T[]>(std::max<size_t>(count, 1));
    return owner.get();
  }
  const size_t bytes = count * sizeof(T) + kHuge;
  owner = std::make_unique_for_overwrite<T[]>(bytes / sizeof(T) + 1);
  const uintptr_t raw = reinterpret_cast<uintptr_t>(owner.get());
  const uintptr_t aligned = (raw + kHuge - 1) & ~(uintptr_t(kHuge) - 1);
#ifdef MADV_HUGEPAGE
  madvise(reinterpret_cast<void*>(aligned), bytes - kHuge, MADV_HUGEPAGE);
#endif
  return reinterpret_cast<T*>(aligned);
}

// Faults in the whole pages of [p, p + bytes) at once, for an array every search writes whole
// at its first query (the BFS tables): one madvise call instead of a page fault per 4 KiB in
// the first step's parallel stage, where on a virtual machine each fault costs microseconds and
// the threads contend for them (a fresh process: 50-70 faults on the 32 x 32 maps; its first
// step 12-23 % shorter). Memory a process already faulted in needs none of it, and asking the
// kernel anyway costs a page-table walk (10-30 us on those maps, measured): so only the part
// above the highest address prefaulted so far in this process is asked for. The heap grows
// upwards and a later run gets the memory an earlier one freed, below that mark (the harness
// keeps freed memory; a warm-up run leaves its tables there). Best effort, results unchanged:
// kernels before 5.14 reject the advice, and pages then fault in as before. Only below kHuge: a
// larger slab is on huge pages (one fault per 2 MiB), and faulting it in here would zero it on
// one thread instead of in the parallel stage.
std::atomic<uintptr_t> prefaulted_top{0};

void prefault(void* p, size_t bytes) {
#ifdef MADV_POPULATE_WRITE
  if (bytes >= kHuge) return;
  const uintptr_t page = 4096;
  uintptr_t begin = (reinterpret_cast<uintptr_t>(p) + page - 1) & ~(page - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(p) + bytes) & ~(page - 1);
  uintptr_t top = prefaulted_top.load(std::memory_order_relaxed);
  while (top < end && !prefaulted_top.compare_exchange_weak(top, end, std::memory_order_relaxed)) {
  }
  begin = std::max(begin, top);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#else
  (void)p;
  (void)bytes;
#endif
}

// A BFS from `from` over its component: dist[c] (-1 where unreached) and the cells in BFS order
// in `queue` (its last cell is a farthest one). The landmark probes below share it.
void bfs_all(const Grid& grid, int32_t from, std::vector<int32_t>& dist,
             std::vector<int32_t>& queue) {
  std::fill(dist.begin(), dist.end(), -1);
  queue.clear();
  dist[size_t(from)] = 0;
  queue.push_back(from);
  for (size_t h = 0; h < queue.size(); ++h) {
    const int32_t u = queue[h];
    for (int32_t v : grid.neighbors(u))
      if (dist[size_t(v)] < 0) {
        dist[size_t(v)] = dist[size_t(u)] + 1;
        queue.push_back(v);
      }
  }
}

}  // namespace

DistanceOracle::DistanceOracle(const Grid& grid, std::span<const int32_t> goals, int landmarks,
                               int32_t bfs_first_cells)
    : grid_(&grid), goals_(goals.begin(), goals.end()), searches_(goals.size()) {
  if (uint64_t(grid.size()) > kCellMask) throw Error("fhhf distance oracle: map too large");
  // Per-cell tables by rows (no divisions): this constructor is inside TNBE, and on the
  // smallest maps it was most of reset().
  const int32_t width = grid.width(), height = grid.height();
  x_.resize(size_t(grid.size()));
  y_.resize(size_t(grid.size()));
  // A map without a blocked cell (the empty maps): every distance is Manhattan (get, peek and
  // set_goal answer from the coordinates alone), so no search structure is built at all.
  all_free_ = grid.num_passable() == grid.size();
  if (all_free_) {
    for (int32_t y = 0, c = 0; y < height; ++y)
      for (int32_t x = 0; x < width; ++x, ++c) {
        x_[size_t(c)] = x;
        y_[size_t(c)] = y;
      }
    return;
  }
  // First tiles: a first query explores a band around a path of up to width + height cells,
  // which crosses about (w + h) / 4 tiles, a few wide; clamped to [16, 128].
  first_tiles_ = uint32_t(std::clamp((width + height) / 4, 16, 128));
  const int32_t tiles_per_row = (width + 7) / 8;
  dir_size_ = size_t(tiles_per_row) * size_t((height + 7) / 8);
  tile_code_.resize(size_t(grid.size()));
  const size_t w1 = size_t(width) + 1;
  blocked_sum_.resize(w1 * (size_t(height) + 1));
  std::fill_n(blocked_sum_.begin(), w1, 0);
  for (int32_t y = 0, c = 0; y < height; ++y) {
    blocked_sum_[size_t(y + 1) * w1] = 0;
    const uint32_t tile_row = uint32_t((y / 8) * tiles_per_row), in_row = uint32_t((y % 8) * 8);
    for (int32_t x = 0, row = 0; x < width; ++x, ++c) {
      x_[size_t(c)] = x;
      y_[size_t(c)] = y;
      tile_code_[size_t(c)] =
          ((tile_row + uint32_t(x / 8)) << kTileShift) | (in_row + uint32_t(x % 8));
      row += grid.passable(c) ? 0 : 1;
      blocked_sum_[size_t(y + 1) * w1 + size_t(x + 1)] =
          blocked_sum_[size_t(y) * w1 + size_t(x + 1)] + row;
    }
  }
  // The BFS mode's index of the passable cells (the grid's), where every agent's table would fit.
  const int32_t passable = grid.num_passable();
  // Every search a BFS from the start: on small maps, and on sparse ones (at most a quarter of
  // the cells passable: orz900d, w_woundedcoast, brc202d), which are corridors where Manhattan
  // steers a reverse A* badly and its first query floods about the disk a BFS settles, at a heap
  // operation per cell (measured, random-1, N = 1000, cold: the first step 600-680 -> 145 ms on
  // w_woundedcoast, 666-778 -> 338 ms on orz900d, 207-211 -> 137-168 ms on brc202d). Dense large
  // maps (the warehouses, the cities) keep the reverse A*: there its band is much smaller than
  // the map (the paper's point: 56-69 ms with it, 69-91 ms without).
  const bool sparse = int64_t(passable) * 4 <= int64_t(grid.size());
  bool bfs_start = bfs_first_cells > 0 && (passable <= bfs_first_cells || sparse);
  // The bit-parallel BFS costs a pass over the rows of its frontier's span per layer, the
  // queue a visit per cell: where layers x rows x words (about (width + height) x height x
  // words) exceed 4 x the passable cells, e.g. sparse 150 x 250 mansions with distances of
  // hundreds, the queue is cheaper (measured: ht_mansion_n's first step doubled).
  const int64_t words_per_row = (grid.width() + 63) / 64;
  const bool bit_geometry = int64_t(grid.width() + grid.height()) * grid.height() * words_per_row <=
                            4 * int64_t(passable);
  // A small map searched by the queue BFS where Manhattan is already the true distance from
  // the first landmark (the warehouses of at most 16,384 cells): there the reverse A*'s band
  // along Manhattan is much smaller than the disk every BFS floods (measured, random-1, in
  // process: warehouse-10-20-10-2-2's first step 27 -> 22 ms, warehouse-10-20-10-2-1's 14 ->
  // 12 ms). Decided by the landmarks' probe itself (two map BFSes, which the A* would spend on
  // it anyway), so the A* then has no landmarks, as it would have had.
  bool manhattan_exact = false;
  if (bfs_start && !sparse && !bit_geometry && landmarks > 0) {
    manhattan_exact = manhattan_near_exact();
    bfs_start = !manhattan_exact;
  }
  const bool bfs_only =
      bfs_start && size_t(passable) * sizeof(uint16_t) * goals.size() <= kBfsMaxBytes;
  // Where every search is a BFS the heuristic only serves the fallback's estimates under a
  // step time limit: Manhattan does, and the landmarks' BFS (a tenth of the first step on the
  // smallest maps) is skipped.
  // The reverse A*'s first tables, untouched until an agent's first query; none where every
  // search is a BFS (init() then gives a table of its own, e.g. a test forcing the A*).
  if (!bfs_only) {
    if (!manhattan_exact) build_landmarks(landmarks);  // else it would drop them all
    dir_slab_base_ = huge_array(dir_slab_, goals.size() * dir_size_);
    tile_slab_base_ = huge_array(tile_slab_, goals.size() * first_tiles_ * kTileCells);
  }
  if (size_t(passable) * sizeof(uint16_t) * goals.size() <= kBfsMaxBytes) {
    passable_index_ = grid.passable_index_data();
    passable_count_ = passable;
    bfs_allowed_ = true;
    bfs_switch_ = std::max<int64_t>(kBfsSwitch, passable / 32);
    bfs_first_ = bfs_start;
    bit_bfs_ = bfs_first_ && bit_geometry;
    // The queue BFS's adjacency; the bit-parallel one needs none (a search leaves it only for
    // the lifelong goal cache, own_bfs, which builds it then).
    if (!bit_bfs_) build_passable_adjacency();
    // The queue BFS's tables where every search is one: slices of one allocation, on huge pages
    // when it fills one (a fresh vector per agent was a page fault per 4 KiB of table in the
    // first step: den312d's 244 tables 300, maze-128-128-10's 1,000 about 7,000).
    if (bfs_first_ && !bit_bfs_) {
      queue_slab_base_ = huge_array(queue_slab_, size_t(passable) * goals.size());
      prefault(queue_slab_base_, size_t(passable) * goals.size() * sizeof(uint16_t));
    }
    if (bfs_first_ && !bit_bfs_ &&
        size_t(passable) * goals.size() * sizeof(int32_t) <= kQueueSlabBytes)
      queue_cells_ = huge_array(queue_slab_cells_, size_t(passable) * goals.size());
    if (bit_bfs_) {
      bfs_slab_base_ = huge_array(bfs_slab_, size_t(grid.size()) * goals.size());
      prefault(bfs_slab_base_, size_t(grid.size()) * goals.size() * sizeof(uint16_t));
      bit_words_ = (grid.width() + 63) / 64;
      const size_t words = size_t(grid.height()) * size_t(bit_words_);
      passable_bits_.assign(words, 0);
      for (int32_t c = 0; c < grid.size(); ++c)
        if (grid.passable(c))
          passable_bits_[size_t(y_[size_t(c)]) * size_t(bit_words_) + size_t(x_[size_t(c)] / 64)] |=
              uint64_t(1) << (x_[size_t(c)] % 64);
      bits_slab_base_ = huge_array(bits_slab_, 3 * words * goals.size());
      prefault(bits_slab_base_, 3 * words * goals.size() * sizeof(uint64_t));
    }
  }
}

void DistanceOracle::build_passable_adjacency() {
  if (!passable_offsets_.empty()) return;
  passable_offsets_.reserve(size_t(passable_count_) + 1);
  passable_adjacency_.reserve(size_t(passable_count_) * 4);
  passable_offsets_.push_back(0);
  for (int32_t c = 0; c < grid_->size(); ++c) {
    if (!grid_->passable(c)) continue;
    for (int32_t n : grid_->neighbors(c)) passable_adjacency_.push_back(passable_index_[size_t(n)]);
    passable_offsets_.push_back(int32_t(passable_adjacency_.size()));
  }
}

// build_landmarks' decision after its first landmark, alone: the first passable cell's farthest
// cell, and whether the true distances from it exceed Manhattan by at most kLandmarkGain on
// average. The same two BFSes, in the same order, so the same answer.
bool DistanceOracle::manhattan_near_exact() const {
  const int32_t cells = grid_->size();
  int32_t first = -1;
  for (int32_t c = 0; c < cells && first < 0; ++c)
    if (grid_->passable(c)) first = c;
  if (first < 0) return true;
  std::vector<int32_t> dist(static_cast<size_t>(cells));
  std::vector<int32_t> queue;
  queue.reserve(size_t(cells));
  auto bfs = [&](int32_t from) { bfs_all(*grid_, from, dist, queue); };
  bfs(first);
  const int32_t landmark = queue.back();
  bfs(landmark);
  int64_t sum_dist = 0, sum_manhattan = 0;
  for (int32_t c : queue) {
    sum_dist += dist[size_t(c)];
    sum_manhattan += manhattan(c, landmark);
  }
  return double(sum_dist) <= kLandmarkGain * double(sum_manhattan);
}

// Farthest-first landmarks: the first is the cell farthest from the first passable cell, each
// next one the cell farthest from all chosen so far (ties: the lowest cell, so deterministic).
// One BFS per landmark, plus one to start; distances beyond 65534 are stored as unknown.
void DistanceOracle::build_landmarks(int wanted) {
  const int32_t cells = grid_->size();
  int32_t first = -1;
  for (int32_t c = 0; c < cells && first < 0; ++c)
    if (grid_->passable(c)) first = c;
  if (wanted <= 0 || first < 0) return;
  std::vector<int32_t> dist(static_cast<size_t>(cells));
  std::vector<int32_t> queue;
  queue.reserve(size_t(cells));
  std::vector<int32_t> nearest(size_t(cells), std::numeric_limits<int32_t>::max());
  auto bfs = [&](int32_t from) { bfs_all(*grid_, from, dist, queue); };
  // The farthest cell from `first`'s component is the first landmark.
  bfs(first);
  int32_t next = queue.back();
  num_landmarks_ = wanted;
  landmark_dist_.assign(size_t(cells) * size_t(wanted), kFar);
  int64_t sum_dist = 0, sum_manhattan = 0;
  for (int k = 0; k < wanted; ++k) {
    bfs(next);
    for (int32_t c : queue) {
      const int32_t d = dist[size_t(c)];
      sum_dist += d;
      sum_manhattan += manhattan(c, next);
      landmark_dist_[size_t(c) * size_t(wanted) + size_t(k)] =
          uint16_t(std::min<int32_t>(d, kFar - 1));
      nearest[size_t(c)] = std::min(nearest[size_t(c)], d);
    }
    // Decided on the first landmarks already: where they cannot tighten Manhattan the rest
    // would not either (each is a map-sized BFS, milliseconds on a 55,000-cell warehouse).
    // Distances are exact with or without landmarks, so this decides speed, never a solution.
    if (k + 1 == kLandmarkProbe && k + 1 < wanted &&
        double(sum_dist) <= kLandmarkGain * double(sum_manhattan))
      break;
    int32_t best = -1;
    for (int32_t c : queue)
      if (best < 0 || nearest[size_t(c)] > nearest[size_t(best)] ||
          (nearest[size_t(c)] == nearest[size_t(best)] && c < best))
        best = c;
    next = best;
  }
  // Where Manhattan is already (almost) the true distance from the landmarks (open maps,
  // warehouses) the landmarks cannot tighten it and only cost lookups: drop them.
  if (double(sum_dist) <= kLandmarkGain * double(sum_manhattan)) {
    num_landmarks_ = 0;
    landmark_dist_ = {};
  }
}

void DistanceOracle::init(int agent, Search& s, int32_t goal) {
  if (dir_slab_base_ != nullptr) {
    s.dir = dir_slab_base_ + size_t(agent) * dir_size_;
    std::fill(s.dir, s.dir + dir_size_, 0u);
    s.tiles = tile_slab_base_ + size_t(agent) * first_tiles_ * kTileCells;
    s.tile_cap = first_tiles_;
  } else {
    s.dir_owned.assign(dir_size_, 0u);
    s.dir = s.dir_owned.data();
    s.tiles_owned.resize(size_t(first_tiles_) * kTileCells);
    s.tiles = s.tiles_owned.data();
    s.tile_cap = first_tiles_;
  }
  s.num_tiles = 0;
  s.open.reserve(256);
  *slot(s, goal) = 0;
  s.open.push_back(pack(0, 0, goal));
  s.target = goal;
  s.goal = goal;
}

uint32_t DistanceOracle::new_tile(Search& s, uint32_t tile) {
  if (s.num_tiles == s.tile_cap) own_tiles(s, std::max<size_t>(1, size_t(s.tile_cap) * 2), false);
  int32_t* values = s.tiles + (size_t(s.num_tiles) << kTileShift);
  std::fill(values, values + kTileCells, kNew);
  s.dir[tile] = ++s.num_tiles;
  return s.num_tiles;
}

void DistanceOracle::own_tiles(Search& s, size_t capacity, bool with_dir) const {
  if (with_dir && s.dir_owned.empty()) {
    s.dir_owned.assign(s.dir, s.dir + dir_size_);
    s.dir = s.dir_owned.data();
  }
  const size_t used = size_t(s.num_tiles) << kTileShift;
  if (s.tiles_owned.empty()) {
    std::vector<int32_t> fresh(capacity << kTileShift);
    std::copy(s.tiles, s.tiles + used, fresh.begin());
    s.tiles_owned = std::move(fresh);
  } else {
    s.tiles_owned.resize(capacity << kTileShift);
  }
  s.tiles = s.tiles_owned.data();
  s.tile_cap = uint32_t(capacity);
}

int32_t DistanceOracle::known(const Search& s, int32_t cell) const {
  if (s.bfs != nullptr) return bfs_known(s, cell);
  const int32_t* v = find(s, cell);
  if (v == nullptr) return s.exhausted ? kInf : -1;
  if (*v <= kClosed0) return kClosed0 - *v;
  if (*v >= 0) {
    if (*v & kExact) return *v & ~kExact;
    // An open cell's g is an upper bound; each closed neighbour m gives the lower bound
    // d(m) - 1. When they meet, g is exact and no search (nor re-aiming) is needed: the common
    // case for the cells next to an agent's path.
    int32_t lower = -1;
    for (int32_t n : grid_->neighbors(cell))
      if (const int32_t* w = find(s, n); w && *w <= kClosed0)
        lower = std::max(lower, kClosed0 - *w - 1);
    if (*v <= lower) return *v;
    // The heuristic bounds it from below too, and on a 4-connected grid (bipartite) every walk
    // between two cells has the same parity, so d = g as soon as g - h < 2. This answers most
    // queries for the neighbour that leads away from the goal, which PIBT asks about every step.
    if (*v - heuristic(cell, s.goal) < 2) return *v;
  }
  return s.exhausted ? kInf : -1;
}

int32_t DistanceOracle::known_and_mark(Search& s, int32_t cell) {
  const int32_t d = known(s, cell);
  if (d >= 0 && d != kInf) {
    // known() found the slot (a known finite distance has one); `s` is ours, so writable.
    int32_t* v = const_cast<int32_t*>(find(s, cell));
    if (*v >= 0) *v |= kExact;
  }
  return d;
}

void DistanceOracle::store_exact(Search& s, int32_t cell, int32_t d) {
  int32_t* v = slot(s, cell);
  if (*v <= kClosed0 || (*v >= 0 && (*v & kExact))) return;
  if (*v == d) {  // its open entry already carries d
    *v |= kExact;
    return;
  }
  // New, or open with a larger upper bound: a real path of length d, so an open entry with g = d
  // keeps the reverse search exact (it would have found the same g on reaching the cell).
  *v = d | kExact;
  s.open.push_back(pack(d + heuristic(cell, s.target), d, cell));
  std::push_heap(s.open.begin(), s.open.end(), std::greater<>{});
}

// Every path from `cell` to the goal (which is closed) enters the set of cells with an exact
// distance somewhere, so d(cell) = min over exact cells m of (steps to m outside the set) + d(m).
// A* from `cell` with the heuristic toward the goal (consistent, a lower bound on the rest) over
// the other cells finds that minimum; an open cell's g (a real path's length) closes a candidate
// path too. Candidates ("terminals") are exact totals, so the first one popped is optimal. The
// cells on the path found have exact distances as well (d minus the steps to them): stored.
int32_t DistanceOracle::local_search(Search& s, int32_t cell) {
  LocalScratch& w = local_scratch;
  w.reset();
  // Exact distance of a cell (-1: none) and an open cell's upper bound (-1: none), one probe.
  auto look = [&](int32_t c, int32_t& upper) {
    upper = -1;
    const int32_t* v = find(s, c);
    if (v == nullptr) return -1;
    if (*v <= kClosed0) return kClosed0 - *v;
    if (*v >= 0) {
      if (*v & kExact) return *v & ~kExact;
      upper = *v;
    }
    return -1;
  };
  auto terminal = [&](int32_t node, int32_t extra, int32_t total) {
    w.terminals.push_back({node, extra, total});
    w.push(total, false, 0, int32_t(w.terminals.size() - 1));
  };
  const int32_t start = w.node(cell);
  w.nodes[size_t(start)].g = 0;
  w.push(heuristic(cell, s.goal), true, 0, start);
  if (int32_t upper; look(cell, upper) < 0 && upper >= 0) terminal(start, -1, upper);
  int expansions = 0;
  while (!w.heap.empty()) {
    std::pop_heap(w.heap.begin(), w.heap.end(), std::greater<>{});
    const uint64_t key = w.heap.back();
    w.heap.pop_back();
    const int32_t index = int32_t(key & 0xfffffu);
    if (((key >> 32) & 1u) == 0) {
      const LocalScratch::Terminal t = w.terminals[size_t(index)];
      s.local_expanded += expansions;
      ++s.local_answers;
      if (t.extra >= 0) store_exact(s, t.extra, t.total - w.nodes[size_t(t.node)].g - 1);
      for (int32_t n = t.node; n >= 0; n = w.nodes[size_t(n)].parent)
        store_exact(s, w.nodes[size_t(n)].cell, t.total - w.nodes[size_t(n)].g);
      return t.total;
    }
    LocalScratch::Node& u = w.nodes[size_t(index)];
    if (u.done) continue;
    u.done = true;
    if (++expansions > kLocalBudget) break;
    const int32_t g = u.g, c = u.cell;
    for (int32_t n : grid_->neighbors(c)) {
      int32_t upper;
      if (const int32_t e = look(n, upper); e >= 0) {
        terminal(index, -1, g + 1 + e);
        continue;
      }
      if (upper >= 0) terminal(index, n, g + 1 + upper);
      const int32_t m = w.node(n);  // `u` may dangle from here on
      if (m < 0) {
        expansions = kLocalBudget + 1;
        break;
      }
      LocalScratch::Node& next = w.nodes[size_t(m)];
      if (next.g < 0 || g + 1 < next.g) {
        next.g = g + 1;
        next.parent = index;
        w.push(g + 1 + heuristic(n, s.goal), true, g + 1, m);
      }
    }
    if (expansions > kLocalBudget) break;
  }
  s.local_expanded += expansions;
  return -1;  // over budget (or no exact cell reachable: the reverse search decides)
}

int32_t DistanceOracle::peek(int agent, int32_t cell) const {
  if (all_free_) return manhattan(cell, goals_[size_t(agent)]);
  const Search& s = searches_[size_t(agent)];
  const int32_t k = s.dir == nullptr && s.bfs == nullptr ? -1 : known(s, cell);
  return k >= 0 ? k : free_box(cell, goals_[size_t(agent)]);
}

void DistanceOracle::retarget(Search& s, int32_t target) {
  // Drop stale entries and re-key the live ones for the new target.
  size_t k = 0;
  for (const uint64_t key : s.open) {
    const int32_t c = unpack_cell(key), g = unpack_g(key);
    if (open_g(*find(s, c)) != g) continue;
    s.open[k++] = pack(g + heuristic(c, target), g, c);
  }
  s.open.resize(k);
  std::make_heap(s.open.begin(), s.open.end(), std::greater<>{});
  s.target = target;
}

int32_t DistanceOracle::search(int agent, int32_t cell) {
  Search& s = searches_[size_t(agent)];
  if (s.bfs != nullptr) return bfs_get(agent, s, cell);
  if (s.dir == nullptr) {
    // Not searched yet: a query with a free rectangle to the goal needs no search (empty maps).
    if (const int32_t d = free_box(cell, goals_[size_t(agent)]); d >= 0) return d;
    if (bfs_first_ && !s.no_bfs) {
      init_bfs(s, goals_[size_t(agent)], agent);
      return bfs_get(agent, s, cell);
    }
    init(agent, s, goals_[size_t(agent)]);
  }
  if (const int32_t d = known_and_mark(s, cell); d >= 0) return d;
  if (s.exhausted) return kInf;
  if (const int32_t d = free_box(cell, s.goal); d >= 0) return d;
  if (s.first_cost < 0 && s.expanded > 0) s.first_cost = s.expanded;  // at its second query
  if (bfs_allowed_ && !s.no_bfs &&
      s.expanded + s.local_expanded - std::max<int64_t>(0, s.first_cost) >= bfs_switch_) {
    const int64_t expanded = s.expanded;  // the work done stays counted
    init_bfs(s, s.goal);
    s.expanded = expanded;
    return bfs_get(agent, s, cell);
  }
  if (s.target != cell && s.expanded > 0 && s.open.size() >= kLocalOpenMin)
    if (const int32_t d = local_search(s, cell); d >= 0) return d;
  // Re-aiming costs O(open list); once the open list is large, a query within a few cells of
  // the current target is cheaper to answer under the old ordering (any consistent heuristic
  // keeps closed distances exact). Small open lists (the first step) are always re-aimed: right
  // after closing the target, its neighbours would otherwise wait behind every tie of f.
  if (s.target != cell &&
      (manhattan(s.target, cell) > kNearTarget || s.open.size() < kReaimOpenMin))
    retarget(s, cell);
  while (!s.open.empty()) {
    std::pop_heap(s.open.begin(), s.open.end(), std::greater<>{});
    const uint64_t key = s.open.back();
    s.open.pop_back();
    const int32_t c = unpack_cell(key), g = unpack_g(key);
    int32_t* v = slot(s, c);
    if (open_g(*v) != g) continue;  // stale
    *v = kClosed0 - g;
    ++s.expanded;
    for (int32_t n : grid_->neighbors(c)) {
      int32_t* w = slot(s, n);  // may rehash: `v` is not used below
      if (*w == kNew || open_g(*w) > g + 1) {
        *w = g + 1;
        s.open.push_back(pack(g + 1 + heuristic(n, cell), g + 1, n));
        std::push_heap(s.open.begin(), s.open.end(), std::greater<>{});
      }
    }
    if (c == cell) return g;
  }
  s.exhausted = true;
  return kInf;
}

int64_t DistanceOracle::total_expansions() const {
  int64_t sum = retired_expansions_;
  for (const Search& s : searches_) sum += s.expanded;
  return sum;
}

int64_t DistanceOracle::local_answers() const {
  int64_t sum = retired_local_answers_;
  for (const Search& s : searches_) sum += s.local_answers;
  return sum;
}

int64_t DistanceOracle::local_expansions() const {
  int64_t sum = retired_local_expanded_;
  for (const Search& s : searches_) sum += s.local_expanded;
  return sum;
}

}  // namespace mapfbench::fhhf
