// Hostile sweep configurations: every number range-checked, every axis and the whole product
// counted before anything is built, YAML aliases and includes bounded, duplicate keys refused,
// and budget.match by an expanded label. Each case is a located error (file:line) or works.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "mapfbench/error.hpp"
#include "tests/harness/sweep_test_util.hpp"

namespace mapfbench::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string error_of(const std::string& text, const SweepLoadOptions& options = {}) {
  try {
    const SweepConfig cfg = parse_sweep_config(text, "cfg.yaml", sweep_data(), options);
    expand_sweep(cfg, fresh_dir("sweep-bounds"));
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kPibt = "planners: [{planner: pibt}]\n";

TEST(SweepBounds, NumbersAreRangeCheckedNeverWrappedOrTruncated) {
  const std::string h = tiny_header() + "agents: [2]\n";
  EXPECT_EQ(error_of(h + "time_limit_s: .inf\n" + kPibt),
            "cfg.yaml:4: 'time_limit_s' expects a finite float in (0, 1000000], got .inf");
  EXPECT_EQ(error_of(h + "time_limit_s: .nan\n" + kPibt),
            "cfg.yaml:4: 'time_limit_s' expects a finite float in (0, 1000000], got .nan");
  EXPECT_EQ(error_of(h + "time_limit_s: 1e300\n" + kPibt),
            "cfg.yaml:4: 'time_limit_s' expects a float in (0, 1000000], got 1e300");
  EXPECT_EQ(error_of(h + "step_time_limit_ms: 1e300\n" + kPibt),
            "cfg.yaml:4: 'step_time_limit_ms' expects a float in (0, 1000000000], got 1e300");
  // 4294967296 used to become 0, which means no limit at all.
  EXPECT_EQ(error_of(h + "isolation: process\nmemory_limit_mb: 4294967296\n" + kPibt),
            "cfg.yaml:5: 'memory_limit_mb' expects an int in [0, 16777216], got 4294967296");
  EXPECT_EQ(error_of(h + "threads: 100000\n" + kPibt),
            "cfg.yaml:4: 'threads' expects an int in [1, 1024], got 100000");
  EXPECT_EQ(error_of(tiny_header() + "agents: [4294967298]\n" + kPibt),
            "cfg.yaml:3: 'agents[0]' expects an int in [1, 2147483647], got 4294967298");
  EXPECT_EQ(error_of(h + "seeds: [-1]\n" + kPibt),
            "cfg.yaml:4: 'seeds[0]' expects an int >= 0, got -1");
  EXPECT_EQ(error_of(h + "planners:\n  - planner: pibt\n  - planner: pibt\n    label: m\n"
                         "    budget: {match: pibt, scale: 1e300}\n"),
            "cfg.yaml:8: 'planners[1].budget.scale' expects a float in (0, 1000], got 1e300");
}

TEST(SweepBounds, AnAgentRangeNearIntMaxDoesNotOverflow) {
  // from + step used to overflow int past INT_MAX and loop forever; the range has one value.
  EXPECT_EQ(
      error_of(tiny_header() + "agents: {from: 2147483600, to: 2147483647, step: 100}\n" + kPibt),
      "cfg.yaml:2: map 'tiny-10-10': scenario '" + sweep_data() +
          "/tiny-10-10-random-1.scen' has 10 agents, but 'agents' asks for 2147483600");
  const SweepConfig cfg = parse_cfg(tiny_header() + "agents: {from: 1, to: 10, step: 4}\n" + kPibt);
  EXPECT_EQ(cfg.maps[0].agents, (std::vector<int>{1, 5, 9}));
}

TEST(SweepBounds, AnAxisLargerThanMaxRunsIsRefusedBeforeItIsStored) {
  EXPECT_EQ(error_of(tiny_header() + "agents: {from: 1, to: 2000000000}\n" + kPibt),
            "cfg.yaml:3: 'agents' range from 1 to 2000000000 step 1 has 2000000000 values, so the "
            "sweep would have more than max_runs (1000000) runs; raise max_runs (the key, or "
            "--max-runs) if you mean it");
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nseeds: {from: 0, count: 4000000000}\n" + kPibt),
            "cfg.yaml:4: 'seeds.count' has 4000000000 values, so the sweep would have more than "
            "max_runs (1000000) runs; raise max_runs (the key, or --max-runs) if you mean it");
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nrepeats: 2000000000\n" + kPibt),
            "cfg.yaml:4: 'repeats' has 2000000000 values, so the sweep would have more than "
            "max_runs (1000000) runs; raise max_runs (the key, or --max-runs) if you mean it");
  EXPECT_EQ(error_of("maps: [tiny-10-10.map]\nscenarios: {generate: random, count: 2000000000}\n"
                     "agents: [2]\n" +
                     kPibt),
            "cfg.yaml:2: 'scenarios.count' has 2000000000 values, so the sweep would have more "
            "than max_runs (1000000) runs; raise max_runs (the key, or --max-runs) if you mean "
            "it");
}

TEST(SweepBounds, SeedRangesStopAtTheLargestSeed) {
  // 9223372036854775807 + 1 used to overflow a signed 64-bit int.
  const SweepConfig cfg = parse_cfg(
      tiny_header() + "agents: [2]\nseeds: {from: 9223372036854775807, count: 2}\n" + kPibt);
  EXPECT_EQ(cfg.seeds, (std::vector<uint64_t>{9223372036854775807ULL, 9223372036854775808ULL}));
  EXPECT_EQ(error_of(tiny_header() +
                     "agents: [2]\nseeds: {from: 18446744073709551615, count: 2}\n" + kPibt),
            "cfg.yaml:4: 'seeds' from 18446744073709551615 with count 2 goes past the largest "
            "seed 18446744073709551615");
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nseeds: [3, 4, 3]\n" + kPibt),
            "cfg.yaml:4: 'seeds' lists 3 twice");
}

TEST(SweepBounds, TheProductIsCountedBeforeItIsExpandedAndNamesItsFactors) {
  const std::string text = tiny_header() +
                           "agents: [1, 2, 3, 4, 5]\nseeds: {from: 0, count: 100000}\n"
                           "planners:\n  - planner: pibt\n"
                           "    params: {max_steps: [10, 20, 30]}\n";
  EXPECT_EQ(error_of(text),
            "cfg.yaml: the sweep expands to 3000000 runs = 1 map x 5 agent counts x 2 scenarios x "
            "100000 seeds x 3 planner variants, more than max_runs (1000000); raise max_runs (the "
            "key, or --max-runs) if you mean it");
  // The key and the command line raise or lower the limit; the command line wins.
  EXPECT_THAT(error_of("max_runs: 5\n" + tiny_header() + "agents: [2]\nseeds: [0, 1, 2]\n" + kPibt),
              HasSubstr("the sweep expands to 6 runs = 1 map x 1 agent count x 2 scenarios x 3 "
                        "seeds x 1 planner variant, more than max_runs (5)"));
  SweepLoadOptions o;
  o.max_runs = 6;
  EXPECT_EQ(
      error_of("max_runs: 5\n" + tiny_header() + "agents: [2]\nseeds: [0, 1, 2]\n" + kPibt, o),
      "(no error)");
  // Matched budgets count once per run they are matched to.
  EXPECT_THAT(error_of("max_runs: 5\n" + tiny_header() +
                       "agents: [2]\nplanners:\n  - planner: pibt\n"
                       "    params: {max_steps: [10, 20]}\n  - planner: pibt\n    label: m\n"
                       "    budget: {match: pibt}\n"),
              HasSubstr("the sweep expands to 8 runs = 1 map x 1 agent count x 2 scenarios x 1 "
                        "seed x 4 runs per instance (2 planner variants + 2 budget-matched)"));
}

TEST(SweepBounds, SweptParametersAreCountedBeforeTheirCombinationsAreBuilt) {
  std::string values = "1";
  for (int i = 2; i <= 200; ++i) values += fmt::format(", {}", i);
  const std::string text = tiny_header() + "agents: [2]\nplanners:\n  - planner: pibt\n" +
                           "    params: {max_steps: [" + values + "], swap: [true, false]}\n";
  EXPECT_EQ(error_of("max_runs: 300\n" + text),
            "cfg.yaml:6: planners[0] ('pibt') sweeps 200 values of max_steps x 2 values of swap = "
            "400 combinations, more than max_runs (300); raise max_runs (the key, or --max-runs) "
            "if you mean it");
}

TEST(SweepBounds, DuplicateKeysAreErrorsNamingBothLines) {
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nagents: [3]\n" + kPibt),
            "cfg.yaml:4: duplicate key 'agents' (first at line 3); give each key once");
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nplanners:\n  - planner: pibt\n"
                                     "    params:\n      max_steps: 5\n      max_steps: 6\n"),
            "cfg.yaml:8: duplicate key 'max_steps' (first at line 7); give each key once");
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nplanners: [{planner: pibt, planner: lacam}]\n"),
            "cfg.yaml:4: duplicate key 'planner' (first at line 4); give each key once");
}

TEST(SweepBounds, NestedAliasesAreBoundedBeforeAnythingWalksThem) {
  // The "billion laughs" shape: 10 levels of 10 aliases each is 10^10 nodes once expanded.
  std::string text = "name: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 10; ++i) {
    text += fmt::format("n{}: &a{} [*a{}", i, i, i - 1);
    for (int k = 1; k < 10; ++k) text += fmt::format(", *a{}", i - 1);
    text += "]\n";
  }
  EXPECT_THAT(error_of(text), StartsWith("cfg.yaml:1: the file expands to more than 1000000 YAML "
                                         "nodes (counting each use of an alias)"));
  // Ordinary aliases still work.
  const SweepConfig cfg = parse_cfg(tiny_header() + "agents: &n [2, 3]\nhorizons: *n\n" + kPibt);
  EXPECT_EQ(cfg.horizons, (std::vector<int>{2, 3}));
  EXPECT_THAT(error_of(tiny_header() + "agents: [2]\nname: " + std::string(100, '[') +
                       std::string(100, ']') + "\n"),
              StartsWith("cfg.yaml:4: YAML nested deeper than 64 levels"));
}

TEST(SweepBounds, IncludesOfIncludesAreBounded) {
  // Each file includes the next one 16 times: 16^3 reads of d.yaml without a bound.
  const std::string dir = fresh_dir("sweep-include-bomb");
  for (const char* f : {"a", "b", "c"}) {
    std::string inc = fmt::format("include: [{}.yaml", char(f[0] + 1));
    for (int k = 1; k < 16; ++k) inc += fmt::format(", {}.yaml", char(f[0] + 1));
    std::ofstream(fmt::format("{}/{}.yaml", dir, f)) << inc << "]\n";
  }
  std::ofstream(dir + "/d.yaml") << "name: d\n";
  try {
    load_sweep_config(dir + "/a.yaml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(": more than 256 files read through 'include'"));
  }
}

TEST(SweepBounds, GeneratedMapsMustFitAGrid) {
  EXPECT_EQ(
      error_of("maps: [{generate: random, width: 100000, height: 100000}]\n"
               "scenarios: {generate: random}\nagents: [2]\n" +
               kPibt),
      "cfg.yaml:1: a random map of 100000 x 100000 cells is too large: at most 100000000 cells");
  EXPECT_EQ(error_of("maps: [{generate: warehouse, shelf_cols: 2147483647, "
                     "shelf_length: 2147483647}]\nscenarios: {generate: random}\nagents: [2]\n" +
                     kPibt),
            "cfg.yaml:1: a warehouse map of 4611686016279904307 x 63 cells is too large: at most "
            "100000000 cells");
}

TEST(SweepBounds, BudgetMatchMayNameAnExpandedLabel) {
  const std::string text = tiny_header() +
                           "agents: [2]\nplanners:\n  - planner: pibt\n"
                           "    label: 'pibt-{max_steps}'\n    params: {max_steps: [100, 200]}\n"
                           "  - planner: pibt\n    label: matched\n    params: {swap: true}\n"
                           "    budget: {match: pibt-200}\n";
  const SweepConfig cfg = parse_cfg(text);
  const SweepPlan plan = expand_sweep(cfg, fresh_dir("sweep-expanded-match"));
  ASSERT_EQ(plan.runs.size(), 6u);  // 2 scenarios x (pibt-100, pibt-200, matched)
  size_t matched = 0;
  for (const auto& r : plan.runs) {
    if (!r.matched) continue;
    ++matched;
    EXPECT_EQ(r.spec.label, "matched");
    EXPECT_EQ(plan.runs[*r.matched].spec.label, "pibt-200");
    EXPECT_EQ(plan.runs[*r.matched].unit, r.unit);
  }
  EXPECT_EQ(matched, 2u);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_EQ(error_of(replaced("match: pibt-200", "match: pibt-300")),
            "cfg.yaml:11: 'planners[1].budget.match': no planner entry or variant labelled "
            "'pibt-300'; labels: pibt-{max_steps}, matched, pibt-100, pibt-200");
  EXPECT_EQ(error_of(replaced("match: pibt-200", "match: matched")),
            "cfg.yaml:11: 'planners[1]' matches its own budget");
}

TEST(SweepBounds, AnyLineEndingAndAByteOrderMark) {
  const std::string text = tiny_header() + "agents: [2, 3]\nplanners: [{planner: pibt}]\n";
  for (const std::string eol : {"\r\n", "\r"})
    for (const std::string bom : {"", "\xEF\xBB\xBF"}) {
      std::string t = bom + text;
      for (size_t p = t.find('\n'); p != std::string::npos; p = t.find('\n', p + eol.size()))
        t.replace(p, 1, eol);
      EXPECT_EQ(parse_cfg(t).maps[0].agents, (std::vector<int>{2, 3}));
    }
  // Line numbers count a lone \r as a line break too.
  EXPECT_EQ(error_of("maps: [tiny-10-10.map]\rscenarios: {files: x}\ragents: [2]\ragents: [3]\r"),
            "cfg.yaml:4: duplicate key 'agents' (first at line 3); give each key once");
}

TEST(SweepBounds, KillGraceIsASetting) {
  EXPECT_DOUBLE_EQ(parse_cfg(tiny_header() + "agents: [2]\n" + kPibt).kill_grace_s, 30.0);
  EXPECT_DOUBLE_EQ(
      parse_cfg(tiny_header() + "agents: [2]\nkill_grace_s: 0.5\n" + kPibt).kill_grace_s, 0.5);
  EXPECT_EQ(error_of(tiny_header() + "agents: [2]\nkill_grace_s: -1\n" + kPibt),
            "cfg.yaml:4: 'kill_grace_s' expects a float in [0, 1000000], got -1");
}

}  // namespace
}  // namespace mapfbench::testing
