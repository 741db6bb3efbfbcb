// `mapfbench sweep CONFIG.yaml`: expand a sweep configuration and run it (docs/sweeps.md).
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apps/commands/command.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/harness/input_limits.hpp"
#include "mapfbench/harness/sweep_config.hpp"
#include "mapfbench/harness/sweep_plan.hpp"
#include "mapfbench/harness/sweep_runner.hpp"

namespace mapfbench::cli {
namespace {

struct SweepCliOptions {
  std::string config, out, shard;
  int jobs = 1;
  uint64_t max_runs = 0;  // 0: the config's max_runs
  bool resume = false, dry_run = false, quiet = false;
};

std::pair<int, int> parse_shard(const std::string& s) {
  const auto slash = s.find('/');
  const auto digits = [](const std::string& t) {
    return !t.empty() && t.find_first_not_of("0123456789") == std::string::npos;
  };
  if (slash == std::string::npos || !digits(s.substr(0, slash)) || !digits(s.substr(slash + 1)))
    throw Error("--shard '" + s + "': expected I/N, e.g. 0/4 (I counts from 0)");
  const auto n = parse_number<int>(s.substr(slash + 1), in_range(1, kMaxShards));
  if (!n.error.empty()) throw Error("--shard '" + s + "': N " + n.error);
  const auto i = parse_number<int>(s.substr(0, slash), in_range(0, n.value - 1));
  if (!i.error.empty()) throw Error("--shard '" + s + "': need 0 <= I < N (I counts from 0)");
  return {i.value, n.value};
}

const bool kRegistered = register_command(
    "sweep", "Run a sweep from a YAML configuration (maps x agents x horizons x planners x seeds)",
    40, [](CLI::App& sub) {
      auto o = std::make_shared<SweepCliOptions>();
      sub.add_option("config", o->config, "sweep configuration (YAML, see docs/sweeps.md)")
          ->required();
      sub.add_option("--out,-o", o->out, "output folder (default: results/<config name>)");
      sub.add_option("--jobs,-j", o->jobs, "runs at once, each with its own threads")
          ->capture_default_str()
          ->transform(within(jobs_range()));
      sub.add_option("--max-runs", o->max_runs,
                     "refuse a sweep that expands to more runs (default: the config's max_runs, "
                     "else 1000000)")
          ->transform(within<uint64_t>(at_least(1)));
      sub.add_option("--shard", o->shard, "run only shard I of N (I/N, I from 0)");
      sub.add_flag("--resume", o->resume, "continue: skip runs already in results.jsonl");
      sub.add_flag("--dry-run", o->dry_run, "print the runs and their count, run nothing");
      sub.add_flag("--quiet,-q", o->quiet, "no progress output");
      return [o]() {
        SweepLoadOptions lo;
        if (o->max_runs > 0) lo.max_runs = o->max_runs;
        const SweepConfig cfg = load_sweep_config(o->config, lo);
        std::string out = o->out;
        if (out.empty())
          out = "results/" +
                (cfg.name.empty() ? std::filesystem::path(o->config).stem().string() : cfg.name);
        const auto [si, sn] = o->shard.empty() ? std::pair<int, int>{0, 1} : parse_shard(o->shard);
        const SweepPlan plan = expand_sweep(cfg, out);
        if (o->dry_run) {
          size_t n = 0;
          for (size_t u : shard_units(plan, si, sn))
            for (size_t i : plan.units[u]) {
              std::cout << describe_run(plan, plan.runs[i]) << "\n";
              ++n;
            }
          if (sn > 1)
            std::cout << fmt::format("{} runs in shard {}/{} ({} runs, {} units in all)\n", n, si,
                                     sn, plan.runs.size(), plan.units.size());
          else
            std::cout << fmt::format("{} runs ({} units)\n", n, plan.units.size());
          return 0;
        }
        SweepOptions so;
        so.out_dir = out;
        so.jobs = o->jobs;
        so.shard_index = si;
        so.shard_count = sn;
        so.resume = o->resume;
        so.progress = !o->quiet;
        so.command_line =
            fmt::format("mapfbench sweep {} --out {} --jobs {}{}{}{}", o->config, out, o->jobs,
                        o->shard.empty() ? "" : " --shard " + o->shard,
                        o->max_runs > 0 ? fmt::format(" --max-runs {}", o->max_runs) : "",
                        o->resume ? " --resume" : "");
        const SweepSummary s = run_sweep(cfg, plan, so);
        // Name the shard only when one was asked for: "shard 0/1" is noise.
        const std::string where = sn > 1 ? fmt::format(" in shard {}/{}", si, sn) : "";
        std::fprintf(stderr,
                     "sweep: %zu runs%s: %zu already recorded, %zu ran, %zu not solved/valid, "
                     "%.1f s; results in %s/results.jsonl\n",
                     s.planned, where.c_str(), s.skipped, s.ran, s.failed, s.seconds, out.c_str());
        return 0;
      };
    });

}  // namespace
}  // namespace mapfbench::cli
