// `mapfbench reproduce DIR RUN_ID`: re-runs one recorded sweep run from its record (planner,
// fully resolved parameters, instance, seed, threads, limits, matched budget) and checks that it
// gives the same solution: the saved one in DIR/solutions/ when the sweep kept it, else the
// record's status and costs. Exit 0 match, 1 differ (a reproducibility bug), 2 bad input,
// 3 cannot be reproduced exactly (the result depends on the clock, or the planner no longer
// resolves the recorded parameters to the same run).
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <iostream>

#include "apps/commands/command.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/harness/lacam_format.hpp"
#include "mapfbench/harness/run.hpp"
#include "mapfbench/harness/sweep_solutions.hpp"
#include "mapfbench/harness/sweep_store.hpp"

namespace mapfbench::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kMatch = 0, kDiffer = 1, kCannot = 3;

struct ReproduceOptions {
  std::string dir, run_id;
};

Json find_record(const std::string& dir, const std::string& run_id) {
  const std::string path = (fs::path(dir) / "results.jsonl").string();
  bool torn = false;
  for (const Json& r : SweepStore::read(path, &torn))
    if (r["run_id"] == run_id) return r;
  throw Error(fmt::format("{}: no run {}", path, run_id));
}

// A recorded path, or the file of the same name in DIR/maps or DIR/scens when the sweep's
// folder has moved since (generated maps and scenarios live there).
std::string locate(const std::string& recorded, const std::string& dir, const char* sub) {
  std::error_code ec;
  if (fs::exists(recorded, ec)) return recorded;
  const fs::path moved = fs::path(dir) / sub / fs::path(recorded).filename();
  return fs::exists(moved, ec) ? moved.string() : recorded;
}

// The label a budget-matched entry matched, from the snapshot: run ids of matched runs hash it.
std::string budget_match_of(const std::string& dir, const std::string& label) {
  const std::string path = (fs::path(dir) / "config.resolved.yaml").string();
  YAML::Node snap;
  try {
    snap = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw Error(path + ": cannot read the sweep snapshot: " + e.what());
  }
  for (const auto& entry : snap["sweep"]["planners"]) {
    if (!entry["budget"]) continue;
    for (const auto& v : entry["variants"])
      if (v["label"] && v["label"].as<std::string>() == label)
        return entry["budget"]["match"].as<std::string>();
  }
  throw Error(fmt::format("{}: no budget-matched entry has a variant labelled '{}'", path, label));
}

// The run as recorded. Parameter values go back in as YAML scalars of their JSON text, so an
// int stays an int, a string a string ("5" stays "5").
RunSpec spec_of(const Json& r, const std::string& dir) {
  RunSpec s;
  s.planner = r["planner"].get<std::string>();
  s.label = r.value("label", s.planner);
  for (auto it = r["params"].begin(); it != r["params"].end(); ++it) {
    s.params.emplace_back(it.key(), YAML::Load(it.value().dump()));
    s.param_sources.push_back("the record's params." + it.key());
  }
  s.map_path = locate(r["map"].get<std::string>(), dir, "maps");
  s.scen_path = locate(r["scen"].get<std::string>(), dir, "scens");
  s.agents = r["agents"].get<int>();
  s.seed = r["seed"].get<uint64_t>();
  s.threads = r["threads"].get<int>();
  s.time_limit_s = r["time_limit_s"].get<double>();
  if (r["budget_ms"].is_number()) s.refine_budget_s = r["budget_ms"].get<double>() / 1000.0;
  if (r["matched_run_id"].is_string()) {
    s.matched_run_id = r["matched_run_id"].get<std::string>();
    s.budget_match = budget_match_of(dir, s.label) + "@" + *s.matched_run_id;
  }
  // Timed as the record was, so the times printed below compare.
  s.warm_up = r.contains("warmup_ms") && r["warmup_ms"].is_number();
  return s;
}

// The first timestep and agent where two solutions differ, in words.
std::string first_difference(const Solution& a, const Solution& b) {
  for (size_t t = 0; t < std::min(a.size(), b.size()); ++t) {
    if (a[t] == b[t]) continue;
    if (a[t].size() != b[t].size())
      return fmt::format("t={}: {} agents recorded, {} now", t, a[t].size(), b[t].size());
    for (size_t i = 0; i < a[t].size(); ++i)
      if (a[t][i] != b[t][i]) return fmt::format("first at t={}, agent {}", t, i);
  }
  return fmt::format("{} timesteps recorded, {} now", a.size() ? a.size() - 1 : 0,
                     b.size() ? b.size() - 1 : 0);
}

std::string costs(const Json& r) {
  return fmt::format("status {}, soc {}, makespan {}, steps {}", r["status"].get<std::string>(),
                     r["soc"].dump(), r["makespan"].dump(), r["steps"].dump());
}

// Why this run's result may legitimately change from one execution to the next, or "".
std::string clock_dependence(const Json& recorded, const Json& now, bool anytime) {
  if (anytime)
    return fmt::format(
        "{} is an anytime planner stopped by the wall clock ({}), so how far it refines depends "
        "on the machine's speed",
        recorded["planner"].get<std::string>(),
        recorded["budget_ms"].is_number()
            ? fmt::format("refinement budget {:.1f} ms", recorded["budget_ms"].get<double>())
            : fmt::format("time limit {} s", recorded["time_limit_s"].get<double>()));
  for (const Json* r : {&recorded, &now})
    if ((*r)["status"] == "timeout")
      return "the run hit its time limit, so where it stopped depends on the machine's speed";
  return "";
}

std::string times(const Json& recorded, const Json& now) {
  auto ms = [](const Json& v) {
    return v.is_number() ? fmt::format("{:.2f}", v.get<double>()) : "-";
  };
  return fmt::format("tnbe_ms {} recorded, {} now; total_ms {} recorded, {} now",
                     ms(recorded["tnbe_ms"]), ms(now["tnbe_ms"]), ms(recorded["total_ms"]),
                     ms(now["total_ms"]));
}

int reproduce(const ReproduceOptions& o) {
  const Json recorded = find_record(o.dir, o.run_id);
  RunSpec spec = spec_of(recorded, o.dir);
  const std::string what = fmt::format(
      "run {} ({} on {}, N={}, seed {})", o.run_id, recorded["label"].get<std::string>(),
      recorded["map_name"].get<std::string>(), spec.agents, spec.seed);
  bool anytime = false;
  try {
    ResolvedPlanner rp = resolve_planner(spec);
    anytime = rp.planner->capabilities().anytime;
    const std::string id = make_run_id(spec, rp.params);
    if (id != o.run_id) {
      std::string changed;
      for (auto it = rp.params.begin(); it != rp.params.end(); ++it)
        if (!recorded["params"].contains(it.key()))
          changed += fmt::format(" {}={} (new)", it.key(), it.value().dump());
      std::cout << fmt::format(
          "cannot reproduce {}: the recorded configuration now resolves to run {} (the "
          "planner's parameters changed since:{})\n",
          what, id, changed.empty() ? " defaults or declarations differ" : changed);
      return kCannot;
    }
  } catch (const Error& e) {
    std::cout << fmt::format(
        "cannot reproduce {}: the planner no longer accepts its recorded "
        "parameters: {}\n",
        what, e.what());
    return kCannot;
  }

  const RunOutcome out = run_one(spec);
  const Json& now = out.record;
  const Solution& got = out.solution.empty() ? out.partial : out.solution;
  const std::string file = recorded["solution_file"].is_string()
                               ? recorded["solution_file"].get<std::string>()
                               : solution_file_name(o.run_id);
  const fs::path saved = fs::path(o.dir) / file;
  std::error_code ec;
  bool same = false;
  std::string compared, difference;
  if (fs::exists(saved, ec)) {
    const LacamResult lr = load_lacam(saved.string(), *out.instance->grid);
    same = lr.solution == got;
    compared = fmt::format("the saved solution {}", saved.string());
    if (!same) difference = first_difference(lr.solution, got);
  } else {
    // No file (the sweep ran without save_solutions): the record's outcome is what is left.
    same = recorded["status"] == now["status"] && recorded["soc"] == now["soc"] &&
           recorded["makespan"] == now["makespan"] && recorded["steps"] == now["steps"];
    compared =
        "the record's status and costs (no saved solution: run the sweep with "
        "save_solutions to compare solutions step by step)";
    if (!same) difference = fmt::format("recorded {}; now {}", costs(recorded), costs(now));
  }
  if (same) {
    std::cout << fmt::format("match: {} gives the same result as {}: {}\n  {}\n", what, compared,
                             costs(now), times(recorded, now));
    return kMatch;
  }
  const std::string clock = clock_dependence(recorded, now, anytime);
  if (!clock.empty()) {
    std::string first;
    const Json& ri = recorded["stats"]["improvements"];
    const Json& ni = now["stats"]["improvements"];
    if (anytime && ri.is_array() && ni.is_array() && !ri.empty() && !ni.empty())
      first = ri[0][1] == ni[0][1]
                  ? fmt::format("; its first solution matches (soc {})", ri[0][1].dump())
                  : fmt::format("; even its first solution differs (soc {} recorded, {} now)",
                                ri[0][1].dump(), ni[0][1].dump());
    std::cout << fmt::format(
        "cannot reproduce exactly: {} differs from {} ({}), as it may: {}{}\n  {}\n", what,
        compared, difference, clock, first, times(recorded, now));
    return kCannot;
  }
  std::cout << fmt::format(
      "differ: {} does not give {} ({}). Same configuration and seed must give the same "
      "solution at any thread count: this is a reproducibility bug.\n  {}\n",
      what, compared, difference, times(recorded, now));
  return kDiffer;
}

const bool kRegistered = register_command(
    "reproduce",
    "Re-run one recorded sweep run and check it gives the same solution (exit 0 match, 1 "
    "differ, 3 cannot be reproduced exactly)",
    46, [](CLI::App& sub) {
      auto o = std::make_shared<ReproduceOptions>();
      sub.add_option("dir", o->dir, "the sweep's output folder (holds results.jsonl)")->required();
      sub.add_option("run_id", o->run_id, "the run to reproduce (its run_id)")->required();
      return [o]() { return reproduce(*o); };
    });

}  // namespace
}  // namespace mapfbench::cli
