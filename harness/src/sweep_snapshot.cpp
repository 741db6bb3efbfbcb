// config.resolved.yaml and plan.jsonl of a sweep.
#include "mapfbench/harness/sweep_snapshot.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/run.hpp"

namespace mapfbench {

namespace fs = std::filesystem;

namespace {

void emit(YAML::Emitter& out, const Json& v) {
  if (v.is_object()) {
    out << YAML::BeginMap;
    for (auto it = v.begin(); it != v.end(); ++it) {
      out << YAML::Key << it.key() << YAML::Value;
      emit(out, it.value());
    }
    out << YAML::EndMap;
  } else if (v.is_array()) {
    // Short lists of scalars read best inline ([5, 10, 15, 20]).
    bool flat = v.size() <= 16;
    for (const auto& e : v) flat = flat && !e.is_structured();
    out << (flat ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const auto& e : v) emit(out, e);
    out << YAML::EndSeq;
  } else if (v.is_string()) {
    out << v.get<std::string>();
  } else if (v.is_boolean()) {
    out << v.get<bool>();
  } else if (v.is_number_integer()) {
    out << v.get<long long>();
  } else if (v.is_number_unsigned()) {
    out << v.get<unsigned long long>();
  } else if (v.is_number_float()) {
    out << v.dump();  // the shortest round-trip form
  } else {
    out << YAML::Null;
  }
}

Json yaml_to_json(const YAML::Node& n) {
  if (!n || n.IsNull()) return nullptr;
  if (n.IsMap()) {
    Json o = Json::object();
    for (const auto& kv : n) o[kv.first.Scalar()] = yaml_to_json(kv.second);
    return o;
  }
  if (n.IsSequence()) {
    Json a = Json::array();
    for (const auto& e : n) a.push_back(yaml_to_json(e));
    return a;
  }
  return n.Scalar();  // as written: the snapshot keeps the config's own text
}

Json generator_json(const SweepGeneratedMap& g) {
  Json j = Json::object();
  j["generate"] = g.kind;
  if (g.kind == "warehouse") {
    const auto& s = g.warehouse;
    j["shelf_cols"] = s.shelf_cols;
    j["shelf_rows"] = s.shelf_rows;
    j["shelf_length"] = s.shelf_length;
    j["shelf_width"] = s.shelf_width;
    j["corridor"] = s.corridor;
    j["border"] = s.border;
  } else {
    j["width"] = g.width;
    j["height"] = g.height;
    j["obstacle_ratio"] = g.obstacle_ratio;
    j["seed"] = g.seed;
  }
  return j;
}

}  // namespace

std::string utc_timestamp() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string json_to_yaml(const Json& value, const std::string& header_comment) {
  YAML::Emitter out;
  if (!header_comment.empty()) out << YAML::Comment(header_comment) << YAML::Newline;
  emit(out, value);
  return std::string(out.c_str()) + "\n";
}

Json plan_entry(const SweepPlan& plan, const SweepRun& r) {
  Json j = Json::object();
  j["run_id"] = r.run_id;
  j["unit"] = r.unit;
  j["label"] = r.spec.label;
  j["planner"] = r.spec.planner;
  j["map_name"] = r.map_name;
  j["map"] = r.spec.map_path;
  j["scen"] = r.spec.scen_path;
  j["agents"] = r.spec.agents;
  j["seed"] = r.spec.seed;
  j["horizon"] = r.horizon ? Json(*r.horizon) : Json(nullptr);
  j["threads"] = r.spec.threads;
  j["time_limit_s"] = r.spec.time_limit_s;
  if (r.spec.step_time_limit_ms) j["step_time_limit_ms"] = *r.spec.step_time_limit_ms;
  j["matched_run_id"] = r.matched ? Json(plan.runs[*r.matched].run_id) : Json(nullptr);
  return j;
}

namespace {

Json maps_json(const SweepConfig& cfg) {
  Json maps = Json::array();
  for (const auto& m : cfg.maps) {
    Json j = Json::object();
    j["name"] = m.name;
    j["path"] = m.path;
    if (m.generate) j["generator"] = generator_json(*m.generate);
    j["agents"] = m.agents;
    Json scens = Json::array();
    for (const auto& s : m.scenarios) {
      if (s.generated)
        scens.push_back(
            {{"path", s.path}, {"generate", "random"}, {"seed", s.seed}, {"agents", s.agents}});
      else
        scens.push_back(s.path);
    }
    j["scenarios"] = scens;
    maps.push_back(j);
  }
  return maps;
}

// Each entry with the limits it runs under and every variant it expands to.
Json planners_json(const SweepConfig& cfg, const SweepPlan& plan) {
  Json planners = Json::array();
  for (const auto& e : cfg.planners) {
    Json j = Json::object();
    j["label"] = e.label;
    j["planner"] = e.planner;
    j["threads"] = e.threads.value_or(cfg.threads);
    if (const auto st = e.step_time_limit_ms ? e.step_time_limit_ms : cfg.step_time_limit_ms)
      j["step_time_limit_ms"] = *st;
    if (e.budget_match.empty()) {
      j["time_limit_s"] = e.time_limit_s.value_or(cfg.time_limit_s);
    } else {
      j["budget"] = {{"match", e.budget_match}, {"scale", e.budget_scale}};
    }
    Json vars = Json::array();
    for (const auto& v : plan.variants) {
      if (v.entry != e.index) continue;
      vars.push_back({{"label", v.label},
                      {"horizon", v.horizon ? Json(*v.horizon) : Json(nullptr)},
                      {"params", v.resolved},
                      {"components", v.components}});
    }
    j["variants"] = vars;
    planners.push_back(j);
  }
  return planners;
}

// Where and how the sweep ran: build, host, date, benchmark folder, and the invocation's keys.
Json provenance_json(const Json& invocation) {
  Json prov = Json::object();
  prov["git_rev"] = git_revision();
  prov["host"] = host_name();
  prov["date"] = utc_timestamp();
  prov["build_type"] = build_type();
  prov["hardware_threads"] = std::thread::hardware_concurrency();
  const char* env = std::getenv("MAPF_BENCH_DIR");
  prov["mapf_bench_dir"] = env && *env ? std::string(env) : bench_dir();
  for (auto it = invocation.begin(); it != invocation.end(); ++it) prov[it.key()] = it.value();
  return prov;
}

}  // namespace

Json sweep_snapshot(const SweepConfig& cfg, const SweepPlan& plan, const Json& invocation) {
  Json sweep = Json::object();
  sweep["source"] = fs::absolute(cfg.source).lexically_normal().string();
  sweep["includes"] = cfg.includes;
  sweep["name"] = cfg.name;
  sweep["maps"] = maps_json(cfg);
  sweep["horizons"] = cfg.horizons;
  sweep["seeds"] = cfg.seeds;
  sweep["time_limit_s"] = cfg.time_limit_s;
  sweep["step_time_limit_ms"] =
      cfg.step_time_limit_ms ? Json(*cfg.step_time_limit_ms) : Json(nullptr);
  sweep["threads"] = cfg.threads;
  sweep["isolation"] = cfg.isolation;
  sweep["memory_limit_mb"] = cfg.memory_limit_mb;
  sweep["kill_grace_s"] = cfg.kill_grace_s;
  sweep["max_runs"] = cfg.max_runs;
  sweep["warmup"] = cfg.warmup;
  sweep["save_solutions"] = cfg.save_solutions;
  sweep["planners"] = planners_json(cfg, plan);

  Json out = Json::object();
  out["sweep"] = sweep;
  out["expansion"] = {
      {"runs", plan.runs.size()}, {"units", plan.units.size()}, {"digest", plan.digest}};
  out["provenance"] = provenance_json(invocation);
  out["config"] = yaml_to_json(cfg.merged);
  return out;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      const int err = errno;  // a full disk says so (ENOSPC), not just "cannot write"
      std::error_code ec;
      fs::remove(tmp, ec);
      throw Error(tmp + ": cannot write: " + std::strerror(err));
    }
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw Error(path + ": cannot write: " + ec.message());
}

void write_sweep_snapshot(const std::string& dir, const SweepConfig& cfg, const SweepPlan& plan,
                          const Json& invocation) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  write_file_atomically((fs::path(dir) / "config.resolved.yaml").string(),
                        json_to_yaml(sweep_snapshot(cfg, plan, invocation),
                                     "Written by `mapfbench sweep`: the configuration as run, "
                                     "defaults filled in (docs/sweeps.md)."));
  std::string lines;
  for (const auto& r : plan.runs) lines += plan_entry(plan, r).dump() + "\n";
  write_file_atomically((fs::path(dir) / "plan.jsonl").string(), lines);
}

std::vector<Json> read_plan(const std::string& dir) {
  const std::string path = (fs::path(dir) / "plan.jsonl").string();
  std::ifstream in(path);
  if (!in) throw Error(path + ": no plan (is this a sweep output folder?)");
  std::vector<Json> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    Json j = Json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("run_id")) throw Error(path, n, "not a plan entry");
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace mapfbench
