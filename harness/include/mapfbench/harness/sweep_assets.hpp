// Maps and scenarios a sweep generates itself (generators.hpp), written into OUT/maps/ and
// OUT/scens/. Generation is a pure function of the config, so every shard and every resume
// writes the same bytes; a file that exists with other bytes is an error, never overwritten.
#pragma once

#include <string>

#include "mapfbench/harness/sweep_config.hpp"

namespace mapfbench {

// Writes every generated map and scenario of `cfg` under `out_dir`; returns how many files were
// written (0 when all were already there).
int materialize_sweep_assets(const SweepConfig& cfg, const std::string& out_dir);

}  // namespace mapfbench
