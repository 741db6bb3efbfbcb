// The defaults of `lacam` and `lacam_star`, pinned: `lacam` is LaCAM2 as Kei18/lacam2 runs by
// default, `lacam_star` LaCAM3 as Kei18/lacam3's main.cpp and published configurations run it
// (restart 0.001, 4 refiners); docs/baselines.md says where ours differ and why.
#include <gtest/gtest.h>

#include <map>

#include "mapfbench/harness/component_catalog.hpp"
#include "mapfbench/harness/run.hpp"

namespace mapfbench {
namespace {

Json resolved_defaults(const std::string& planner) {
  RunSpec spec;
  spec.planner = planner;
  return resolve_planner(spec).params;
}

TEST(LacamDefaults, LacamIsVanillaLacam2) {
  EXPECT_EQ(resolved_defaults("lacam").dump(),
            R"({"anytime":false,"swap":true,"scatter":false,"scatter_margin":10,"pibt_runs":1,)"
            R"("restart_prob":0.001,"random_insert_prob":0.0,"refine":false,"refiners":4,)"
            R"("refine_max_subset":30,"search_iters_per_refine":100,"priority_divisor":0})");
}

TEST(LacamDefaults, LacamStarIsLacam3AsPublished) {
  EXPECT_EQ(resolved_defaults("lacam_star").dump(),
            R"({"anytime":true,"swap":true,"scatter":true,"scatter_margin":10,"pibt_runs":10,)"
            R"("restart_prob":0.001,"random_insert_prob":0.01,"refine":true,"refiners":4,)"
            R"("refine_max_subset":30,"search_iters_per_refine":100,"priority_divisor":10000})");
}

// `mapfbench list` shows each name's own defaults.
TEST(LacamDefaults, ListedDefaultsAreTheNamesOwn) {
  std::map<std::string, std::string> pibt_runs;
  for (const auto& role : component_catalog())
    if (role["role"] == "planner")
      for (const auto& c : role["components"])
        for (const auto& p : c["params"])
          if (p["key"] == "pibt_runs")
            pibt_runs[c["name"].get<std::string>()] =
                p["default"].get<std::string>() + " " + p["range"].get<std::string>();
  EXPECT_EQ(pibt_runs["lacam"], "1 >= 1");
  EXPECT_EQ(pibt_runs["lacam_star"], "10 >= 1");
}

}  // namespace
}  // namespace mapfbench
