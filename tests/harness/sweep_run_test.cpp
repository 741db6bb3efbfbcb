// Running sweeps: every run recorded once, resume after a kill, matched budgets, failures that
// do not stop the sweep, process isolation surviving a crash.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "tests/harness/sweep_test_util.hpp"

namespace mapfbench::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::map<std::string, Json> by_id(const std::vector<Json>& records) {
  std::map<std::string, Json> out;
  for (const auto& r : records) {
    const std::string id = r["run_id"].get<std::string>();
    EXPECT_FALSE(out.count(id)) << "run " << id << " recorded twice";
    out[id] = r;
  }
  return out;
}

void expect_one_record_per_run(const SweepPlan& plan, const std::string& out) {
  const auto records = by_id(results_of(out));
  EXPECT_EQ(records.size(), plan.runs.size());
  for (const auto& r : plan.runs) EXPECT_TRUE(records.count(r.run_id)) << r.run_id;
}

const char* kPibt =
    "agents: [4, 8]\n"
    "seeds: [0, 1]\n"
    "time_limit_s: 10\n"
    "planners:\n"
    "  - planner: pibt\n"
    "  - planner: pibt\n"
    "    label: pibt-budget\n"
    "    params: {max_steps: 5000}\n"
    "    budget: {match: pibt, scale: 2.0}\n";

TEST(SweepRun, EveryRunRecordedWithTheDocumentedKeys) {
  const SweepConfig cfg = parse_cfg(tiny_header() + kPibt);
  const SweepPlan plan = expand_sweep(cfg, fresh_dir("sweep-run"));
  const std::string out = fresh_dir("sweep-run");
  const SweepSummary s = run_quiet(cfg, plan, out);
  EXPECT_EQ(s.planned, 16u);
  EXPECT_EQ(s.ran, 16u);
  expect_one_record_per_run(plan, out);
  // Every documented key, in the documented order (docs/result-schema.md), and no other.
  const std::vector<std::string> keys = {
      "run_id",      "planner",        "label",         "components",   "params",
      "map",         "map_name",       "scen",          "agents",       "seed",
      "horizon",     "threads",        "threads_used",  "time_limit_s", "step_time_limit_ms",
      "budget_ms",   "matched_run_id", "success",       "valid",        "status",
      "error",       "tnbe_ms",        "total_ms",      "warmup_ms",    "soc",
      "soc_lb",      "makespan",       "makespan_lb",   "steps",        "step_ms_p50",
      "step_ms_p99", "step_ms_max",    "step_overruns", "stats",        "solution_file",
      "git_rev",     "host",           "build_type"};
  for (const auto& r : results_of(out)) {
    std::vector<std::string> got;
    for (auto it = r.begin(); it != r.end(); ++it) got.push_back(it.key());
    EXPECT_EQ(got, keys);
    EXPECT_TRUE(r["stats"]["improvements"].is_array());
    EXPECT_TRUE(r["stats"]["page_faults"].is_number_integer());
    EXPECT_GE(r["stats"]["preemptions"].get<int64_t>(), 0);
  }
  EXPECT_TRUE(fs::exists(out + "/config.resolved.yaml"));
  EXPECT_TRUE(fs::exists(out + "/plan.jsonl"));
}

TEST(SweepRun, MatchedBudgetIsTheMatchedRunsTotalTime) {
  const SweepConfig cfg = parse_cfg(tiny_header() + kPibt);
  const std::string out = fresh_dir("sweep-budget");
  const SweepPlan plan = expand_sweep(cfg, out);
  run_quiet(cfg, plan, out);
  const auto records = by_id(results_of(out));
  size_t checked = 0;
  for (const auto& run : plan.runs) {
    if (!run.matched) continue;
    const Json& r = records.at(run.run_id);
    const Json& m = records.at(plan.runs[*run.matched].run_id);
    EXPECT_EQ(r["matched_run_id"], m["run_id"]);
    EXPECT_EQ(m["label"], "pibt");
    EXPECT_EQ(r["label"], "pibt-budget");
    // scale 2.0: twice the matched run's total planning time, in seconds.
    // The matched time bounds refinement; the first solution keeps the sweep's hard limit.
    EXPECT_DOUBLE_EQ(r["budget_ms"].get<double>(), m["total_ms"].get<double>() * 2.0);
    EXPECT_DOUBLE_EQ(r["time_limit_s"].get<double>(), 10.0);
    EXPECT_EQ(m["matched_run_id"], nullptr);
    ++checked;
  }
  EXPECT_EQ(checked, 8u);
}

TEST(SweepRun, ResumeAfterAKillGivesOneRecordPerRun) {
  const SweepConfig cfg = parse_cfg(tiny_header() + kPibt);
  const std::string out = fresh_dir("sweep-resume");
  const SweepPlan plan = expand_sweep(cfg, out);
  run_quiet(cfg, plan, out);
  // A kill mid-write: keep 5 whole lines and half of the sixth.
  const std::string path = out + "/results.jsonl";
  std::ifstream in(path);
  std::string text, line;
  for (int i = 0; i < 6 && std::getline(in, line); ++i)
    text += i < 5 ? line + "\n" : line.substr(0, line.size() / 2);
  in.close();
  std::ofstream(path, std::ios::trunc) << text;

  EXPECT_THROW(run_quiet(cfg, plan, out, /*resume=*/false), Error) << "must not append blindly";
  const SweepSummary s = run_quiet(cfg, plan, out, /*resume=*/true);
  EXPECT_EQ(s.skipped, 5u);
  EXPECT_EQ(s.ran, 11u);
  expect_one_record_per_run(plan, out);
  // Resuming a complete sweep runs nothing.
  EXPECT_EQ(run_quiet(cfg, plan, out, true).ran, 0u);
  expect_one_record_per_run(plan, out);
}

TEST(SweepRun, ResumeRunsAMatchedRunWhoseMatchIsAlreadyRecorded) {
  const SweepConfig cfg = parse_cfg(tiny_header() + kPibt);
  const std::string out = fresh_dir("sweep-resume-m");
  const SweepPlan plan = expand_sweep(cfg, out);
  run_quiet(cfg, plan, out);
  // Drop every matched run's record: the resume must take the budgets from the file.
  std::string text;
  std::set<std::string> dropped;
  for (const auto& r : results_of(out)) {
    if (r["matched_run_id"].is_null())
      text += r.dump() + "\n";
    else
      dropped.insert(r["run_id"].get<std::string>());
  }
  std::ofstream(out + "/results.jsonl", std::ios::trunc) << text;
  EXPECT_EQ(run_quiet(cfg, plan, out, true).ran, dropped.size());
  const auto records = by_id(results_of(out));
  for (const auto& id : dropped) {
    const Json& r = records.at(id);
    const Json& m = records.at(r["matched_run_id"].get<std::string>());
    // The matched time bounds refinement; the first solution keeps the sweep's hard limit.
    EXPECT_DOUBLE_EQ(r["budget_ms"].get<double>(), m["total_ms"].get<double>() * 2.0);
    EXPECT_DOUBLE_EQ(r["time_limit_s"].get<double>(), 10.0);
  }
}

TEST(SweepRun, ShardsRunDisjointPartsOfOneSweep) {
  const SweepConfig cfg = parse_cfg(tiny_header() + kPibt);
  const SweepPlan plan = expand_sweep(cfg, fresh_dir("sweep-shards"));
  std::map<std::string, int> seen;
  for (int i = 0; i < 3; ++i) {
    const std::string out = fresh_dir("sweep-shard" + std::to_string(i));
    run_quiet(cfg, plan, out, false, i, 3);
    for (const auto& r : results_of(out)) {
      ++seen[r["run_id"].get<std::string>()];
      // A matched run's partner is in the same shard, so its budget is known.
      EXPECT_TRUE(r["success"].get<bool>() || r["status"] == "timeout") << r.dump();
    }
  }
  EXPECT_EQ(seen.size(), plan.runs.size());
  for (const auto& [id, n] : seen) EXPECT_EQ(n, 1) << id;
}

TEST(SweepRun, ParallelJobsRecordEveryRunOnce) {
  const SweepConfig cfg = parse_cfg(tiny_header() + kPibt);
  const std::string out = fresh_dir("sweep-jobs");
  const SweepPlan plan = expand_sweep(cfg, out);
  run_quiet(cfg, plan, out, false, 0, 1, /*jobs=*/2);
  expect_one_record_per_run(plan, out);
}

TEST(SweepRun, OnRecordSeesEveryStoredRecordAndCanStopTheSweep) {
  const SweepConfig cfg = parse_cfg(tiny_header() + kPibt);
  const std::string out = fresh_dir("sweep-on-record");
  const SweepPlan plan = expand_sweep(cfg, out);
  SweepOptions o;
  o.out_dir = out;
  o.progress = false;
  std::vector<std::pair<std::string, size_t>> seen;
  o.on_record = [&](const Json& r, size_t done, size_t total) {
    EXPECT_EQ(total, plan.runs.size());
    seen.emplace_back(r["run_id"].get<std::string>(), done);
    if (done == 3) throw Error("stop here");
  };
  EXPECT_THROW(run_sweep(cfg, plan, o), Error);
  // Called after the record was stored: the three records are in the file, in call order.
  const auto records = results_of(out);
  ASSERT_EQ(records.size(), 3u);
  ASSERT_EQ(seen.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(seen[i].first, records[i]["run_id"].get<std::string>());
    EXPECT_EQ(seen[i].second, i + 1);
  }
  // A resumed sweep counts only the runs still to do.
  o.resume = true;
  size_t last_total = 0, calls = 0;
  o.on_record = [&](const Json&, size_t, size_t total) {
    last_total = total;
    ++calls;
  };
  run_sweep(cfg, plan, o);
  EXPECT_EQ(calls, plan.runs.size() - 3);
  EXPECT_EQ(last_total, plan.runs.size() - 3);
  expect_one_record_per_run(plan, out);
}

TEST(SweepRun, APlannerThatThrowsIsRecordedAndTheSweepGoesOn) {
  const SweepConfig cfg = parse_cfg(tiny_header() +
                                    "agents: [4]\nplanners:\n  - planner: test_throw\n"
                                    "  - planner: test_invalid\n  - planner: pibt\n");
  const std::string out = fresh_dir("sweep-throw");
  const SweepPlan plan = expand_sweep(cfg, out);
  const SweepSummary s = run_quiet(cfg, plan, out);
  EXPECT_EQ(s.ran, 6u);
  EXPECT_EQ(s.failed, 4u);
  expect_one_record_per_run(plan, out);
  for (const auto& r : results_of(out)) {
    if (r["planner"] == "test_throw") {
      EXPECT_FALSE(r["success"].get<bool>());
      EXPECT_EQ(r["status"], "error");
      EXPECT_EQ(r["error"], "planner threw: test_throw: deliberate failure");
    } else if (r["planner"] == "test_invalid") {
      EXPECT_FALSE(r["valid"].get<bool>());
      EXPECT_THAT(r["error"].get<std::string>(), HasSubstr("invalid solution"));
    } else {
      EXPECT_TRUE(r["success"].get<bool>());
      EXPECT_TRUE(r["valid"].get<bool>());
    }
  }
}

TEST(SweepRun, BadInputOfOneRunIsRecordedAndTheSweepGoesOn) {
  // The scenario file disappears after expansion: that run's instance cannot load.
  const std::string data = fresh_dir("sweep-badinput-data");
  fs::copy(sweep_data() + "/tiny-10-10.map", data + "/tiny-10-10.map");
  fs::copy(sweep_data() + "/tiny-10-10-random-1.scen", data + "/tiny-10-10-random-1.scen");
  fs::copy(sweep_data() + "/tiny-10-10-random-2.scen", data + "/tiny-10-10-random-2.scen");
  const SweepConfig cfg = parse_sweep_config(
      "maps: [tiny-10-10.map]\nscenarios: {files: 'tiny-10-10-random-*.scen'}\nagents: [4]\n"
      "planners: [{planner: pibt}]\n",
      "cfg.yaml", data);
  const std::string out = fresh_dir("sweep-badinput");
  const SweepPlan plan = expand_sweep(cfg, out);
  fs::remove(data + "/tiny-10-10-random-1.scen");
  const SweepSummary s = run_quiet(cfg, plan, out);
  EXPECT_EQ(s.ran, 2u);
  EXPECT_EQ(s.failed, 1u);
  const auto records = results_of(out);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["status"], "error");
  EXPECT_EQ(records[0]["params"]["max_steps"], 100000) << "resolved params even without a run";
  EXPECT_TRUE(records[1]["success"].get<bool>());
}

TEST(SweepRun, ProcessIsolationSurvivesACrash) {
  const SweepConfig cfg = parse_cfg(tiny_header() +
                                    "agents: [4]\nisolation: process\nplanners:\n"
                                    "  - planner: test_abort\n  - planner: pibt\n");
  const std::string out = fresh_dir("sweep-abort");
  const SweepPlan plan = expand_sweep(cfg, out);
  const SweepSummary s = run_quiet(cfg, plan, out);
  EXPECT_EQ(s.ran, 4u);
  EXPECT_EQ(s.failed, 2u);
  expect_one_record_per_run(plan, out);
  for (const auto& r : results_of(out)) {
    if (r["planner"] == "test_abort") {
      EXPECT_EQ(r["status"], "error");
      EXPECT_EQ(r["error"], "run crashed: killed by signal 6 (SIGABRT)");
    } else {
      EXPECT_TRUE(r["success"].get<bool>()) << r.dump();
    }
  }
}

TEST(SweepRun, OverrunBeyondGraceIsATimeout) {
  Json r = {{"success", true},  {"valid", true},      {"status", "solved"},
            {"error", nullptr}, {"total_ms", 2000.0}, {"stats", Json::object()}};
  Json ok = r;
  apply_overrun_check(ok, 1.95);  // 50 ms late: within the 100 ms grace
  EXPECT_TRUE(ok["success"].get<bool>());
  apply_overrun_check(r, 1.0);
  EXPECT_FALSE(r["success"].get<bool>());
  EXPECT_TRUE(r["valid"].get<bool>()) << "the solution itself is still valid";
  EXPECT_EQ(r["status"], "timeout");
  EXPECT_EQ(r["error"], "exceeded its time limit: returned after 2000.0 ms, limit 1000.0 ms");
  EXPECT_DOUBLE_EQ(r["stats"]["overrun_ms"].get<double>(), 1000.0);
}

TEST(SweepRun, GeneratedMapsAreWrittenDeterministically) {
  const std::string text =
      "maps:\n  - {generate: random, width: 12, height: 12, obstacle_ratio: 0.1, seed: 3}\n"
      "  - {generate: warehouse, shelf_cols: 2, shelf_rows: 2, shelf_length: 3, shelf_width: 1,"
      " corridor: 1, border: 2, name: wh}\n"
      "scenarios: {generate: random, count: 2, seed: 4}\nagents: [3]\n"
      "planners: [{planner: pibt}]\n";
  const SweepConfig cfg = parse_cfg(text);
  const std::string a = fresh_dir("sweep-gen-a"), b = fresh_dir("sweep-gen-b");
  run_quiet(cfg, expand_sweep(cfg, a), a);
  run_quiet(cfg, expand_sweep(cfg, b), b);
  for (const char* f : {"maps/random-12-12-10.map", "maps/wh.map", "scens/wh-gen-4.scen",
                        "scens/random-12-12-10-gen-5.scen"}) {
    std::ifstream fa(a + "/" + f), fb(b + "/" + f);
    ASSERT_TRUE(fa && fb) << f;
    std::stringstream sa, sb;
    sa << fa.rdbuf();
    sb << fb.rdbuf();
    EXPECT_EQ(sa.str(), sb.str()) << f;
  }
  for (const auto& r : results_of(a)) EXPECT_TRUE(r["success"].get<bool>()) << r.dump();
}

}  // namespace
}  // namespace mapfbench::testing
