// Helpers of the sweep tests: a fresh temporary folder, config text parsed against the sweep
// test data, and running a whole sweep quietly.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "mapfbench/harness/sweep_config.hpp"
#include "mapfbench/harness/sweep_plan.hpp"
#include "mapfbench/harness/sweep_runner.hpp"
#include "mapfbench/harness/sweep_store.hpp"
#include "mapfbench/json.hpp"
#include "tests/test_support.hpp"

namespace mapfbench::testing {

inline std::string sweep_data() { return data_path("sweep"); }

// Folders made by fresh_dir, removed when the test process exits (forked children leave with
// _exit and never get here).
struct TempDirs {
  std::vector<std::string> dirs;
  ~TempDirs() {
    for (const auto& d : dirs) {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
  }
};
inline TempDirs& temp_dirs() {
  static TempDirs t;
  return t;
}

// A new empty folder under the system temp dir, named after the test.
inline std::string fresh_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path p =
      fs::temp_directory_path() / ("mapfbench-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  temp_dirs().dirs.push_back(p.string());
  return p.string();
}

// Parses `text` as if it were tests/data/sweep/cfg.yaml (messages say "cfg.yaml:LINE").
inline SweepConfig parse_cfg(const std::string& text) {
  return parse_sweep_config(text, "cfg.yaml", sweep_data());
}

// The tiny map with two scenarios, header of most test configs.
inline std::string tiny_header() {
  return "maps: [tiny-10-10.map]\n"
         "scenarios: {files: 'tiny-10-10-random-*.scen'}\n";
}

// Sets an environment variable for one scope and restores what was there (other tests in the
// same process, e.g. the ones reading MAPF_BENCH_DIR, must not see a change).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

inline SweepSummary run_quiet(const SweepConfig& cfg, const SweepPlan& plan, const std::string& out,
                              bool resume = false, int shard = 0, int shards = 1, int jobs = 1) {
  SweepOptions o;
  o.out_dir = out;
  o.resume = resume;
  o.progress = false;
  o.shard_index = shard;
  o.shard_count = shards;
  o.jobs = jobs;
  return run_sweep(cfg, plan, o);
}

inline std::vector<Json> results_of(const std::string& out) {
  return SweepStore::read(out + "/results.jsonl");
}

}  // namespace mapfbench::testing
