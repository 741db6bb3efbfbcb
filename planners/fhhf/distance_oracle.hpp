// Exact goal distances for FHHF (a Distances engine), computed only as far as the queries need:
// one resumable reverse A* per agent (Silver, "Cooperative Pathfinding", AIIDE 2005, Reverse
// Resumable A*), searched from the agent's goal toward the queried cell with the Manhattan
// heuristic.
//
// Why not a full BFS per goal: the first executed step only needs distances around each agent's
// start, and a full BFS of warehouse-20-40-10-2-2 for 900 goals costs ~700 ms. Exactness: a cell
// is closed only when popped with the minimal f under a consistent heuristic, and that holds for
// any consistent heuristic at pop time, so the search may be re-aimed at each new query cell
// (the open list is re-keyed) and closed distances stay exact.
//
// Re-keying costs O(open list), and at thousands of agents that was most of a step: a query far
// from the last target is first answered by a small forward search from the queried cell to the
// cells whose distance is already exact (see local_search), under a fixed expansion budget (not
// time, so answers and costs are the same at any thread count); only when that budget runs out
// is the reverse search re-aimed. Distances found that way are stored in the agent's table as
// open cells proven exact, so they and the reverse search stay consistent.
//
// The heuristic is computed once per map, not per agent: the larger of the Manhattan distance
// and a differential heuristic over a few landmarks (|d(L, u) - d(L, v)| <= d(u, v) for every
// landmark L, by the triangle inequality; consistent, so the searches stay exact). Landmarks are
// picked farthest-first, one BFS each; on mazes and maps with long walls this is what keeps the
// reverse searches from flooding the map.
//
// An agent's reverse A* that has become expensive (past kBfsSwitch expansions, its own and the
// local searches': a goal far away across a large map, many queries off its band) is replaced by
// a lazy breadth-first search from the goal over a dense 16-bit table of the passable cells, and
// so is every search for a new goal (lifelong set_goal). The BFS settles a disk around the goal
// at a few nanoseconds a cell, after which every query inside it is one array read, never a
// local search or a re-aiming. Only where the tables of all agents fit (kBfsMaxBytes); distances
// are exact either way, but the callers of peek/estimate see which cells are known yet, so a
// solution can differ between the modes (orz900d, random-1: SOC 1,148,666 with the reverse A*,
// 1,148,326 with the BFS). On small maps (kBfsFirstCells) and sparse ones every search is such a
// BFS from the start, run bit-parallel over row bitsets (bit_layer) where the map is compact enough
// for that to be cheaper.
//
// Thread safety, as DistanceTable: queries for different agents may run concurrently; queries
// for one agent must come from one thread at a time (FHHF partitions every parallel stage by
// agent).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <span>
#include <vector>

#include "mapfbench/distances.hpp"
#include "mapfbench/grid.hpp"

namespace mapfbench::fhhf {

class DistanceOracle final : public Distances {
 public:
  // Slot value flag: an open cell whose g is proven exact.
  static constexpr int32_t kExact = int32_t(1) << 30;

  // On maps with at most this many passable cells every search is a BFS from the start: a
  // whole BFS costs less there than the reverse A*'s bookkeeping for the first queries
  // (measured: the first step on 32 x 32 to 128 x 128 maps; above, the warehouses and the
  // 256 x 256 cities lose). So it is on sparse maps of any size (at most a quarter of the cells
  // passable; see the constructor).
  static constexpr int32_t kBfsFirstCells = 16384;

  // `landmarks`: how many landmarks the heuristic uses (0: Manhattan only). `bfs_first_cells`:
  // see kBfsFirstCells (0: always start with the reverse A*, as the tests of the A* do).
  DistanceOracle(const Grid& grid, std::span<const int32_t> goals, int landmarks = 8,
                 int32_t bfs_first_cells = kBfsFirstCells);

  // Exact 4-connected distance from `cell` to the agent's goal (kInf when unreachable). Inline
  // for the common case of the small maps, a cell the agent's bit-parallel BFS has reached
  // (one read: PIBT's rollouts ask thousands per step).
  int32_t get(int agent, int32_t cell) override {
    // A map without a blocked cell (the empty maps): every distance is Manhattan, every query
    // one inline subtraction (PIBT's rollouts ask thousands per step there).
    if (all_free_) return manhattan(cell, goals_[size_t(agent)]);
    const Search& s = searches_[size_t(agent)];
    if (s.bits != nullptr) {
      const uint16_t d = s.bfs[size_t(cell)];
      if (d != kUnseen16) return d;
    }
    return search(agent, cell);
  }
  // The exact distance if already known without searching, else -1.
  int32_t peek(int agent, int32_t cell) const;
  // A lower bound without searching: the exact distance when known, else the heuristic (an
  // admissible estimate; finite even where the goal is unreachable).
  int32_t estimate(int agent, int32_t cell) const {
    const int32_t k = peek(agent, cell);
    return k >= 0 ? k : heuristic(cell, goals_[size_t(agent)]);
  }

  // The heuristic alone (admissible), for a caller that has just peeked in vain.
  int32_t lower_bound(int agent, int32_t cell) const {
    return heuristic(cell, goals_[size_t(agent)]);
  }

  int num_agents() const override { return static_cast<int>(searches_.size()); }
  // Landmarks in use: those asked for, or 0 where Manhattan is as good (see build_landmarks).
  int num_landmarks() const { return num_landmarks_; }
  int64_t expansions(int agent) const { return searches_[size_t(agent)].expanded; }
  int64_t total_expansions() const;
  // Queries answered by the local forward search instead of re-aiming, and its expansions.
  int64_t local_answers() const;
  int64_t local_expansions() const;

  // Lifelong MAPF: the agent heads for `goal` from now on (called between steps, from one
  // thread). Its search for the old goal is kept in a cache per goal cell (least recently used
  // first out, bounded memory) and a cached search of the new goal is taken over, so a goal
  // that comes back costs nothing; otherwise the agent's search starts afresh at its next query.
  // Defined in distance_oracle_goals.cpp.
  void set_goal(int agent, int32_t goal);
  // Agents whose search is a lazy BFS now (see the header comment).
  int bfs_searches() const;
  // Searches in the goal cache, and how often set_goal found one there.
  size_t cached_goals() const;
  int64_t goal_cache_hits() const;

 private:
  // One agent's search. Cell -> value (g >= 0 while open, | kExact once proven exact; -2 - g
  // closed; -1 new) in tiles of 8 x 8 cells allocated when the search first touches one, found
  // through a directory with one entry per tile of the map: an agent costs memory in proportion
  // to what it explored, and a search's neighbours are mostly in the tile it is in (an
  // open-addressing hash scattered them over the whole table: a quarter of the first step in
  // its probes). The open list is a binary min-heap of packed keys (f, then deeper g first, then
  // cell), deleted lazily: an entry is stale when the table's g for its cell differs. The first
  // directory and tiles of every agent are slices of shared slabs (see dir_slab_), later tiles
  // the agent's own vector.
  struct Search {
    // Lazy BFS mode; null `bfs`: reverse A* mode. Either bit-parallel in the agent's slices of
    // the shared slabs (small maps, `bits` set): distance per cell of the grid (kUnseen16 = not
    // yet), the visited cells and two frontier buffers as row bitsets (see bit_layer), the
    // current one `bit_cur`, its rows [bit_lo, bit_hi] (empty when bit_lo > bit_hi), the rows
    // buffer b may hold non-zero [bit_rows[b][0], bit_rows[b][1]], and the distance of the
    // current frontier. Or in vectors of its own: distance per passable cell and the passable
    // indices of the frontier still to expand from `head` on (compacted now and then).
    uint16_t* bfs = nullptr;
    std::vector<uint16_t> bfs_owned;
    std::vector<int32_t> frontier;
    size_t head = 0;
    int32_t* queue = nullptr;  // else the queue: the agent's slice of queue_cells_ (up to tail)
    size_t tail = 0;
    uint64_t* bits = nullptr;
    int32_t bit_lo = 0, bit_hi = -1;
    int32_t bit_rows[2][2] = {{0, -1}, {0, -1}};
    uint8_t bit_cur = 0;
    uint16_t bit_dist = 0;
    uint32_t* dir = nullptr;   // per tile of the map: 0 none yet, else 1 + its index in `tiles`
    int32_t* tiles = nullptr;  // kTileCells values per tile
    uint32_t num_tiles = 0, tile_cap = 0;
    std::vector<uint32_t> dir_owned;
    std::vector<int32_t> tiles_owned;
    std::vector<uint64_t> open;
    int32_t target = -1;
    int32_t goal = -1;
    bool exhausted = false;
    bool no_bfs = false;      // its BFS overflowed 16 bits: reverse A* for this goal
    int64_t first_cost = -1;  // expansions of its first query (not a reason to switch)
    int64_t expanded = 0;
    int64_t local_answers = 0;
    int64_t local_expanded = 0;
  };

  static constexpr uint16_t kUnseen16 = 0xffff;
  // Memory the BFS tables of all agents at once may take; above it, goal changes keep the
  // reverse A* (huge maps with many agents).
  static constexpr size_t kBfsMaxBytes = size_t(1) << 30;
  // Expansions after which a reverse A* is replaced by the BFS, not counting its first query
  // (which every agent needs, and which the A* answers along a band): at least this many, and
  // at least 1/32 of the passable cells (an A* expansion costs several BFS ones).
  static constexpr int64_t kBfsSwitch = 1024;

  // get() past its inline case: looks up or searches.
  int32_t search(int agent, int32_t cell);
  void init(int agent, Search& s, int32_t goal);
  // Lazy BFS mode (distance_oracle_goals.cpp).
  // `agent` >= 0: in the agent's slab slices (bit-parallel where bit_bfs_, else the queue BFS's
  // table in queue_slab_), else in vectors of its own.
  void init_bfs(Search& s, int32_t goal, int agent = -1);
  int32_t bfs_get(int agent, Search& s, int32_t cell);
  int32_t bfs_known(const Search& s, int32_t cell) const;
  // Expands a BFS of its own until passable index `want` has a distance (or the frontier is
  // empty).
  void bfs_expand(Search& s, size_t want);
  // Bit-parallel BFS: expands the frontier by one layer at once, 64 cells per word.
  void bit_layer(Search& s);
  // Moves a search out of the shared slabs into vectors of its own (before the goal cache
  // keeps it: the agent's slab slices go to its next search).
  void own_bfs(Search& s);
  // Finds or inserts (value -1 = new, never seen); may move the tiles (earlier pointers dangle).
  int32_t* slot(Search& s, int32_t cell) {
    const uint32_t code = tile_code_[size_t(cell)];
    uint32_t t = s.dir[code >> kTileShift];
    if (t == 0) t = new_tile(s, code >> kTileShift);
    return s.tiles + (size_t(t - 1) << kTileShift) + (code & (kTileCells - 1));
  }
  const int32_t* find(const Search& s, int32_t cell) const {
    if (s.dir == nullptr) return nullptr;
    const uint32_t code = tile_code_[size_t(cell)];
    const uint32_t t = s.dir[code >> kTileShift];
    if (t == 0) return nullptr;
    return s.tiles + (size_t(t - 1) << kTileShift) + (code & (kTileCells - 1));
  }
  uint32_t new_tile(Search& s, uint32_t tile);  // allocates a tile of kNew values: 1 + its index
  // Moves a search's tiles (and with_dir, its directory) out of the shared slabs into vectors
  // of its own, with room for `capacity` tiles (at least those in use).
  void own_tiles(Search& s, size_t capacity, bool with_dir) const;
  void retarget(Search& s, int32_t target);
  int32_t known(const Search& s, int32_t cell) const;  // exact without searching, or -1
  // As known, and remembers an open cell it proved exact (one probe next time).
  int32_t known_and_mark(Search& s, int32_t cell);
  // The exact distance of `cell` by a forward search to the exact cells, or -1 when it needs
  // more than a fixed number of expansions. Stores what it proves (see the header comment).
  int32_t local_search(Search& s, int32_t cell);
  // `cell` has exact distance d: mark it so, keeping the reverse search's open list complete.
  void store_exact(Search& s, int32_t cell, int32_t d);
  int32_t manhattan(int32_t a, int32_t b) const {
    return std::abs(x_[size_t(a)] - x_[size_t(b)]) + std::abs(y_[size_t(a)] - y_[size_t(b)]);
  }
  // Manhattan when the rectangle spanned by a and b has no blocked cell (a monotone path runs
  // inside it, so the distance is exact), else -1: no search at all for such a query (on an
  // empty map, none for any). Four reads of the blocked-cell prefix sums.
  int32_t free_box(int32_t a, int32_t b) const {
    const int32_t x0 = std::min(x_[size_t(a)], x_[size_t(b)]);
    const int32_t x1 = std::max(x_[size_t(a)], x_[size_t(b)]) + 1;
    const int32_t y0 = std::min(y_[size_t(a)], y_[size_t(b)]);
    const int32_t y1 = std::max(y_[size_t(a)], y_[size_t(b)]) + 1;
    const size_t w = size_t(grid_->width()) + 1;
    const int32_t* p = blocked_sum_.data();
    const int32_t blocked = p[size_t(y1) * w + size_t(x1)] - p[size_t(y0) * w + size_t(x1)] -
                            p[size_t(y1) * w + size_t(x0)] + p[size_t(y0) * w + size_t(x0)];
    return blocked == 0 ? (x1 - x0) + (y1 - y0) - 2 : -1;
  }
  // Admissible, consistent estimate of d(a, b): Manhattan or the landmarks' bound, the larger.
  int32_t heuristic(int32_t a, int32_t b) const {
    int32_t h = manhattan(a, b);
    const uint16_t* la = &landmark_dist_[size_t(a) * size_t(num_landmarks_)];
    const uint16_t* lb = &landmark_dist_[size_t(b) * size_t(num_landmarks_)];
    for (int k = 0; k < num_landmarks_; ++k) {
      if (la[k] == kFar || lb[k] == kFar) continue;  // another component than the landmark's
      h = std::max(h, std::abs(int32_t(la[k]) - int32_t(lb[k])));
    }
    return h;
  }
  void build_landmarks(int wanted);
  bool manhattan_near_exact() const;  // build_landmarks' probe alone (see the constructor)

  const Grid* grid_;
  std::vector<int32_t> goals_;
  std::vector<int32_t> x_, y_;  // coordinates per cell (no divisions in the heuristic)
  // Blocked cells in [0, x) x [0, y) at y * (width + 1) + x (free_box).
  std::vector<int32_t> blocked_sum_;
  static constexpr uint16_t kFar = 0xffff;  // landmark distance: unreachable (or too far)
  int num_landmarks_ = 0;
  std::vector<uint16_t> landmark_dist_;  // cell-major: the landmarks of one cell side by side
  std::vector<Search> searches_;
  // Tiles: 8 x 8 cells; per cell its tile (high bits) and its place in the tile (low 6 bits).
  static constexpr uint32_t kTileShift = 6;
  static constexpr uint32_t kTileCells = uint32_t(1) << kTileShift;
  std::vector<uint32_t> tile_code_;
  size_t dir_size_ = 0;  // tiles of the map
  // Directories and first tiles of all agents, allocated once untouched and advised onto huge
  // pages: on virtual machines a page fault costs microseconds, and 900 agents x 8 KiB of fresh
  // 4 KiB pages was a fifth of the first step. Only the tiles a search touches are written.
  std::unique_ptr<uint32_t[]> dir_slab_;
  uint32_t* dir_slab_base_ = nullptr;
  std::unique_ptr<int32_t[]> tile_slab_;
  int32_t* tile_slab_base_ = nullptr;
  uint32_t first_tiles_ = 0;  // tiles per agent in tile_slab_

  // Lifelong goal changes (distance_oracle_goals.cpp): the cache of searches by goal cell, and
  // the expansions of searches no agent holds any more (so total_expansions stays the work
  // done).
  struct GoalCache;
  std::shared_ptr<GoalCache> goal_cache_;
  // Cell -> index among passable cells, -1 blocked (BFS): the grid's; null where no BFS fits.
  const int32_t* passable_index_ = nullptr;
  // Neighbours in passable-index space (CSR), so the BFS never maps cells back and forth. Only
  // the queue BFS uses them (build_passable_adjacency).
  std::vector<int32_t> passable_offsets_, passable_adjacency_;
  void build_passable_adjacency();
  // Small maps (bfs_first_): every agent's BFS table (per cell of the grid), one slice per agent,
  // allocated once untouched and advised onto huge pages (a fresh vector per agent was hundreds of
  // page faults in the first step, contended between the threads).
  std::unique_ptr<uint16_t[]> bfs_slab_;
  uint16_t* bfs_slab_base_ = nullptr;
  // The same for the queue BFS (bfs_first_ maps without the bit-parallel one): every agent's
  // table per passable cell, one slice per agent.
  std::unique_ptr<uint16_t[]> queue_slab_;
  uint16_t* queue_slab_base_ = nullptr;
  // And, where those slices take at most kQueueSlabBytes, every agent's queue: a slice with
  // room for every passable cell (each is queued at most once), so it never grows or compacts.
  // A larger slab costs more than it saves: its huge pages are zeroed whole, while a search
  // queues only the disk it floods (measured, random-1..3, one step: den312d's 2.4 MB, page
  // faults 830-856 -> 477-499 and the first step 6.8 -> 5.4 ms; ht_chantry's 22 MB, faults
  // 3,550-4,020 -> 990-1,020 but 30-43 -> 38-52 ms).
  static constexpr size_t kQueueSlabBytes = size_t(8) << 20;
  std::unique_ptr<int32_t[]> queue_slab_cells_;
  int32_t* queue_cells_ = nullptr;
  // Bit-parallel BFS (bfs_first_ maps): the passable cells as row bitsets, words per row, and
  // the agents' bitsets (visited + two frontiers, 3 * rows * words each).
  std::vector<uint64_t> passable_bits_;
  int32_t bit_words_ = 0;
  std::unique_ptr<uint64_t[]> bits_slab_;
  uint64_t* bits_slab_base_ = nullptr;
  int32_t passable_count_ = 0;
  bool all_free_ = false;  // no blocked cell at all: every distance is Manhattan
  bool bfs_allowed_ = false;
  bool bfs_first_ = false;  // every search a BFS (small maps, see kBfsFirstCells)
  bool bit_bfs_ = false;    // and bit-parallel, in the slabs (compact maps, see the constructor)
  int64_t bfs_switch_ = 0;
  int64_t retired_expansions_ = 0;
  int64_t retired_local_answers_ = 0, retired_local_expanded_ = 0;
};

}  // namespace mapfbench::fhhf
