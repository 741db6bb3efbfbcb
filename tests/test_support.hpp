// Helpers shared by the tests: locating the tiny assets and building small instances in memory.
#pragma once

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "mapfbench/instance.hpp"

namespace mapfbench::testing {

inline std::string data_path(const std::string& name) {
  return std::string(MAPFBENCH_TEST_DATA_DIR) + "/" + name;
}

// Builds a grid from rows of '.'/'@'.
inline std::shared_ptr<const Grid> grid_from_rows(const std::vector<std::string>& rows) {
  std::ostringstream map;
  map << "type octile\nheight " << rows.size() << "\nwidth " << rows.at(0).size() << "\nmap\n";
  for (const auto& r : rows) map << r << "\n";
  std::istringstream in(map.str());
  return std::make_shared<const Grid>(Grid::parse(in, "inline.map"));
}

// Shelves with one-wide aisles, warehouse-10-20-10-2-1 in miniature (31 x 13): rows of 5-cell
// shelves between one-wide aisles, every sixth column open. Head-on meetings in the aisles are
// everywhere; only the open columns let two agents change order.
inline std::shared_ptr<const Grid> one_wide_aisles_grid() {
  std::vector<std::string> rows;
  for (int y = 0; y < 13; ++y) {
    std::string r(31, '.');
    if (y % 3 != 0)
      for (int x = 0; x < 31; ++x)
        if (x % 6 != 0) r[size_t(x)] = '@';
    rows.push_back(r);
  }
  return grid_from_rows(rows);
}

// An instance from (x, y) pairs.
inline Instance make_instance(std::shared_ptr<const Grid> grid,
                              const std::vector<std::pair<int, int>>& starts,
                              const std::vector<std::pair<int, int>>& goals) {
  Scenario scen;
  scen.source = "inline.scen";
  for (size_t i = 0; i < starts.size(); ++i) {
    ScenarioEntry e;
    e.map = "inline.map";
    e.width = grid->width();
    e.height = grid->height();
    e.sx = starts[i].first;
    e.sy = starts[i].second;
    e.gx = goals[i].first;
    e.gy = goals[i].second;
    e.line = int(i) + 2;
    scen.entries.push_back(e);
  }
  Instance inst = Instance::from_scenario(grid, scen, int(starts.size()));
  inst.map_path = "inline.map";
  return inst;
}

// The bench data folder or "" (tests that need it skip with a message).
std::string bench_dir_or_empty();

}  // namespace mapfbench::testing
