// libFuzzer target: the LaCAM result reader on arbitrary bytes, then the independent validator
// and the metrics on what it read, against a fixed two-agent instance on an 8x8 map. Bad input
// must be a mapfbench::Error; an invalid solution must be a Violation; anything else is a bug.
// Without libFuzzer, replay_main.cpp runs it over corpus/lacam/.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/lacam_format.hpp"
#include "mapfbench/instance.hpp"
#include "mapfbench/metrics.hpp"
#include "mapfbench/validator.hpp"

namespace {

const mapfbench::Instance& instance() {
  static const mapfbench::Instance inst = [] {
    mapfbench::Instance i;
    i.grid = std::make_shared<const mapfbench::Grid>(8, 8, std::vector<uint8_t>(64, 1), "e8");
    i.starts = {i.grid->id(0, 0), i.grid->id(7, 0)};
    i.goals = {i.grid->id(7, 7), i.grid->id(0, 7)};
    return i;
  }();
  return inst;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const mapfbench::LacamResult r = mapfbench::read_lacam(in, *instance().grid, "fuzz.txt");
    if (!mapfbench::validate(instance(), r.solution)) {
      const mapfbench::Metrics m = mapfbench::compute_metrics(instance(), r.solution);
      if (m.soc < m.soc_lb || m.makespan < m.makespan_lb) __builtin_trap();
    }
  } catch (const mapfbench::Error&) {
  }
  return 0;
}
