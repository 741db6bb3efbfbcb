// A solution: the configuration at every timestep 0..T (configs[0] = the starts); and a path,
// one agent's cells at t = 0..T.
#pragma once

#include <cstdint>
#include <vector>

#include "mapfbench/instance.hpp"

namespace mapfbench {

using Solution = std::vector<Config>;
using Path = std::vector<int32_t>;

}  // namespace mapfbench
