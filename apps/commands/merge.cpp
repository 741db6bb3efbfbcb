// `mapfbench merge DIR... --out DIR`: joins the outputs of a sharded sweep, checking against the
// expansion (plan.jsonl) that no run is missing, duplicated or foreign; missing runs are named
// by the shard that has to run again (`--check` reports only, for cluster scripts).
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "apps/commands/command.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/harness/input_limits.hpp"
#include "mapfbench/harness/sweep_completeness.hpp"
#include "mapfbench/harness/sweep_snapshot.hpp"
#include "mapfbench/harness/sweep_store.hpp"

namespace mapfbench::cli {
namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out;
  bool allow_missing = false;
  int shards = 0;  // 0: what the folders' provenance says
  bool check = false;
};

// A shard folder holds output once `mapfbench sweep` has started in it (config.resolved.yaml
// is written before the first run); a task that never started leaves none.
bool has_output(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir) / "config.resolved.yaml", ec);
}

// {I, N} of a shard folder (provenance.shard), {-1, 0} when not recorded.
std::pair<int, int> shard_of_dir(const std::string& dir) {
  const std::string path = (fs::path(dir) / "config.resolved.yaml").string();
  try {
    const YAML::Node n = YAML::LoadFile(path)["provenance"]["shard"];
    return n && n.IsScalar() ? parse_shard_text(n.Scalar()) : std::pair<int, int>{-1, 0};
  } catch (const YAML::Exception&) {
    return {-1, 0};
  }
}

std::string source_of(const std::string& dir) {
  try {
    const YAML::Node n = YAML::LoadFile((fs::path(dir) / "config.resolved.yaml").string());
    return n["sweep"]["source"].as<std::string>();
  } catch (const YAML::Exception&) {
    return "CONFIG";
  }
}

std::string digest_of(const std::string& dir) {
  const std::string path = (fs::path(dir) / "config.resolved.yaml").string();
  try {
    const YAML::Node n = YAML::LoadFile(path);
    return n["expansion"]["digest"].as<std::string>();
  } catch (const YAML::Exception& e) {
    throw Error(path + ": cannot read the expansion digest: " + e.what());
  }
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const bool kRegistered = register_command(
    "merge", "Join the output folders of a sharded sweep, checking every run is there once", 45,
    [](CLI::App& sub) {
      auto o = std::make_shared<MergeOptions>();
      sub.add_option("dirs", o->dirs, "shard output folders")->required();
      sub.add_option("--out,-o", o->out, "merged output folder (required unless --check)");
      sub.add_flag("--allow-missing", o->allow_missing,
                   "merge even when runs are missing (they are listed)");
      sub.add_option("--shards", o->shards,
                     "the sweep's shard count N: every folder must be a shard of N, and "
                     "missing runs are counted per shard (default: from the folders)")
          ->transform(within(in_range(1, kMaxShards)));
      sub.add_flag("--check", o->check,
                   "write nothing: report missing runs per shard on stderr, print the "
                   "incomplete shards' indices on stdout; exit 1 if any");
      return [o]() {
        if (o->out.empty() && !o->check) throw Error("merge: --out DIR is required (or --check)");
        // Folders without output (a task that never started) are shards with every run
        // missing, not errors: the report names them.
        std::vector<std::string> absent;
        std::string first;
        for (const auto& dir : o->dirs) {
          if (!has_output(dir))
            absent.push_back(dir);
          else if (first.empty())
            first = dir;
        }
        if (first.empty())
          throw Error(
              fmt::format("none of the {} folders holds sweep output (no "
                          "config.resolved.yaml in {}{})",
                          o->dirs.size(), o->dirs[0], o->dirs.size() > 1 ? ", ..." : ""));
        const std::string digest = digest_of(first);
        const std::vector<Json> plan = read_plan(first);
        std::map<std::string, size_t> index;  // run_id -> plan position
        for (size_t i = 0; i < plan.size(); ++i) index[plan[i]["run_id"].get<std::string>()] = i;
        std::vector<Json> merged(plan.size());
        std::vector<std::string> from(plan.size());
        int shard_count = o->shards;  // 0 while unknown
        bool counts_agree = true;
        std::map<int, std::string> dir_of_shard;
        std::vector<std::string> torn_dirs;
        for (const auto& dir : o->dirs) {
          if (!o->out.empty() && fs::weakly_canonical(dir) == fs::weakly_canonical(o->out))
            throw Error("--out " + o->out + " is one of the inputs; merge into a new folder");
          if (!has_output(dir)) continue;
          if (digest_of(dir) != digest)
            throw Error(
                fmt::format("{}: comes from a different sweep expansion than {} (digest "
                            "{} vs {}); merge only shards of one config",
                            dir, first, digest_of(dir), digest));
          const auto [si, sn] = shard_of_dir(dir);
          if (o->shards > 0 && sn != o->shards)
            throw Error(fmt::format("{}: is shard {}/{}, not a shard of --shards {}", dir, si, sn,
                                    o->shards));
          if (o->shards == 0 && sn > 0) {
            if (shard_count != 0 && shard_count != sn) counts_agree = false;
            shard_count = sn;
          }
          if (si >= 0) dir_of_shard.emplace(si, dir);
          bool torn = false;
          const std::string rpath = (fs::path(dir) / "results.jsonl").string();
          std::error_code ec;
          // A shard killed between writing its snapshot and its first record has no results.
          const auto records =
              fs::exists(rpath, ec) ? SweepStore::read(rpath, &torn) : std::vector<Json>{};
          if (torn && !o->check)
            throw Error(rpath +
                        ": torn last line (the shard was killed); finish it with "
                        "`mapfbench sweep ... --resume` first");
          if (torn) torn_dirs.push_back(dir);
          for (const auto& r : records) {
            const std::string id = r["run_id"].get<std::string>();
            auto it = index.find(id);
            if (it == index.end())
              throw Error(fmt::format("{}: run {} is not in the sweep's expansion", rpath, id));
            if (!from[it->second].empty())
              throw Error(
                  fmt::format("run {} is recorded twice ({} and {})", id, from[it->second], rpath));
            merged[it->second] = r;
            from[it->second] = rpath;
          }
        }
        std::vector<size_t> missing;
        std::vector<bool> recorded(plan.size());
        for (size_t i = 0; i < plan.size(); ++i) {
          recorded[i] = !from[i].empty();
          if (!recorded[i]) missing.push_back(i);
        }
        if (!counts_agree) shard_count = 0;
        const auto shortfalls = shard_count > 0 ? shard_shortfalls(plan, recorded, shard_count)
                                                : std::vector<ShardShortfall>{};
        if (missing.empty() && torn_dirs.empty()) {
          if (o->check) {
            std::fprintf(stderr, "merge: complete: all %zu runs recorded once in %zu folders\n",
                         plan.size(), o->dirs.size());
            return 0;
          }
        } else {
          std::string msg = fmt::format("{} of {} runs are missing", missing.size(), plan.size());
          for (const auto& sf : shortfalls) {
            auto it = dir_of_shard.find(sf.shard);
            msg += fmt::format("\n  shard {}/{}: {} of {} runs missing", sf.shard, shard_count,
                               sf.missing, sf.planned);
            msg += it != dir_of_shard.end()
                       ? fmt::format(" ({})", it->second)
                       : std::string(" (no input folder holds this shard's output)");
          }
          for (const auto& dir : absent)
            msg += fmt::format("\n  {}: no sweep output ({})", dir,
                               fs::exists(dir) ? "no config.resolved.yaml" : "no such folder");
          for (const auto& dir : torn_dirs)
            msg +=
                fmt::format("\n  {}: torn last line (killed mid-write; --resume repairs it)", dir);
          for (size_t k = 0; k < missing.size() && k < 5; ++k) {
            const auto& p = plan[missing[k]];
            msg += fmt::format("\n  missing: {} {} {} N={} seed={}", p["run_id"].get<std::string>(),
                               p["label"].get<std::string>(), p["map_name"].get<std::string>(),
                               p["agents"].get<int>(), p["seed"].get<uint64_t>());
          }
          if (missing.size() > 5) msg += "\n  ...";
          if (!shortfalls.empty()) {
            std::string list;
            for (const auto& sf : shortfalls) list += fmt::format(" {}", sf.shard);
            msg += fmt::format(
                "\nmissing shards:{} (run each again with `mapfbench sweep {} "
                "--shard I/{} --out ITS_FOLDER --resume`)",
                list, source_of(first), shard_count);
          } else if (shard_count == 0 && !missing.empty()) {
            msg +=
                "\n(the folders do not say one shard count; pass --shards N to name the "
                "missing shards)";
          }
          if (o->check) {
            std::fprintf(stderr, "merge: incomplete: %s\n", msg.c_str());
            std::set<int> incomplete;
            for (const auto& sf : shortfalls) incomplete.insert(sf.shard);
            for (const auto& dir : torn_dirs)
              if (const int si = shard_of_dir(dir).first; si >= 0) incomplete.insert(si);
            for (int si : incomplete) std::printf("%d\n", si);
            return 1;
          }
          if (!missing.empty()) {
            if (!o->allow_missing) throw Error(msg + "\n(pass --allow-missing to merge anyway)");
            std::fprintf(stderr, "merge: warning: %s\n", msg.c_str());
          }
        }
        fs::create_directories(o->out);
        const fs::path res = fs::path(o->out) / "results.jsonl";
        if (fs::exists(res) && fs::file_size(res) > 0)
          throw Error(res.string() + ": already exists; merge into a new folder");
        std::string text;
        for (size_t i = 0; i < plan.size(); ++i)
          if (!from[i].empty()) text += merged[i].dump() + "\n";
        write_file_atomically(res.string(), text);
        std::string plan_text;
        for (const auto& p : plan) plan_text += p.dump() + "\n";
        write_file_atomically((fs::path(o->out) / "plan.jsonl").string(), plan_text);
        Json note = Json::object();
        note["merged"] = {{"from", o->dirs},
                          {"date", utc_timestamp()},
                          {"runs", plan.size() - missing.size()},
                          {"missing", missing.size()}};
        write_file_atomically(
            (fs::path(o->out) / "config.resolved.yaml").string(),
            slurp((fs::path(first) / "config.resolved.yaml").string()) + json_to_yaml(note));
        // Generated maps and scenarios are identical in every shard: keep one copy.
        for (const char* sub_dir : {"maps", "scens"}) {
          const fs::path src = fs::path(first) / sub_dir;
          if (fs::is_directory(src))
            fs::copy(src, fs::path(o->out) / sub_dir,
                     fs::copy_options::recursive | fs::copy_options::skip_existing);
        }
        std::fprintf(stderr, "merge: %zu runs from %zu folders into %s\n",
                     plan.size() - missing.size(), o->dirs.size(), res.c_str());
        return 0;
      };
    });

}  // namespace
}  // namespace mapfbench::cli
