// libFuzzer target: a sweep configuration from arbitrary bytes, read and expanded (planners
// built, the product counted) with a small max_runs. Paths resolve in tests/data/sweep; inputs
// that could reach further (a '/', a ${VAR}) are skipped, so the fuzzer tests the parser rather
// than globbing the whole disk. Bad input must be a mapfbench::Error; anything else is a bug.
// Without libFuzzer, replay_main.cpp runs it over corpus/sweep_config/.
#include <cstddef>
#include <cstdint>
#include <string>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/sweep_config.hpp"
#include "mapfbench/harness/sweep_plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.find('/') != std::string::npos || text.find("${") != std::string::npos) return 0;
  mapfbench::SweepLoadOptions options;
  options.max_runs = 2000;  // the bound under test, small enough to expand fast
  try {
    const mapfbench::SweepConfig cfg =
        mapfbench::parse_sweep_config(text, "fuzz.yaml", MAPFBENCH_FUZZ_DATA_DIR "/sweep", options);
    const mapfbench::SweepPlan plan = mapfbench::expand_sweep(cfg, "fuzz-out");
    if (plan.runs.empty() || plan.runs.size() > options.max_runs.value()) __builtin_trap();
  } catch (const mapfbench::Error&) {
  }
  return 0;
}
