// Sweep execution: resume, shard, workers, matched budgets, the overrun check, progress.
#include "mapfbench/harness/sweep_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/sweep_assets.hpp"
#include "mapfbench/harness/sweep_isolation.hpp"
#include "mapfbench/harness/sweep_progress.hpp"
#include "mapfbench/harness/sweep_snapshot.hpp"
#include "mapfbench/harness/sweep_solutions.hpp"
#include "mapfbench/harness/sweep_store.hpp"

namespace mapfbench {

double matched_time_limit_s(const SweepRun& run, const Json& matched) {
  if (!matched.contains("total_ms") || !matched["total_ms"].is_number())
    throw Error(fmt::format("matched run {} has no total_ms ({}), so there is no budget to match",
                            matched.value("run_id", std::string("?")),
                            matched.contains("error") && matched["error"].is_string()
                                ? matched["error"].get<std::string>()
                                : std::string("it did not run")));
  return matched["total_ms"].get<double>() / 1000.0 * run.budget_scale;
}

void apply_overrun_check(Json& record, double time_limit_s) {
  if (!record["total_ms"].is_number()) return;
  const double limit_ms = time_limit_s * 1000.0;
  // Planners poll their deadline, so they return a little late; beyond this grace the result
  // no longer honours its budget.
  const double grace_ms = std::max(100.0, 0.05 * limit_ms);
  const double total = record["total_ms"].get<double>();
  if (total <= limit_ms + grace_ms) return;
  record["stats"]["overrun_ms"] = total - limit_ms;
  if (record["success"].get<bool>()) {
    record["success"] = false;
    record["status"] = "timeout";
    record["error"] = fmt::format(
        "exceeded its time limit: returned after {:.1f} ms, limit "
        "{:.1f} ms",
        total, limit_ms);
  }
}

namespace {

bool ok(const Json& r) { return r.value("success", false) && r.value("valid", false); }

void write_snapshot(const SweepConfig& cfg, const SweepPlan& plan, const SweepOptions& o,
                    size_t shard_units) {
  Json inv = Json::object();
  inv["command"] = o.command_line;
  inv["jobs"] = o.jobs;
  inv["shard"] = fmt::format("{}/{}", o.shard_index, o.shard_count);
  inv["shard_units"] = shard_units;
  write_sweep_snapshot(o.out_dir, cfg, plan, inv);
}

// The runs of the shard, and how many of them the store already holds.
SweepSummary count_shard_runs(const SweepPlan& plan, const std::vector<size_t>& units,
                              const SweepStore& store) {
  SweepSummary sum;
  for (size_t u : units)
    for (size_t i : plan.units[u]) {
      ++sum.planned;
      if (store.contains(plan.runs[i].run_id)) ++sum.skipped;
    }
  // Records from another expansion are left in place (they never count as this sweep's runs).
  if (store.size() > sum.skipped)
    std::fprintf(stderr,
                 "sweep: warning: %s holds %zu records that are not runs of this shard (was the "
                 "config changed?)\n",
                 store.path().c_str(), store.size() - sum.skipped);
  return sum;
}

// The runs still to do, in plan order, with what the ETA's cost model knows of each, and each
// plan run's position among them.
struct Todo {
  std::vector<RunCostKey> keys;
  std::vector<size_t> position;  // per plan run; kNone when recorded already or not in the shard
  static constexpr size_t kNone = size_t(-1);
};

Todo runs_to_do(const SweepPlan& plan, const std::vector<size_t>& units, const SweepStore& store) {
  Todo t;
  t.position.assign(plan.runs.size(), Todo::kNone);
  for (size_t u : units)
    for (size_t i : plan.units[u]) {
      const SweepRun& r = plan.runs[i];
      if (store.contains(r.run_id)) continue;
      t.position[i] = t.keys.size();
      t.keys.push_back(RunCostKey{r.map_name, r.spec.label, r.spec.agents, r.spec.time_limit_s});
    }
  return t;
}

// What the workers of one sweep share: they take units from `next` until none is left or one
// of them hit a fatal error.
struct SweepWork {
  SweepWork(const SweepConfig& c, const SweepPlan& p, const std::vector<size_t>& u, SweepStore& s,
            SweepProgress& pr, const Todo& t, std::string out)
      : cfg(c), plan(p), units(u), store(s), progress(pr), todo(t), out_dir(std::move(out)) {}

  const SweepConfig& cfg;
  const SweepPlan& plan;
  const std::vector<size_t>& units;  // the shard's, in plan order
  SweepStore& store;
  SweepProgress& progress;
  const Todo& todo;
  std::string out_dir;
  std::function<void(const Json&, size_t, size_t)> on_record;
  size_t to_run = 0;
  std::atomic<size_t> next{0}, ran{0}, failed{0};
  std::mutex fatal_mutex;
  std::exception_ptr fatal;
};

// What one worker carries from run to run: the last instance it loaded, and the instances and
// planner configurations it has warmed up on.
struct WorkerState {
  std::shared_ptr<const Instance> cache;
  std::set<std::string> warmed;
};

// Whether the run starts with an untimed warm-up. A forked child is a fresh process, so always;
// in this process, once per instance and planner configuration (planner, resolved parameters,
// threads): its repeats (seeds, or copies under other labels) then find the process as the
// warm-up left it, and so does the first timed run.
bool needs_warm_up(const SweepWork& w, const SweepRun& run, WorkerState& state) {
  if (!w.cfg.warmup) return false;
  if (w.cfg.isolation == "process") return true;
  const std::string key =
      fmt::format("{}\n{}\n{}\n{}\n{}\n{}", run.spec.map_path, run.spec.scen_path, run.spec.agents,
                  run.spec.planner, w.plan.variants[run.variant].resolved.dump(), run.spec.threads);
  return state.warmed.insert(key).second;
}

// Writes the run's solution when `save_solutions` asks for it, judging the run as the sweep
// will record it (after the overrun check). A file that cannot be written is a warning and a
// note in the record: the run itself is not lost.
OutcomeHook solution_hook(const SweepWork& w, const SweepRun& run) {
  if (w.cfg.save_solutions == "none") return {};
  return [&w, limit = run.spec.time_limit_s](const RunOutcome& out, Json& record) {
    apply_overrun_check(record, limit);
    if (!keeps_solution(w.cfg.save_solutions, record)) return;
    try {
      save_run_solution(w.out_dir, out, record);
    } catch (const Error& e) {
      std::fprintf(stderr, "sweep: warning: run %s: solution not saved: %s\n",
                   record["run_id"].get<std::string>().c_str(), e.what());
      record["stats"]["solution_error"] = e.what();
    }
  };
}

// Sets the refinement budget of a matched run from its matched run's record; the error record
// when there is no budget to match.
std::optional<Json> apply_matched_budget(const SweepWork& w, SweepRun& run) {
  const std::string& matched_id = w.plan.runs[*run.matched].run_id;
  const auto m = w.store.find(matched_id);
  try {
    if (!m) throw Error("matched run " + matched_id + " has no record");
    // The matched time bounds refinement only; time_limit_s stays the hard cap.
    run.spec.refine_budget_s = matched_time_limit_s(run, *m);
  } catch (const Error& e) {
    return failure_record(run, w.plan.variants[run.variant], "error", e.what());
  }
  return std::nullopt;
}

// Runs one planned run (in a child under process isolation) and checks its time afterwards.
Json record_of(const SweepWork& w, const SweepRun& planned, WorkerState& state) {
  SweepRun run = planned;
  if (run.matched)
    if (auto failed = apply_matched_budget(w, run)) return std::move(*failed);
  run.spec.warm_up = needs_warm_up(w, run, state);
  const SweepVariant& variant = w.plan.variants[run.variant];
  const OutcomeHook hook = solution_hook(w, run);
  Json record;
  if (w.cfg.isolation == "process") {
    // The child's warm-up counts against the hard deadline too.
    const double hard = run.spec.time_limit_s * (run.spec.warm_up ? 3.0 : 1.5) + w.cfg.kill_grace_s;
    record = run_in_child(run, variant, w.cfg.memory_limit_mb, hard, hook);
  } else {
    record = run_in_process(run, variant, state.cache, hook);
  }
  apply_overrun_check(record, run.spec.time_limit_s);
  return record;
}

// The runs of one unit in order (a matched run first), each recorded before the next starts.
void run_unit(SweepWork& w, size_t unit, WorkerState& state) {
  for (size_t i : w.plan.units[unit]) {
    const SweepRun& planned = w.plan.runs[i];
    if (w.store.contains(planned.run_id)) continue;
    const auto start = std::chrono::steady_clock::now();
    const Json record = record_of(w, planned, state);
    w.store.append(record);
    const size_t done = ++w.ran;
    if (!ok(record)) ++w.failed;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (w.todo.position[i] != Todo::kNone) w.progress.done(w.todo.position[i], !ok(record), s);
    if (w.on_record) w.on_record(record, done, w.to_run);
  }
}

void work(SweepWork& w) {
  WorkerState state;
  for (;;) {
    const size_t k = w.next.fetch_add(1);
    if (k >= w.units.size()) return;
    {
      std::lock_guard<std::mutex> lock(w.fatal_mutex);
      if (w.fatal) return;
    }
    try {
      run_unit(w, w.units[k], state);
    } catch (...) {
      // Only the store can fail here (disk full, ...): stop every worker, keep what is written.
      std::lock_guard<std::mutex> lock(w.fatal_mutex);
      if (!w.fatal) w.fatal = std::current_exception();
      return;
    }
  }
}

void run_workers(SweepWork& w, int jobs) {
  if (jobs == 1) {
    work(w);
    return;
  }
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back([&w] { work(w); });
  for (auto& t : threads) t.join();
}

}  // namespace

SweepSummary run_sweep(const SweepConfig& cfg, const SweepPlan& plan, const SweepOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const auto units = shard_units(plan, o.shard_index, o.shard_count);
  if (o.jobs < 1) throw Error("--jobs must be at least 1");

  // Before anything is written: two sweeps on one folder would interleave their records.
  const SweepLock lock(o.out_dir);
  if (!lock.taken_over_from().empty())
    std::fprintf(stderr,
                 "sweep: %s was left by a sweep that is no longer running (%s); taking it over\n",
                 lock.path().c_str(), lock.taken_over_from().c_str());
  materialize_sweep_assets(cfg, o.out_dir);
  SweepStore store(o.out_dir, o.resume);
  if (store.repaired_bytes() > 0)
    std::fprintf(stderr, "sweep: repaired %s: cut a torn last line (%zu bytes)\n",
                 store.path().c_str(), store.repaired_bytes());
  write_snapshot(cfg, plan, o, units.size());
  SweepSummary sum = count_shard_runs(plan, units, store);

  const Todo todo = runs_to_do(plan, units, store);
  const int jobs = std::max(1, std::min<int>(o.jobs, int(units.size())));
  SweepProgress progress(todo.keys, sum.skipped, o.progress, jobs);
  SweepWork w(cfg, plan, units, store, progress, todo, o.out_dir);
  w.on_record = o.on_record;
  w.to_run = sum.planned - sum.skipped;
  run_workers(w, jobs);
  progress.finish();
  if (w.fatal) std::rethrow_exception(w.fatal);
  sum.ran = w.ran;
  sum.failed = w.failed;
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return sum;
}

}  // namespace mapfbench
