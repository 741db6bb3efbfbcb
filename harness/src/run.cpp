// One run end to end: resolve, load, time, solve, validate, record.
#include "mapfbench/harness/run.hpp"

#include <fmt/format.h>
#include <malloc.h>
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <thread>

#include "fnv1a.hpp"
#include "mapfbench/distance_table.hpp"
#include "mapfbench/harness/lifelong_run.hpp"
#include "mapfbench/metrics.hpp"
#include "mapfbench/observer.hpp"
#include "mapfbench/validator.hpp"

namespace mapfbench {

namespace {

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

Params params_of(const RunSpec& spec) {
  Params p = Params::from_yaml(YAML::Node(), "planner '" + spec.planner + "'");
  for (size_t i = 0; i < spec.params.size(); ++i)
    p.set_node(spec.params[i].first, spec.params[i].second,
               i < spec.param_sources.size() ? spec.param_sources[i] : "");
  return p;
}

Json nullable(const std::optional<std::string>& s) { return s ? Json(*s) : Json(nullptr); }

}  // namespace

// The threads a run's arena of `threads` can actually get: TBB never runs more than its global
// limit (the machine's hardware threads unless restricted), whatever the arena asks for.
int threads_used(int threads) {
  const auto limit =
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return int(std::min<size_t>(size_t(std::max(1, threads)), limit));
}

const char* build_type() { return MAPFBENCH_BUILD_TYPE; }

std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

std::string bench_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("MAPF_BENCH_DIR"); env && *env) return env;
  for (const fs::path& p : {fs::path(MAPFBENCH_SOURCE_DIR) / ".." / "shared" / "mapf-bench",
                            fs::current_path() / ".." / "shared" / "mapf-bench"}) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) return fs::weakly_canonical(p, ec).string();
  }
  return "";
}

ResolvedPlanner resolve_planner(const RunSpec& spec) {
  Params p = params_of(spec);
  Context ctx{spec.seed, spec.threads};
  ResolvedPlanner r;
  r.planner = Registry<Planner>::instance().create(spec.planner, p, ctx);
  p.finish();
  r.params = p.resolved();
  r.components = p.components();
  return r;
}

std::string make_run_id(const RunSpec& spec, const Json& resolved_params) {
  Json key = Json::object();
  key["planner"] = spec.planner;
  key["params"] = resolved_params;
  key["map"] = file_name(spec.map_path);
  key["scen"] = file_name(spec.scen_path);
  key["agents"] = spec.agents;
  key["seed"] = spec.seed;
  key["threads"] = spec.threads;
  key["time_limit_s"] = spec.time_limit_s;
  // Only when set, so the ids of runs without a step limit stay what they were.
  if (spec.step_time_limit_ms) key["step_time_limit_ms"] = *spec.step_time_limit_ms;
  if (!spec.budget_match.empty()) key["budget_match"] = spec.budget_match;
  // Only for lifelong runs, so the ids of the others stay what they were.
  if (spec.lifelong) key["lifelong"] = lifelong_identity(spec);
  return fmt::format("{:016x}", fnv1a(key.dump()));
}

namespace {

Json base_record(const RunSpec& spec, const std::string& run_id, const Json& params,
                 const Json& components) {
  Json r = Json::object();
  r["run_id"] = run_id;
  r["planner"] = spec.planner;
  r["label"] = spec.label.empty() ? spec.planner : spec.label;
  r["components"] = components;
  r["params"] = params;
  r["map"] = spec.map_path;
  r["map_name"] = std::filesystem::path(spec.map_path).stem().string();
  r["scen"] = spec.scen_path;
  r["agents"] = spec.agents;
  r["seed"] = spec.seed;
  r["horizon"] = params.contains("horizon") ? params["horizon"] : Json(nullptr);
  r["threads"] = spec.threads;
  r["threads_used"] = threads_used(spec.threads);
  r["time_limit_s"] = spec.time_limit_s;
  r["step_time_limit_ms"] =
      spec.step_time_limit_ms ? Json(*spec.step_time_limit_ms) : Json(nullptr);
  r["budget_ms"] = spec.refine_budget_s ? Json(*spec.refine_budget_s * 1000.0) : Json(nullptr);
  r["matched_run_id"] = nullable(spec.matched_run_id);
  r["success"] = false;
  r["valid"] = false;
  r["status"] = "error";
  r["error"] = nullptr;
  for (const char* k :
       {"tnbe_ms", "total_ms", "warmup_ms", "soc", "soc_lb", "makespan", "makespan_lb"})
    r[k] = nullptr;
  r["steps"] = 0;
  for (const char* k : {"step_ms_p50", "step_ms_p99", "step_ms_max", "step_overruns"})
    r[k] = nullptr;
  r["stats"] = {{"improvements", Json::array()}};
  r["solution_file"] = nullptr;
  r["git_rev"] = git_revision();
  r["host"] = host_name();
  r["build_type"] = build_type();
  return r;
}

}  // namespace

Json error_record(const RunSpec& spec, const std::string& run_id, const std::string& error) {
  if (spec.lifelong) return lifelong_error_record(spec, run_id, error);
  Json r = base_record(spec, run_id, Json::object(), Json::object());
  r["error"] = error;
  return r;
}

namespace {

// What the planner returned under the harness's clock.
struct TimedSolve {
  PlanResult result;
  double total_ms = 0;
  long page_faults = 0;  // minor faults of the process during solve()
  long preemptions = 0;  // involuntary context switches of the process during solve()
  std::string error;     // set when the planner threw
};

// The process's counters (all threads) that explain a slow run the planner is not to blame
// for: faults on fresh memory, and being preempted by other processes on a busy machine.
struct ProcessCounters {
  long minor_faults = 0, involuntary_switches = 0;
  static ProcessCounters now() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return {ru.ru_minflt, ru.ru_nivcsw};
  }
};

// Brings every thread of the arena into it once, before the clock starts. A TBB worker that has
// slept since the last run joins a parallel loop only once the kernel schedules it; on a busy
// machine that can take longer than a short run's first step, which the calling thread then
// does alone (measured: FHHF's first step on 200 agents with 2 threads took the 1-thread time in
// most in-process runs, and the 2-thread time in forked children, whose workers the warm-up
// just started). Each task waits until all have arrived (or 50 ms have passed: fewer workers
// than asked for), so each is held by a different thread.
void gather_workers(tbb::task_arena& arena, int threads) {
  if (threads <= 1) return;
  std::atomic<int> arrived{0};
  const auto give_up = Clock::now() + std::chrono::milliseconds(50);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, threads, 1),
        [&](const tbb::blocked_range<int>&) {
          arrived.fetch_add(1);
          while (arrived.load() < threads && Clock::now() < give_up) std::this_thread::yield();
        },
        tbb::simple_partitioner());
  });
}

// Solves with the harness's threads and clock: the observer starts here, with the instance
// already in memory, and a matched refinement budget starts at the first action.
TimedSolve solve_timed(const RunSpec& spec, Planner& planner, const Instance& instance,
                       Observer& obs) {
  TimedSolve s;
  // The harness owns the threads: the planner's TBB work runs inside this arena.
  tbb::task_arena arena(std::max(1, spec.threads));
  // A task_arena is set up at its first use; with one thread gather_workers does not use it, so
  // that set-up (allocations inside TBB) would be the first microseconds of the clock.
  arena.initialize();
  Budget budget = Budget::seconds(spec.time_limit_s);
  if (spec.step_time_limit_ms) budget.with_step_time_limit(*spec.step_time_limit_ms);
  gather_workers(arena, spec.threads);
  // The process counters (a getrusage call, microseconds on a virtual machine) are read outside
  // the clock: on the smallest instances that was a sizeable part of a whole TNBE.
  const ProcessCounters before = ProcessCounters::now();
  obs.restart();
  if (spec.refine_budget_s) {
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(*spec.refine_budget_s));
    obs.on_first_action = [&budget, until] {
      budget.impose_deadline(std::max(Clock::now(), until));
    };
  }
  try {
    arena.execute([&] { s.result = planner.solve(instance, budget, obs); });
  } catch (const std::exception& e) {
    s.error = std::string("planner threw: ") + e.what();
  }
  s.total_ms = obs.elapsed_ms();
  const ProcessCounters after = ProcessCounters::now();
  s.page_faults = after.minor_faults - before.minor_faults;
  s.preemptions = after.involuntary_switches - before.involuntary_switches;
  // The callback refers to this frame's budget.
  obs.on_first_action = nullptr;
  return s;
}

void record_times(Json& r, const RunSpec& spec, const TimedSolve& s, const Observer& obs) {
  r["total_ms"] = s.total_ms;
  if (obs.first_action_ms()) r["tnbe_ms"] = *obs.first_action_ms();
  r["stats"] = s.result.stats.is_object() ? s.result.stats : Json::object();
  // Always a list, empty when the planner reported no solution (online planners never do).
  Json imp = Json::array();
  for (const auto& i : obs.improvements()) imp.push_back({i.ms, i.soc});
  r["stats"]["improvements"] = imp;
  r["stats"]["page_faults"] = s.page_faults;
  r["stats"]["preemptions"] = s.preemptions;
  if (!obs.step_ms().empty()) {
    const auto st = summarize_steps(obs.step_ms());
    r["step_ms_p50"] = st.p50;
    r["step_ms_p99"] = st.p99;
    r["step_ms_max"] = st.max;
    r["stats"]["step_ms_mean"] = st.mean;
    if (spec.step_time_limit_ms) {
      const double limit = *spec.step_time_limit_ms;
      r["step_overruns"] = std::count_if(obs.step_ms().begin(), obs.step_ms().end(),
                                         [limit](double ms) { return ms > limit; });
    }
  }
}

// Status, error and costs; a solution counts only once the independent validator accepts it.
// The valid solution goes to out.solution; what a failed run returned to out.partial.
void record_outcome(Json& r, TimedSolve& s, const Instance& instance, DistanceTable& dist,
                    RunOutcome& out) {
  if (!s.error.empty()) {
    r["status"] = "error";
    r["error"] = s.error;
    return;
  }
  const PlanResult& result = s.result;
  r["status"] = to_string(result.status);
  // The returned solution's length, solved or not: how far a failed run got.
  r["steps"] = result.solution.empty() ? 0 : int(result.solution.size()) - 1;
  if (result.status != Status::solved) {
    r["error"] = result.message.empty() ? Json(to_string(result.status)) : Json(result.message);
    out.partial = std::move(s.result.solution);
    return;
  }
  if (auto v = validate(instance, result.solution)) {
    r["status"] = "failed";
    r["error"] = std::string("invalid solution (") + to_string(v->kind) + "): " + v->message;
    out.partial = std::move(s.result.solution);
    return;
  }
  const Metrics m = compute_metrics(instance, result.solution, &dist);
  r["valid"] = true;
  r["success"] = true;
  r["soc"] = m.soc;
  r["makespan"] = m.makespan;
  out.solution = std::move(s.result.solution);
}

}  // namespace

void keep_freed_memory() {
  static std::once_flag once;
  std::call_once(once, [] {
    // glibc returns a freed block that was mmap'ed, and the heap's free top, to the kernel;
    // the next run then faults the same amount of memory in again (~1000 faults, several ms
    // on a virtual machine, for 200 agents), but only if the previous run freed it. Keeping
    // everything makes a run's page faults depend on the largest run so far, not on the last.
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  });
}

double warm_up_run(const RunSpec& spec, const Instance& instance) {
  RunSpec warm = spec;
  ResolvedPlanner rp = resolve_planner(warm);
  // Refinement touches little new memory; its first solution is what the timed run's TNBE
  // measures, so an anytime planner stops there.
  warm.refine_budget_s.reset();
  if (rp.planner->capabilities().anytime) warm.refine_budget_s = 0.0;
  Observer obs;
  return solve_timed(warm, *rp.planner, instance, obs).total_ms;
}

RunOutcome run_one(const RunSpec& spec, std::shared_ptr<const Instance> instance) {
  keep_freed_memory();
  if (spec.lifelong) {
    RunOutcome out;
    out.record = run_lifelong(spec).record;
    return out;
  }
  ResolvedPlanner rp = resolve_planner(spec);
  const std::string run_id = make_run_id(spec, rp.params);
  if (!instance)
    instance = std::make_shared<const Instance>(
        Instance::load(spec.map_path, spec.scen_path, spec.agents));

  RunOutcome out;
  out.instance = instance;
  Json r = base_record(spec, run_id, rp.params, rp.components);
  if (spec.warm_up) r["warmup_ms"] = warm_up_run(spec, *instance);
  Observer obs;
  TimedSolve solved = solve_timed(spec, *rp.planner, *instance, obs);
  record_times(r, spec, solved, obs);

  DistanceTable dist(*instance->grid, instance->goals);
  Metrics bounds;
  compute_lower_bounds(*instance, dist, bounds);
  r["soc_lb"] = bounds.soc_lb;
  r["makespan_lb"] = bounds.makespan_lb;

  record_outcome(r, solved, *instance, dist, out);
  out.record = std::move(r);
  return out;
}

}  // namespace mapfbench
