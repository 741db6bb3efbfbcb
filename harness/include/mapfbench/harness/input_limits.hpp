// The bounds every numeric input of the harness is checked against, the command line's flags and
// the sweep configuration's keys alike, so a typo or a hostile file fails with the range in words
// instead of overflowing, truncating or exhausting the machine.
#pragma once

#include <cstdint>

#include "mapfbench/param_range.hpp"

namespace mapfbench {

// Threads of one run, and runs at once (--jobs): far above any machine's cores, far below what
// would exhaust the process. A run's record says how many threads it actually got.
constexpr int kMaxThreads = 1024;
constexpr int kMaxJobs = 1024;
// 10^6 s (11.6 days) per run, 10^9 ms per step: longer is a typo, and the bound keeps every limit
// derived from them (the grace, the hard kill, matched budgets) exact in the clock's ticks.
constexpr double kMaxTimeLimitS = 1e6;
constexpr double kMaxStepTimeLimitMs = 1e9;
// Shards of one sweep (--shard I/N, merge --shards N): a shard per unit of the largest sweep
// is far below this, and merge keeps a counter per shard.
constexpr int kMaxShards = 1'000'000;
// A matched budget's factor on the matched run's time.
constexpr double kMaxBudgetScale = 1000.0;
// memory_limit_mb: 16 TiB, more than any node has.
constexpr int kMaxMemoryLimitMb = 1 << 24;
// The runs a sweep may expand to unless max_runs (or --max-runs) says otherwise. The plan holds
// about 1 KB per run in memory and expands at about 10 us per run, so 10^6 runs are a second of
// work and 1 GB; the largest shipped config has 16000. What a typo produces is usually far more.
constexpr uint64_t kDefaultMaxRuns = 1'000'000;

inline ParamRange<int> threads_range() { return in_range(1, kMaxThreads); }
inline ParamRange<int> jobs_range() { return in_range(1, kMaxJobs); }
inline ParamRange<double> time_limit_s_range() {
  return ParamRange<double>::open(0.0, true, kMaxTimeLimitS, false);
}
inline ParamRange<double> step_time_limit_ms_range() {
  return ParamRange<double>::open(0.0, true, kMaxStepTimeLimitMs, false);
}

}  // namespace mapfbench
