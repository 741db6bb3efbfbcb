// `mapfbench merge DIR... --out DIR`: joins the outputs of a sharded sweep, checking against the
// expansion (plan.jsonl) that no run is missing, duplicated or foreign.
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
#include "mapfbench/harness/sweep_snapshot.hpp"
#include "mapfbench/harness/sweep_store.hpp"

namespace mapfbench::cli {
namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out;
  bool allow_missing = false;
};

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
      sub.add_option("--out,-o", o->out, "merged output folder")->required();
      sub.add_flag("--allow-missing", o->allow_missing,
                   "merge even when runs are missing (they are listed)");
      return [o]() {
        const std::string digest = digest_of(o->dirs.at(0));
        const std::vector<Json> plan = read_plan(o->dirs[0]);
        std::map<std::string, size_t> index;  // run_id -> plan position
        for (size_t i = 0; i < plan.size(); ++i) index[plan[i]["run_id"].get<std::string>()] = i;
        std::vector<Json> merged(plan.size());
        std::vector<std::string> from(plan.size());
        for (const auto& dir : o->dirs) {
          if (fs::weakly_canonical(dir) == fs::weakly_canonical(o->out))
            throw Error("--out " + o->out + " is one of the inputs; merge into a new folder");
          if (digest_of(dir) != digest)
            throw Error(
                fmt::format("{}: comes from a different sweep expansion than {} (digest "
                            "{} vs {}); merge only shards of one config",
                            dir, o->dirs[0], digest_of(dir), digest));
          bool torn = false;
          const std::string rpath = (fs::path(dir) / "results.jsonl").string();
          const auto records = SweepStore::read(rpath, &torn);
          if (torn)
            throw Error(rpath +
                        ": torn last line (the shard was killed); finish it with "
                        "`mapfbench sweep ... --resume` first");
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
        for (size_t i = 0; i < plan.size(); ++i)
          if (from[i].empty()) missing.push_back(i);
        if (!missing.empty()) {
          std::string list;
          for (size_t k = 0; k < missing.size() && k < 5; ++k) {
            const auto& p = plan[missing[k]];
            list += fmt::format("\n  {} {} {} N={} seed={}", p["run_id"].get<std::string>(),
                                p["label"].get<std::string>(), p["map_name"].get<std::string>(),
                                p["agents"].get<int>(), p["seed"].get<uint64_t>());
          }
          const std::string msg =
              fmt::format("{} of {} runs are missing{}{}", missing.size(), plan.size(), list,
                          missing.size() > 5 ? "\n  ..." : "");
          if (!o->allow_missing) throw Error(msg + "\n(pass --allow-missing to merge anyway)");
          std::fprintf(stderr, "merge: warning: %s\n", msg.c_str());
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
            slurp((fs::path(o->dirs[0]) / "config.resolved.yaml").string()) + json_to_yaml(note));
        // Generated maps and scenarios are identical in every shard: keep one copy.
        for (const char* sub_dir : {"maps", "scens"}) {
          const fs::path src = fs::path(o->dirs[0]) / sub_dir;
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
