// Map and scenario generators, written in MovingAI format so demos and tests run on a fresh
// machine without downloading the benchmark.
#pragma once

#include <cstdint>
#include <string>

#include "mapfbench/grid.hpp"
#include "mapfbench/scenario.hpp"

namespace mapfbench {

// round(obstacle_ratio * width * height) obstacles on distinct uniformly random cells
// (0 <= ratio < 1), a pure function of `seed`. Named "random-W-H-P" (P = ratio in percent).
Grid generate_random_map(int width, int height, double obstacle_ratio, uint64_t seed);

// A warehouse: a one-cell outer wall, a free docking border left and right, and between them a
// grid of shelf blocks separated by corridors. MovingAI's warehouse maps are named
// `warehouse-<shelf_cols>-<shelf_rows>-<shelf_length>-<shelf_width>-<corridor>`; with the
// default border (25 * corridor) this layout reproduces warehouse-10-20-10-2-1 and
// warehouse-20-40-10-2-2 cell for cell (tests/framework/generators_test.cpp checks it).
struct WarehouseSpec {
  int shelf_cols = 10;    // shelf blocks per row, along x
  int shelf_rows = 20;    // rows of shelf blocks, along y
  int shelf_length = 10;  // cells per block along x
  int shelf_width = 2;    // cells per block along y
  int corridor = 1;       // free cells between blocks, and above the first / below the last row
  int border = -1;        // free columns left and right of the shelves; -1: 25 * corridor

  int64_t resolved_border() const { return border >= 0 ? border : 25 * int64_t(corridor); }
  int64_t width() const;  // 64-bit: a spec may describe a map too large for a Grid
  int64_t height() const;
  // "warehouse-10-20-10-2-1" (the border is not part of MovingAI's names).
  std::string name() const;
  // Parses a MovingAI warehouse name; throws Error on anything else.
  static WarehouseSpec from_name(const std::string& name);
};
Grid generate_warehouse_map(const WarehouseSpec& spec);

// `agents` agents with distinct starts and distinct goals (and no agent's goal equal to its own
// start, unless the component has a single cell), all in the largest connected component.
// Bucket and optimal length are filled in as MovingAI does: optimal = shortest 8-connected path
// (diagonal sqrt 2, no corner cutting), bucket = floor(optimal / 4). `map_name` is written into
// the map column (MovingAI writes the map's file name, e.g. "random-32-32-10.map").
Scenario generate_random_scenario(const Grid& grid, int agents, uint64_t seed,
                                  const std::string& map_name);

// The MovingAI octile distance used for the optimal-length column (exposed for tests).
double octile_distance(const Grid& grid, int32_t from, int32_t to);

}  // namespace mapfbench
