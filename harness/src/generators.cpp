// Random and warehouse map generators and the MovingAI-style random scenario generator. All
// randomness is SplitMix64 seeded from counter_hash, so a seed gives the same file everywhere.
#include "mapfbench/harness/generators.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numeric>
#include <queue>
#include <sstream>
#include <utility>
#include <vector>

#include "mapfbench/error.hpp"
#include "mapfbench/rng.hpp"

namespace mapfbench {

namespace {

// Stream ids under RngPurpose::generator, so map and scenario draws never share a stream.
constexpr uint64_t kStreamMap = 1;
constexpr uint64_t kStreamStarts = 2;
constexpr uint64_t kStreamGoals = 3;

// The first `k` elements of `v` become a uniform random k-subset in random order.
void partial_shuffle(std::vector<int32_t>& v, size_t k, SplitMix64& rng) {
  for (size_t i = 0; i < k && i + 1 < v.size(); ++i) {
    const size_t j = i + size_t(rng.below(uint64_t(v.size() - i)));
    std::swap(v[i], v[j]);
  }
}

}  // namespace

Grid generate_random_map(int width, int height, double obstacle_ratio, uint64_t seed) {
  if (width <= 0 || height <= 0)
    throw Error("random map: width and height must be positive, got " + std::to_string(width) +
                "x" + std::to_string(height));
  if (!(obstacle_ratio >= 0.0 && obstacle_ratio < 1.0))
    throw Error("random map: obstacle ratio must be in [0, 1), got " +
                std::to_string(obstacle_ratio));
  const size_t n = size_t(width) * size_t(height);
  if (n > size_t(Grid::kMaxCells))
    throw Error("random map: " + std::to_string(width) + " x " + std::to_string(height) +
                " is too large (at most " + std::to_string(Grid::kMaxCells) + " cells)");
  // An exact obstacle count (like MovingAI's random-32-32-10), not a per-cell coin flip, so the
  // ratio in the name is the ratio in the map.
  const auto obstacles = size_t(std::llround(obstacle_ratio * double(n)));
  std::vector<int32_t> cells(n);
  std::iota(cells.begin(), cells.end(), 0);
  SplitMix64 rng(counter_hash(seed, 0, 0, RngPurpose::generator, kStreamMap));
  partial_shuffle(cells, obstacles, rng);
  std::vector<uint8_t> passable(n, 1);
  for (size_t i = 0; i < obstacles; ++i) passable[size_t(cells[i])] = 0;
  const int percent = int(std::lround(obstacle_ratio * 100.0));
  return Grid(width, height, std::move(passable),
              "random-" + std::to_string(width) + "-" + std::to_string(height) + "-" +
                  std::to_string(percent));
}

namespace {

// Sums of products of int fields, saturating at INT64_MAX: a spec of huge fields is too large,
// never a wrapped-around small one.
int64_t sat(std::initializer_list<std::pair<int64_t, int64_t>> terms) {
  int64_t sum = 0;
  for (const auto& [a, b] : terms) {
    int64_t p = 0;
    if (__builtin_mul_overflow(a, b, &p) || __builtin_add_overflow(sum, p, &sum))
      return std::numeric_limits<int64_t>::max();
  }
  return sum;
}

}  // namespace

int64_t WarehouseSpec::width() const {
  return sat({{2, 1},
              {2, resolved_border()},
              {shelf_cols, shelf_length},
              {int64_t(shelf_cols) - 1, corridor}});
}

int64_t WarehouseSpec::height() const {
  return sat({{2, 1}, {corridor, 1}, {shelf_rows, int64_t(shelf_width) + corridor}});
}

std::string WarehouseSpec::name() const {
  return "warehouse-" + std::to_string(shelf_cols) + "-" + std::to_string(shelf_rows) + "-" +
         std::to_string(shelf_length) + "-" + std::to_string(shelf_width) + "-" +
         std::to_string(corridor);
}

WarehouseSpec WarehouseSpec::from_name(const std::string& name) {
  const std::string prefix = "warehouse-";
  auto fail = [&]() -> WarehouseSpec {
    throw Error("warehouse name '" + name +
                "': expected warehouse-<shelf_cols>-<shelf_rows>-<shelf_length>-<shelf_width>-"
                "<corridor> with positive integers, e.g. warehouse-10-20-10-2-1");
  };
  if (name.compare(0, prefix.size(), prefix) != 0) return fail();
  std::vector<int> v;
  std::istringstream ss(name.substr(prefix.size()));
  std::string part;
  while (std::getline(ss, part, '-')) {
    if (part.empty() || part.size() > 6 ||
        part.find_first_not_of("0123456789") != std::string::npos)
      return fail();
    v.push_back(std::stoi(part));
    if (v.back() <= 0) return fail();
  }
  if (v.size() != 5) return fail();
  WarehouseSpec s;
  s.shelf_cols = v[0];
  s.shelf_rows = v[1];
  s.shelf_length = v[2];
  s.shelf_width = v[3];
  s.corridor = v[4];
  return s;
}

Grid generate_warehouse_map(const WarehouseSpec& spec) {
  if (spec.shelf_cols <= 0 || spec.shelf_rows <= 0 || spec.shelf_length <= 0 ||
      spec.shelf_width <= 0 || spec.corridor <= 0)
    throw Error("warehouse map: shelf counts, sizes and corridor must be positive");
  if (spec.border < -1) throw Error("warehouse map: border must be >= 0 (or -1 for the default)");
  const int64_t w64 = spec.width(), h64 = spec.height();
  if (w64 > Grid::kMaxCells || h64 > Grid::kMaxCells || w64 * h64 > Grid::kMaxCells)
    throw Error("warehouse map: " + std::to_string(w64) + " x " + std::to_string(h64) +
                " is too large (at most " + std::to_string(Grid::kMaxCells) + " cells)");
  const int w = int(w64), h = int(h64);
  const int border = int(spec.resolved_border());  // fits: the map does
  std::vector<uint8_t> cells(size_t(w) * size_t(h), 1);
  auto block = [&](int x, int y) { cells[size_t(y) * size_t(w) + size_t(x)] = 0; };
  for (int x = 0; x < w; ++x) {
    block(x, 0);
    block(x, h - 1);
  }
  for (int y = 0; y < h; ++y) {
    block(0, y);
    block(w - 1, y);
  }
  // Shelf block (c, r) starts after the wall, the border and c (length + corridor) columns; rows
  // likewise after the wall and the top corridor. Its free cells all touch a corridor, so every
  // free cell of the map stays connected.
  for (int r = 0; r < spec.shelf_rows; ++r) {
    const int y0 = 1 + spec.corridor + r * (spec.shelf_width + spec.corridor);
    for (int c = 0; c < spec.shelf_cols; ++c) {
      const int x0 = 1 + border + c * (spec.shelf_length + spec.corridor);
      for (int dy = 0; dy < spec.shelf_width; ++dy)
        for (int dx = 0; dx < spec.shelf_length; ++dx) block(x0 + dx, y0 + dy);
    }
  }
  return Grid(w, h, std::move(cells), spec.name());
}

double octile_distance(const Grid& grid, int32_t from, int32_t to) {
  // Dijkstra on the 8-connected grid; a diagonal step needs both orthogonal cells free, which
  // is what MovingAI's published optimal lengths assume (checked against their files).
  const double kDiag = std::sqrt(2.0);
  std::vector<double> dist(size_t(grid.size()), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[size_t(from)] = 0;
  open.emplace(0.0, from);
  const auto free = [&](int x, int y) { return grid.inside(x, y) && grid.passable(grid.id(x, y)); };
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (u == to) return d;
    if (d > dist[size_t(u)]) continue;
    const int ux = grid.x(u), uy = grid.y(u);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !free(ux + dx, uy + dy)) continue;
        if (dx != 0 && dy != 0 && (!free(ux + dx, uy) || !free(ux, uy + dy))) continue;
        const double nd = d + (dx != 0 && dy != 0 ? kDiag : 1.0);
        const int32_t v = grid.id(ux + dx, uy + dy);
        if (nd < dist[size_t(v)]) {
          dist[size_t(v)] = nd;
          open.emplace(nd, v);
        }
      }
  }
  return std::numeric_limits<double>::infinity();
}

Scenario generate_random_scenario(const Grid& grid, int agents, uint64_t seed,
                                  const std::string& map_name) {
  if (agents <= 0)
    throw Error("random scenario: number of agents must be positive, got " +
                std::to_string(agents));
  std::vector<int32_t> component;
  for (int32_t c = 0; c < grid.size(); ++c)
    if (grid.passable(c) && grid.component(c) == grid.largest_component()) component.push_back(c);
  if (size_t(agents) > component.size())
    throw Error("random scenario: " + std::to_string(agents) +
                " agents do not fit: the largest connected component of " + map_name + " has " +
                std::to_string(component.size()) + " cells");
  const auto k = size_t(agents);
  std::vector<int32_t> starts = component, goals = component;
  SplitMix64 start_rng(counter_hash(seed, 0, 0, RngPurpose::generator, kStreamStarts));
  SplitMix64 goal_rng(counter_hash(seed, 0, 0, RngPurpose::generator, kStreamGoals));
  partial_shuffle(starts, k, start_rng);
  partial_shuffle(goals, k, goal_rng);
  starts.resize(k);
  goals.resize(k);
  // An agent whose goal is its own start is a non-task; swapping its goal with the next agent's
  // fixes it without creating another (goals and starts are both distinct).
  if (k > 1)
    for (size_t i = 0; i < k; ++i)
      if (goals[i] == starts[i]) std::swap(goals[i], goals[(i + 1) % k]);

  Scenario scen;
  scen.source = map_name;
  scen.entries.reserve(k);
  for (size_t i = 0; i < k; ++i) {
    ScenarioEntry e;
    e.map = map_name;
    e.width = grid.width();
    e.height = grid.height();
    e.sx = grid.x(starts[i]);
    e.sy = grid.y(starts[i]);
    e.gx = grid.x(goals[i]);
    e.gy = grid.y(goals[i]);
    e.optimal = octile_distance(grid, starts[i], goals[i]);
    e.bucket = int(std::floor(e.optimal / 4.0));
    e.line = int(i) + 2;
    scen.entries.push_back(std::move(e));
  }
  return scen;
}

}  // namespace mapfbench
