// Test helpers that need the framework.
#include "tests/test_support.hpp"

#include "mapfbench/harness/run.hpp"

namespace mapfbench::testing {

std::string bench_dir_or_empty() { return bench_dir(); }

}  // namespace mapfbench::testing
