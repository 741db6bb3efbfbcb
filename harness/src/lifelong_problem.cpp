// The League of Robot Runners problem reader (errors located by file and line) and the random
// lifelong instance generator.
#include "mapfbench/harness/lifelong_problem.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "mapfbench/error.hpp"
#include "mapfbench/json.hpp"
#include "mapfbench/rng.hpp"

namespace mapfbench {

namespace fs = std::filesystem;

namespace {

std::string read_text(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int line_at(const std::string& text, size_t pos) {
  int line = 1;
  for (size_t i = 0; i < pos && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

// The line of a key in the JSON text (its first occurrence; 1 when it is absent).
int key_line(const std::string& text, const std::string& key) {
  const size_t pos = text.find("\"" + key + "\"");
  return pos == std::string::npos ? 1 : line_at(text, pos);
}

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool parse_int(const std::string& token, long long& out) {
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end && !token.empty();
}

// The lines of an agents or tasks file that carry data: comment lines ('#') and blank lines
// are skipped; the first data line is the count.
struct DataLine {
  int line;
  std::string text;
};
std::vector<DataLine> data_lines(const std::string& text) {
  std::vector<DataLine> out;
  std::istringstream in(text);
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    out.push_back({no, t});
  }
  return out;
}

// The count line, then `count` entries are announced.
size_t read_count(const std::string& path, const std::vector<DataLine>& lines, const char* what) {
  if (lines.empty())
    throw Error(path, 1, std::string("empty file: expected the number of ") + what);
  long long n = 0;
  if (!parse_int(lines[0].text, n) || n < 0)
    throw Error(
        path, lines[0].line,
        fmt::format("expected the number of {} (an int >= 0), got '{}'", what, lines[0].text));
  if (size_t(n) != lines.size() - 1)
    throw Error(path, lines.back().line,
                fmt::format("the file announces {} {} but lists {}", n, what, lines.size() - 1));
  return size_t(n);
}

struct CellChecker {
  const Grid& grid;
  std::string path;
  int32_t component = -1;  // the agents' component once known

  int32_t cell(const std::string& token, int line, const char* what) const {
    long long c = 0;
    if (!parse_int(token, c))
      throw Error(path, line,
                  fmt::format("expected the {} cell as a linear index, got '{}'", what, token));
    if (c < 0 || c >= grid.size())
      throw Error(path, line,
                  fmt::format("{} cell {} is outside the {}x{} map (cells 0..{})", what, c,
                              grid.width(), grid.height(), grid.size() - 1));
    const int32_t id = int32_t(c);
    if (!grid.passable(id))
      throw Error(path, line,
                  fmt::format("{} cell {} (row {}, column {}) is blocked", what, c, grid.y(id),
                              grid.x(id)));
    if (component >= 0 && grid.component(id) != component)
      throw Error(path, line,
                  fmt::format("{} cell {} (row {}, column {}) cannot be reached from the agents' "
                              "starts",
                              what, c, grid.y(id), grid.x(id)));
    return id;
  }
};

}  // namespace

Grid load_lorr_map(const std::string& path, bool& had_emitters) {
  std::string text = read_text(path, "map file");
  // Rows start after the four header lines; header words hold no capital E.
  size_t pos = 0;
  for (int k = 0; k < 4 && pos != std::string::npos; ++k) {
    pos = text.find('\n', pos);
    if (pos != std::string::npos) ++pos;
  }
  had_emitters = false;
  if (pos != std::string::npos)
    for (size_t i = pos; i < text.size(); ++i)
      if (text[i] == 'E') {
        text[i] = '.';
        had_emitters = true;
      }
  std::istringstream in(text);
  return Grid::parse(in, path);
}

LifelongInstance load_lorr_problem(const std::string& json_path, int agents) {
  const std::string text = read_text(json_path, "problem file");
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(json_path, line_at(text, e.byte > 0 ? e.byte - 1 : 0),
                std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw Error(json_path, 1, "a problem file must be a JSON object");
  auto fail = [&](const std::string& key, const std::string& msg) -> Error {
    return Error(json_path, key_line(text, key), msg);
  };
  auto string_key = [&](const char* key) {
    if (!j.contains(key)) throw fail(key, fmt::format("missing key '{}' (a file name)", key));
    if (!j[key].is_string())
      throw fail(key,
                 fmt::format("'{}' expects a file name (a string), got {}", key, j[key].dump()));
    const fs::path p = fs::path(json_path).parent_path() / j[key].get<std::string>();
    return p.lexically_normal().string();
  };
  const std::string map_path = string_key("mapFile");
  const std::string agent_path = string_key("agentFile");
  const std::string task_path = string_key("taskFile");
  if (!j.contains("teamSize")) throw fail("teamSize", "missing key 'teamSize' (the agents)");
  if (!j["teamSize"].is_number_integer() || j["teamSize"].get<long long>() < 1 ||
      j["teamSize"].get<long long>() > 10000000)
    throw fail("teamSize",
               fmt::format("'teamSize' expects an int >= 1, got {}", j["teamSize"].dump()));
  const int team_size = int(j["teamSize"].get<long long>());
  double reveal_factor = 1.0;  // the start kit's default
  if (j.contains("numTasksReveal")) {
    if (!j["numTasksReveal"].is_number() || !(j["numTasksReveal"].get<double>() > 0))
      throw fail("numTasksReveal", fmt::format("'numTasksReveal' expects a number > 0, got {}",
                                               j["numTasksReveal"].dump()));
    reveal_factor = j["numTasksReveal"].get<double>();
  }

  LifelongInstance inst;
  inst.source = json_path;
  inst.map_path = map_path;
  bool emitters = false;
  inst.grid = std::make_shared<const Grid>(load_lorr_map(map_path, emitters));
  const Grid& g = *inst.grid;
  const int team = agents > 0 ? agents : team_size;

  // Agents: the first `team` starts of the file.
  CellChecker check{g, agent_path};
  {
    const auto lines = data_lines(read_text(agent_path, "agents file"));
    const size_t count = read_count(agent_path, lines, "agents");
    if (size_t(team) > count) {
      if (agents > 0)
        throw Error(agent_path, lines[0].line,
                    fmt::format("{} agents requested, but the file lists {}", team, count));
      throw fail("teamSize", fmt::format("'teamSize' is {}, but {} lists only {} agents", team_size,
                                         agent_path, count));
    }
    std::vector<int> owner(size_t(g.size()), -1);
    for (int a = 0; a < team; ++a) {
      const DataLine& l = lines[size_t(a) + 1];
      const int32_t s = check.cell(l.text, l.line, "start");
      if (const int o = owner[size_t(s)]; o >= 0)
        throw Error(agent_path, l.line,
                    fmt::format("agent {} starts on cell {}, as agent {} does (line {})", a, s, o,
                                lines[size_t(o) + 1].line));
      owner[size_t(s)] = a;
      if (a == 0) check.component = g.component(s);
      inst.starts.push_back(s);
    }
  }
  // Tasks: every line, errands comma-separated.
  {
    CellChecker tasks_check{g, task_path, check.component};
    const auto lines = data_lines(read_text(task_path, "tasks file"));
    const size_t count = read_count(task_path, lines, "tasks");
    if (count == 0) throw Error(task_path, lines[0].line, "the file lists no tasks");
    std::vector<int32_t> errands;
    for (size_t k = 1; k < lines.size(); ++k) {
      errands.clear();
      std::string token;
      std::istringstream in(lines[k].text);
      while (std::getline(in, token, ','))
        errands.push_back(tasks_check.cell(trim(token), lines[k].line, "errand"));
      if (!lines[k].text.empty() && lines[k].text.back() == ',')
        throw Error(task_path, lines[k].line, "a task line ends with ',' (an empty errand)");
      inst.add_task(errands);
    }
  }
  const float product = float(reveal_factor) * float(team);  // as the start kit computes it
  inst.reveal = int(product);
  if (inst.reveal < 1)
    throw fail("numTasksReveal", fmt::format("numTasksReveal x agents = {} x {} reveals no task",
                                             reveal_factor, team));

  // What the model does not simulate, said once per run.
  const int counter = j.contains("agentCounter") && j["agentCounter"].is_number_integer()
                          ? int(j["agentCounter"].get<long long>())
                          : 10;
  inst.notes.push_back(fmt::format(
      "action model: the start kit's rotation model (orientations; forward and turn actions of "
      "agentCounter={} ticks each) is not simulated: agents wait or move to a 4-neighbour, one "
      "cell per step",
      counter));
  if (j.contains("delayConfig")) {
    const Json& d = j["delayConfig"];
    std::string what = d.is_object() ? "" : d.dump();
    if (d.is_object())
      for (const char* k : {"eventModel", "pDelay", "minDelay", "maxDelay", "durationModel"})
        if (d.contains(k))
          what += fmt::format("{}{}={}", what.empty() ? "" : ", ", k,
                              d[k].is_string() ? d[k].get<std::string>() : d[k].dump());
    inst.notes.push_back(
        fmt::format("delays: delayConfig ({}) is not simulated: no agent is ever delayed", what));
  }
  if (j.contains("agentSize") && !(j["agentSize"].is_number() && j["agentSize"] == 1.0))
    inst.notes.push_back(fmt::format(
        "agentSize={} is not modelled: agents collide on cells (vertex and swap conflicts)",
        j["agentSize"].dump()));
  if (emitters) inst.notes.push_back("map: 'E' (emitter) cells are read as free cells");
  if (j.contains("version") && j["version"] != "2026 LoRR")
    inst.notes.push_back(
        fmt::format("version {} read as the 2026 LoRR format", j["version"].dump()));
  static const std::set<std::string> known = {"mapFile",      "agentFile",      "teamSize",
                                              "taskFile",     "numTasksReveal", "version",
                                              "agentCounter", "agentSize",      "delayConfig"};
  for (const auto& [k, v] : j.items())
    if (!known.count(k))
      inst.notes.push_back(fmt::format("key '{}' is not read (unknown to us)", k));
  if (agents > 0 && agents != team_size)
    inst.notes.push_back(
        fmt::format("agents: the first {} of the agents file (teamSize {})", agents, team_size));
  return inst;
}

LifelongInstance generate_lifelong(std::shared_ptr<const Grid> grid, const std::string& map_path,
                                   const LifelongGeneratorSpec& spec) {
  const Grid& g = *grid;
  if (spec.agents < 1)
    throw Error(fmt::format("lifelong generator: agents must be >= 1, got {}", spec.agents));
  if (spec.errands < 1)
    throw Error(
        fmt::format("lifelong generator: errands per task must be >= 1, got {}", spec.errands));
  if (spec.tasks < 0)
    throw Error(fmt::format("lifelong generator: tasks must be >= 0, got {}", spec.tasks));
  if (!(spec.reveal > 0) || !std::isfinite(spec.reveal))
    throw Error(
        fmt::format("lifelong generator: reveal must be a number > 0, got {}", spec.reveal));
  std::vector<int32_t> cells;
  for (int32_t c = 0; c < g.size(); ++c)
    if (g.passable(c) && g.component(c) == g.largest_component()) cells.push_back(c);
  if (int64_t(cells.size()) < spec.agents)
    throw Error(
        fmt::format("{}: {} agents do not fit: the largest connected component has {} "
                    "cells",
                    map_path, spec.agents, cells.size()));
  LifelongInstance inst;
  inst.grid = grid;
  inst.map_path = map_path;
  SplitMix64 rng(counter_hash(spec.seed, 0, 0, RngPurpose::generator, 0x11fe));
  // Starts: the first `agents` cells of a partial Fisher-Yates shuffle.
  std::vector<int32_t> pool = cells;
  for (int a = 0; a < spec.agents; ++a) {
    const size_t k = size_t(a) + size_t(rng.below(uint64_t(pool.size() - size_t(a))));
    std::swap(pool[size_t(a)], pool[k]);
    inst.starts.push_back(pool[size_t(a)]);
  }
  const int tasks = spec.tasks > 0 ? spec.tasks : 10 * spec.agents;
  std::vector<int32_t> errands(size_t(spec.errands));
  for (int k = 0; k < tasks; ++k) {
    for (auto& e : errands) e = cells[size_t(rng.below(uint64_t(cells.size())))];
    inst.add_task(errands);
  }
  inst.reveal = std::max(1, int(std::floor(spec.reveal * double(spec.agents))));
  inst.source =
      fmt::format("generated: map={} agents={} tasks_seed={} tasks={} errands={} reveal={}",
                  fs::path(map_path).filename().string(), spec.agents, spec.seed, tasks,
                  spec.errands, spec.reveal);
  inst.validate();
  return inst;
}

}  // namespace mapfbench
