// Writer and reader of the LaCAM result format.
#include "mapfbench/harness/lacam_format.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>

#include "mapfbench/error.hpp"
#include "mapfbench/line_reader.hpp"
#include "mapfbench/metrics.hpp"
#include "mapfbench/param_range.hpp"

namespace mapfbench {

namespace {

void write_config(std::ostream& out, const Grid& g, const Config& c) {
  for (int32_t v : c) out << '(' << g.x(v) << ',' << g.y(v) << "),";
}

std::string trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// Parses "(x,y),(x,y)," into cells; returns false on any malformed tuple.
bool parse_config(const std::string& s, const Grid& g, Config& out, std::string& why) {
  out.clear();
  size_t i = 0;
  while (i < s.size()) {
    if (s[i] == ' ' || s[i] == '\t') {
      ++i;
      continue;
    }
    if (s[i] != '(') {
      why = fmt::format("expected '(' at column {}", i + 1);
      return false;
    }
    const size_t close = s.find(')', i);
    if (close == std::string::npos) {
      why = "unterminated '('";
      return false;
    }
    const std::string inner = s.substr(i + 1, close - i - 1);
    const size_t comma = inner.find(',');
    // Coordinates as ints, never truncated: (4294967296,0) is outside every map, not (0,0).
    const auto x = comma == std::string::npos
                       ? ParsedNumber<int>{0, "no comma"}
                       : parse_number<int>(trimmed(inner.substr(0, comma)), {});
    const auto y = comma == std::string::npos
                       ? ParsedNumber<int>{0, "no comma"}
                       : parse_number<int>(trimmed(inner.substr(comma + 1)), {});
    if (!x.error.empty() || !y.error.empty()) {
      why = "malformed tuple '(" + inner + ")'";
      return false;
    }
    if (!g.inside(x.value, y.value)) {
      why = fmt::format("cell ({},{}) is outside the {}x{} map", x.value, y.value, g.width(),
                        g.height());
      return false;
    }
    out.push_back(g.id(x.value, y.value));
    i = close + 1;
    if (i < s.size() && s[i] == ',') ++i;
  }
  return true;
}

// "T:a(x,y),b(x,y)," (a goal_changes line) appended to `out`, in agent order as written.
bool parse_goal_changes(const std::string& s, const Grid& g, std::vector<GoalChange>& out,
                        std::string& why) {
  const size_t colon = s.find(':');
  const auto t = parse_number<int>(trimmed(s.substr(0, colon)), at_least(0));
  if (colon == std::string::npos || !t.error.empty()) {
    why = "goal_changes: expected 'T:agent(x,y),...' with T a timestep >= 0";
    return false;
  }
  size_t i = colon + 1;
  Config cell;
  while (i < s.size()) {
    if (s[i] == ' ' || s[i] == '\t' || s[i] == ',') {
      ++i;
      continue;
    }
    const size_t open = s.find('(', i), close = s.find(')', i);
    const auto agent = parse_number<int>(
        trimmed(s.substr(i, open == std::string::npos ? std::string::npos : open - i)),
        at_least(0));
    if (open == std::string::npos || close == std::string::npos || !agent.error.empty()) {
      why = fmt::format("goal_changes: expected 'agent(x,y)' at column {}", i + 1 + 13);
      return false;
    }
    if (!parse_config(s.substr(open, close - open + 1), g, cell, why)) {
      why = "goal_changes: " + why;
      return false;
    }
    out.push_back({t.value, agent.value, cell[0]});
    i = close + 1;
  }
  return true;
}

// "12:(..." : a timestep, a colon, and the first tuple.
bool starts_with_timestep(const std::string& line) {
  size_t i = line.find_first_not_of(" \t");
  const size_t digits = i;
  while (i < line.size() && line[i] >= '0' && line[i] <= '9') ++i;
  return i != std::string::npos && i > digits && i < line.size() && line[i] == ':';
}

// A number in any spelling (so the message can say "out of range" rather than "not a number").
bool looks_numeric(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// A solution line holds a tuple per agent; this bounds one line, not the file.
constexpr size_t kMaxLine = size_t(1) << 27;

}  // namespace

LacamResult make_lacam_result(const Instance& instance, const Solution& solution,
                              const std::string& solver, double comp_time_ms, uint64_t seed) {
  LacamResult r;
  r.agents = instance.num_agents();
  r.map_file = std::filesystem::path(instance.map_path).filename().string();
  r.solver = solver;
  r.comp_time_ms = comp_time_ms;
  r.seed = seed;
  r.starts = instance.starts;
  r.goals = instance.goals;
  r.solution = solution;
  DistanceTable dist(*instance.grid, instance.goals);
  Metrics m;
  compute_lower_bounds(instance, dist, m);
  r.soc_lb = m.soc_lb;
  r.makespan_lb = m.makespan_lb;
  r.solved = !solution.empty() && solution.back() == instance.goals;
  if (r.solved) {
    for (int c : agent_costs(instance, solution)) {
      r.soc += c;
      r.makespan = std::max(r.makespan, c);
    }
  }
  return r;
}

void write_lacam(std::ostream& out, const Grid& grid, const LacamResult& r) {
  out << "agents=" << r.agents << "\n";
  out << "map_file=" << r.map_file << "\n";
  out << "solver=" << r.solver << "\n";
  out << "solved=" << (r.solved ? 1 : 0) << "\n";
  out << "soc=" << r.soc << "\n";
  out << "soc_lb=" << r.soc_lb << "\n";
  out << "makespan=" << r.makespan << "\n";
  out << "makespan_lb=" << r.makespan_lb << "\n";
  out << "comp_time=" << static_cast<int64_t>(r.comp_time_ms) << "\n";
  out << "seed=" << r.seed << "\n";
  out << "starts=";
  write_config(out, grid, r.starts);
  out << "\ngoals=";
  write_config(out, grid, r.goals);
  out << "\n";
  for (size_t i = 0; i < r.goal_changes.size();) {
    const int t = r.goal_changes[i].t;
    out << "goal_changes=" << t << ':';
    for (; i < r.goal_changes.size() && r.goal_changes[i].t == t; ++i) {
      const int32_t c = r.goal_changes[i].cell;
      out << r.goal_changes[i].agent << '(' << grid.x(c) << ',' << grid.y(c) << "),";
    }
    out << '\n';
  }
  out << "solution=\n";
  for (size_t t = 0; t < r.solution.size(); ++t) {
    out << t << ':';
    write_config(out, grid, r.solution[t]);
    out << '\n';
  }
}

void save_lacam(const std::string& path, const Grid& grid, const LacamResult& result) {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot write solution file");
  write_lacam(out, grid, result);
  if (!out) throw Error(path + ": write failed");
}

LacamResult read_lacam(std::istream& in, const Grid& grid, const std::string& source) {
  LacamResult r;
  std::string line, why;
  LineReader lines(in, source, kMaxLine);
  bool in_solution = false, seen_key = false;
  // Every number within its range: an out-of-range value is an error, never a wrapped one.
  auto number = [&]<class T>(const std::string& v, const std::string& key,
                             const ParamRange<T>& range) {
    const ParsedNumber<T> n = parse_number<T>(trimmed(v), range);
    if (n.error.empty()) return n.value;
    if (!looks_numeric(trimmed(v)))
      throw Error(source, lines.line_number(),
                  "bad value '" + v + "' for " + key + " (expected a number)");
    throw Error(source, lines.line_number(), key + ": " + n.error);
  };
  while (lines.next(line)) {
    if (line.empty()) continue;
    // mapf-visualizer also reads bare solutions: "t:(x,y),..." lines from the first line on.
    if (!in_solution && !seen_key && starts_with_timestep(line)) {
      in_solution = true;
      r.has_header = false;
    }
    if (in_solution) {
      const size_t colon = line.find(':');
      if (colon == std::string::npos)
        throw Error(source, lines.line_number(),
                    "expected 't:(x,y),...' in the solution, got '" + line + "'");
      const int64_t t = number(line.substr(0, colon), "the timestep", at_least<int64_t>(0));
      if (t != static_cast<int64_t>(r.solution.size()))
        throw Error(source, lines.line_number(),
                    fmt::format("timestep {} out of order (expected {})", t, r.solution.size()));
      Config c;
      if (!parse_config(line.substr(colon + 1), grid, c, why))
        throw Error(source, lines.line_number(), why);
      r.solution.push_back(std::move(c));
      continue;
    }
    const size_t eq = line.find('=');
    if (eq == std::string::npos)
      throw Error(source, lines.line_number(), "expected key=value, got '" + line + "'");
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    seen_key = true;
    if (key == "agents")
      r.agents = number(value, key, at_least(0));
    else if (key == "map_file")
      r.map_file = value;
    else if (key == "solver")
      r.solver = value;
    else if (key == "solved")
      r.solved = number(value, key, ParamRange<int64_t>()) != 0;
    else if (key == "soc")
      r.soc = number(value, key, at_least<int64_t>(0));
    else if (key == "soc_lb")
      r.soc_lb = number(value, key, at_least<int64_t>(0));
    else if (key == "makespan")
      r.makespan = number(value, key, at_least(0));
    else if (key == "makespan_lb")
      r.makespan_lb = number(value, key, at_least(0));
    else if (key == "comp_time")
      r.comp_time_ms = number(value, key, at_least(0.0));
    else if (key == "seed")
      r.seed = number(value, key, ParamRange<uint64_t>());
    else if (key == "starts" || key == "goals") {
      Config& c = key == "starts" ? r.starts : r.goals;
      if (!parse_config(value, grid, c, why)) throw Error(source, lines.line_number(), why);
    } else if (key == "solution") {
      in_solution = true;
    } else if (key == "lifelong") {
      r.lifelong = number(value, key, ParamRange<int64_t>()) != 0;
    } else if (key == "goal_changes") {
      const size_t before = r.goal_changes.size();
      if (!parse_goal_changes(value, grid, r.goal_changes, why))
        throw Error(source, lines.line_number(), why);
      for (size_t i = before; i < r.goal_changes.size(); ++i) {
        const GoalChange& c = r.goal_changes[i];
        if (before > 0 && c.t <= r.goal_changes[before - 1].t)
          throw Error(source, lines.line_number(),
                      fmt::format("goal_changes: timestep {} after timestep {} (one line per "
                                  "timestep, in time order)",
                                  c.t, r.goal_changes[before - 1].t));
        if (r.agents > 0 && c.agent >= r.agents)
          throw Error(source, lines.line_number(),
                      fmt::format("goal_changes: agent {} of {} agents", c.agent, r.agents));
      }
    }
    // Other keys (LaCAM3 writes a few more, e.g. checkpoints) are informational: skipped.
  }
  if (!in_solution)
    throw Error(source, lines.line_number() + 1,
                "no 'solution=' section (nor headerless 't:(x,y),...' lines from the first line)");
  return r;
}

LacamResult load_lacam(const std::string& path, const Grid& grid) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open solution file");
  return read_lacam(in, grid, path);
}

}  // namespace mapfbench
