// Writer and reader of the LaCAM result format.
#include "mapfbench/harness/lacam_format.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>

#include "mapfbench/error.hpp"
#include "mapfbench/metrics.hpp"

namespace mapfbench {

namespace {

void write_config(std::ostream& out, const Grid& g, const Config& c) {
  for (int32_t v : c) out << '(' << g.x(v) << ',' << g.y(v) << "),";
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
    int x = 0, y = 0;
    try {
      size_t p1 = 0, p2 = 0;
      if (comma == std::string::npos) throw std::invalid_argument("no comma");
      x = std::stoi(inner.substr(0, comma), &p1);
      y = std::stoi(inner.substr(comma + 1), &p2);
      if (p1 != comma || p2 != inner.size() - comma - 1) throw std::invalid_argument("junk");
    } catch (const std::exception&) {
      why = "malformed tuple '(" + inner + ")'";
      return false;
    }
    if (!g.inside(x, y)) {
      why = fmt::format("cell ({},{}) is outside the {}x{} map", x, y, g.width(), g.height());
      return false;
    }
    out.push_back(g.id(x, y));
    i = close + 1;
    if (i < s.size() && s[i] == ',') ++i;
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
  out << "\nsolution=\n";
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
  int line_no = 0;
  bool in_solution = false, seen_key = false;
  auto to_i64 = [&](const std::string& v, const std::string& key) {
    try {
      size_t pos = 0;
      const long long x = std::stoll(v, &pos);
      if (pos != v.size()) throw std::invalid_argument("junk");
      return x;
    } catch (const std::exception&) {
      throw Error(source, line_no, "bad value '" + v + "' for " + key + " (expected a number)");
    }
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    // mapf-visualizer also reads bare solutions: "t:(x,y),..." lines from the first line on.
    if (!in_solution && !seen_key && starts_with_timestep(line)) {
      in_solution = true;
      r.has_header = false;
    }
    if (in_solution) {
      const size_t colon = line.find(':');
      if (colon == std::string::npos)
        throw Error(source, line_no, "expected 't:(x,y),...' in the solution, got '" + line + "'");
      const long long t = to_i64(line.substr(0, colon), "the timestep");
      if (t != static_cast<long long>(r.solution.size()))
        throw Error(source, line_no,
                    fmt::format("timestep {} out of order (expected {})", t, r.solution.size()));
      Config c;
      if (!parse_config(line.substr(colon + 1), grid, c, why)) throw Error(source, line_no, why);
      r.solution.push_back(std::move(c));
      continue;
    }
    const size_t eq = line.find('=');
    if (eq == std::string::npos)
      throw Error(source, line_no, "expected key=value, got '" + line + "'");
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    seen_key = true;
    if (key == "agents")
      r.agents = int(to_i64(value, key));
    else if (key == "map_file")
      r.map_file = value;
    else if (key == "solver")
      r.solver = value;
    else if (key == "solved")
      r.solved = to_i64(value, key) != 0;
    else if (key == "soc")
      r.soc = to_i64(value, key);
    else if (key == "soc_lb")
      r.soc_lb = to_i64(value, key);
    else if (key == "makespan")
      r.makespan = int(to_i64(value, key));
    else if (key == "makespan_lb")
      r.makespan_lb = int(to_i64(value, key));
    else if (key == "comp_time")
      r.comp_time_ms = double(to_i64(value, key));
    else if (key == "seed")
      r.seed = static_cast<uint64_t>(to_i64(value, key));
    else if (key == "starts" || key == "goals") {
      Config& c = key == "starts" ? r.starts : r.goals;
      if (!parse_config(value, grid, c, why)) throw Error(source, line_no, why);
    } else if (key == "solution") {
      in_solution = true;
    }
    // Other keys (LaCAM3 writes a few more, e.g. checkpoints) are informational: skipped.
  }
  if (!in_solution)
    throw Error(source, line_no + 1,
                "no 'solution=' section (nor headerless 't:(x,y),...' lines from the first line)");
  return r;
}

LacamResult load_lacam(const std::string& path, const Grid& grid) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open solution file");
  return read_lacam(in, grid, path);
}

}  // namespace mapfbench
