// Sweep execution: resume, shard, workers, matched budgets, the overrun check, progress.
#include "mapfbench/harness/sweep_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <set>
#include <thread>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/sweep_assets.hpp"
#include "mapfbench/harness/sweep_isolation.hpp"
#include "mapfbench/harness/sweep_progress.hpp"
#include "mapfbench/harness/sweep_snapshot.hpp"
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

}  // namespace

SweepSummary run_sweep(const SweepConfig& cfg, const SweepPlan& plan, const SweepOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const auto units = shard_units(plan, o.shard_index, o.shard_count);
  if (o.jobs < 1) throw Error("--jobs must be at least 1");

  materialize_sweep_assets(cfg, o.out_dir);
  SweepStore store(o.out_dir, o.resume);
  if (store.repaired_bytes() > 0)
    std::fprintf(stderr, "sweep: repaired %s: cut a torn last line (%zu bytes)\n",
                 store.path().c_str(), store.repaired_bytes());
  {
    Json inv = Json::object();
    inv["command"] = o.command_line;
    inv["jobs"] = o.jobs;
    inv["shard"] = fmt::format("{}/{}", o.shard_index, o.shard_count);
    inv["shard_units"] = units.size();
    write_sweep_snapshot(o.out_dir, cfg, plan, inv);
  }

  SweepSummary sum;
  std::set<std::string> in_shard;
  for (size_t u : units)
    for (size_t i : plan.units[u]) {
      ++sum.planned;
      in_shard.insert(plan.runs[i].run_id);
      if (store.contains(plan.runs[i].run_id)) ++sum.skipped;
    }
  // Records from another expansion are left in place (they never count as this sweep's runs).
  if (store.size() > sum.skipped)
    std::fprintf(stderr,
                 "sweep: warning: %s holds %zu records that are not runs of this shard (was the "
                 "config changed?)\n",
                 store.path().c_str(), store.size() - sum.skipped);

  SweepProgress progress(sum.planned - sum.skipped, sum.skipped, o.progress);
  std::atomic<size_t> next{0}, ran{0}, failed{0};
  std::exception_ptr fatal;
  std::mutex fatal_mutex;
  const bool isolate = cfg.isolation == "process";

  auto worker = [&] {
    std::shared_ptr<const Instance> cache;
    for (;;) {
      const size_t k = next.fetch_add(1);
      if (k >= units.size()) return;
      {
        std::lock_guard<std::mutex> lock(fatal_mutex);
        if (fatal) return;
      }
      try {
        for (size_t i : plan.units[units[k]]) {
          const SweepRun& planned = plan.runs[i];
          if (store.contains(planned.run_id)) continue;
          SweepRun run = planned;
          const SweepVariant& variant = plan.variants[run.variant];
          Json record;
          bool have = false;
          if (run.matched) {
            const auto m = store.find(plan.runs[*run.matched].run_id);
            try {
              if (!m)
                throw Error("matched run " + plan.runs[*run.matched].run_id + " has no record");
              // The matched time bounds refinement only; time_limit_s stays the hard cap.
              run.spec.refine_budget_s = matched_time_limit_s(run, *m);
            } catch (const Error& e) {
              record = failure_record(run, variant, "error", e.what());
              have = true;
            }
          }
          if (!have) {
            if (isolate) {
              const double hard = run.spec.time_limit_s * 1.5 + 30.0;
              record = run_in_child(run, variant, cfg.memory_limit_mb, hard);
            } else {
              record = run_in_process(run, variant, cache);
            }
            apply_overrun_check(record, run.spec.time_limit_s);
          }
          store.append(record);
          ++ran;
          if (!ok(record)) ++failed;
          progress.done(!ok(record));
        }
      } catch (...) {
        // Only the store can fail here (disk full, ...): stop every worker, keep what is written.
        std::lock_guard<std::mutex> lock(fatal_mutex);
        if (!fatal) fatal = std::current_exception();
        return;
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(o.jobs, int(units.size())));
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
  }
  progress.finish();
  if (fatal) std::rethrow_exception(fatal);
  sum.ran = ran;
  sum.failed = failed;
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return sum;
}

}  // namespace mapfbench
