// libFuzzer target: Scenario::parse on arbitrary bytes, then an Instance of its agents on a
// fixed 8x8 map (the checks every planner relies on). Bad input must be a mapfbench::Error;
// anything else is a bug. Without libFuzzer, replay_main.cpp runs it over corpus/scenario/.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "mapfbench/error.hpp"
#include "mapfbench/grid.hpp"
#include "mapfbench/instance.hpp"
#include "mapfbench/scenario.hpp"

namespace {

std::shared_ptr<const mapfbench::Grid> map8() {
  // Empty but for two blocked cells, so "blocked" and "unreachable" checks are reachable too.
  static const auto g = [] {
    std::vector<uint8_t> cells(64, 1);
    cells[9] = cells[18] = 0;
    return std::make_shared<const mapfbench::Grid>(8, 8, std::move(cells), "empty-8-8");
  }();
  return g;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const mapfbench::Scenario scen = mapfbench::Scenario::parse(in, "fuzz.scen");
    for (const auto& e : scen.entries)
      if (e.sx < 0 || e.sy < 0 || e.gx < 0 || e.gy < 0 || e.sx >= e.width || e.gx >= e.width ||
          e.sy >= e.height || e.gy >= e.height)
        __builtin_trap();  // parsing promised coordinates inside the line's map
    if (!scen.entries.empty()) {
      const int agents = int(std::min<size_t>(scen.entries.size(), 64));
      const mapfbench::Instance inst = mapfbench::Instance::from_scenario(map8(), scen, agents);
      if (inst.num_agents() != agents) __builtin_trap();
    }
  } catch (const mapfbench::Error&) {
  }
  return 0;
}
