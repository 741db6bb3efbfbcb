// The shipped configs (configs/): all parse, and where their planners are registered they
// expand to the documented run counts (docs/sweeps.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "mapfbench/harness/run.hpp"
#include "mapfbench/planner.hpp"
#include "tests/harness/sweep_test_util.hpp"

namespace mapfbench::testing {
namespace {

namespace fs = std::filesystem;

const std::map<std::string, size_t> kRuns = {
    {"demo.yaml", 240},
    {"nightly.yaml", 96},
    {"paper/paper-warehouse.yaml", 16000},
    {"paper/paper-random.yaml", 8000},
    {"paper/paper-warehouse-quick.yaml", 96},
    {"paper/paper-random-quick.yaml", 72},
    {"paper/paper-warehouse-plus.yaml", 16000},
    {"paper/paper-random-plus.yaml", 8000},
    {"paper/paper-warehouse-quick-plus.yaml", 96},
    {"paper/paper-random-quick-plus.yaml", 72},
    {"ablations/ablation-grouper.yaml", 360},
    {"ablations/ablation-resolver.yaml", 420},
    {"ablations/ablation-congestion.yaml", 240},
    {"ablations/ablation-refiner.yaml", 240},
    {"quality/quality-warehouse.yaml", 60},
    {"quality/quality-random-32.yaml", 40},
    {"quality/quality-random-64.yaml", 40},
    {"quality/quality-den312d.yaml", 20},
    {"quality/quality-room-32-32-4.yaml", 20},
    {"quality/quality-maze-128-128-10.yaml", 20},
    {"quality/quality-ht_chantry.yaml", 20},
    {"quality/quality-ablation-warehouse.yaml", 33},  // 11 variants since the guide rows
    {"quality/quality-ablation-random-64.yaml", 33},
    {"quality/quality-guide.yaml", 110},
    {"quality/quality-step-limit.yaml", 30},
    {"suite/movingai-all.yaml", 3600},
    // LORR_DIR is the tests' own tiny problem folder here (one problem).
    {"lifelong/lorr.yaml", 4},
    {"lifelong/warehouse.yaml", 12},
    {"lifelong/quick.yaml", 18},
    {"lifelong/warehouse-seeds.yaml", 40},
    {"lifelong/warehouse-seeds-1000.yaml", 20},
    {"bench/cold-start.yaml", 60},
    {"bench/cold-start-process.yaml", 60},
    {"scale/scale-maps.yaml", 300},
    {"scale/scale-density.yaml", 24},
    {"scale/scale-paper.yaml", 10},
};

bool registered(const std::string& name) { return Registry<Planner>::instance().contains(name); }

TEST(SweepConfigs, ShippedConfigsParseAndExpandToTheirCounts) {
  const std::string bench = bench_dir();
  if (bench.empty()) GTEST_SKIP() << "no MAPF_BENCH_DIR (the paper configs need the benchmark)";
  ScopedEnv env("MAPF_BENCH_DIR", bench);
  ScopedEnv lorr("LORR_DIR", data_path("lifelong"));
  const fs::path configs = fs::path(MAPFBENCH_SOURCE_DIR) / "configs";
  size_t seen = 0;
  for (const auto& e : fs::recursive_directory_iterator(configs)) {
    if (e.path().extension() != ".yaml" || e.path().stem().string().ends_with("-common")) continue;
    const std::string rel = e.path().lexically_relative(configs).string();
    SCOPED_TRACE(rel);
    ASSERT_TRUE(kRuns.count(rel)) << "a new config: add its run count here and to docs/sweeps.md";
    SweepConfig cfg;
    ASSERT_NO_THROW(cfg = load_sweep_config(e.path().string()));
    ++seen;
    bool all = true;
    for (const auto& p : cfg.planners) all = all && registered(p.planner);
    if (!all) continue;  // fhhf / lacam_star not merged into this build yet
    EXPECT_EQ(expand_sweep(cfg, fresh_dir("sweep-configs")).runs.size(), kRuns.at(rel));
  }
  EXPECT_EQ(seen, kRuns.size());
}

}  // namespace
}  // namespace mapfbench::testing
