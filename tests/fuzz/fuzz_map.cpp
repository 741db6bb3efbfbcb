// libFuzzer target: Grid::parse on arbitrary bytes. Bad input must be a mapfbench::Error; a
// crash, any other exception, a sanitizer report, a hang or memory past libFuzzer's
// -rss_limit_mb is a bug. Without libFuzzer, replay_main.cpp runs it over corpus/map/.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "mapfbench/error.hpp"
#include "mapfbench/grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const mapfbench::Grid g = mapfbench::Grid::parse(in, "fuzz.map");
    // What parsing accepts is consistent: every neighbour is a passable cell of the grid.
    for (int32_t c = 0; c < g.size(); ++c)
      for (const int32_t v : g.neighbors(c))
        if (v < 0 || v >= g.size() || !g.passable(v) || !g.passable(c)) __builtin_trap();
  } catch (const mapfbench::Error&) {
  }
  return 0;
}
