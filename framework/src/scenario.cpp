// MovingAI scenario parsing and writing.
#include "mapfbench/scenario.hpp"

#include <fmt/format.h>

#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <tuple>

#include "mapfbench/error.hpp"
#include "mapfbench/line_reader.hpp"
#include "mapfbench/param_range.hpp"

namespace mapfbench {

namespace {

std::vector<std::string> split_fields(const std::string& line) {
  // MovingAI files use tabs; tolerate runs of spaces too. Map names never contain whitespace.
  std::vector<std::string> out;
  std::istringstream ss(line);
  std::string f;
  while (ss >> f) out.push_back(f);
  return out;
}

// A line is nine short fields; anything this long is not a scenario line.
constexpr size_t kMaxLine = size_t(1) << 16;

bool is_whole_number(const std::string& s) {
  const size_t digits = !s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0;
  return s.size() > digits && s.find_first_not_of("0123456789", digits) == std::string::npos;
}

// A field as an int in `range`: a non-number and an out-of-range number are told apart, and a
// number is never truncated (4294967296 is not 0).
int to_int(const std::string& s, const std::string& source, int line, const char* what,
           const ParamRange<int>& range) {
  if (!is_whole_number(s))
    throw Error(source, line, std::string("bad ") + what + " '" + s + "' (expected an integer)");
  const ParsedNumber<int> n = parse_number<int>(s, range);
  if (!n.error.empty())
    throw Error(source, line,
                fmt::format("{} {} is out of range ({})", what, s,
                            n.error.substr(0, n.error.rfind(", got"))));
  return n.value;
}

}  // namespace

Scenario Scenario::parse(std::istream& in, const std::string& source) {
  Scenario scen;
  scen.source = source;
  LineReader lines(in, source, kMaxLine);
  std::string line;
  if (!lines.next(line)) throw Error(source, 1, "empty scenario file, expected 'version 1'");
  {
    auto f = split_fields(line);
    if (f.size() != 2 || f[0] != "version")
      throw Error(source, 1, "garbled header: expected 'version 1', got '" + line + "'");
  }
  while (lines.next(line)) {
    const int line_no = lines.line_number();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const auto f = split_fields(line);
    if (f.size() < 9)
      throw Error(source, line_no,
                  "scenario line has " + std::to_string(f.size()) +
                      " fields, expected 9 (bucket map width height sx sy gx gy optimal)");
    ScenarioEntry e;
    e.line = line_no;
    e.bucket = to_int(f[0], source, line_no, "bucket", at_least(0));
    e.map = f[1];
    e.width = to_int(f[2], source, line_no, "width", at_least(1));
    e.height = to_int(f[3], source, line_no, "height", at_least(1));
    e.sx = to_int(f[4], source, line_no, "start x", at_least(0));
    e.sy = to_int(f[5], source, line_no, "start y", at_least(0));
    e.gx = to_int(f[6], source, line_no, "goal x", at_least(0));
    e.gy = to_int(f[7], source, line_no, "goal y", at_least(0));
    for (const auto& [what, x, y] :
         {std::tuple{"start", e.sx, e.sy}, std::tuple{"goal", e.gx, e.gy}})
      if (x >= e.width || y >= e.height)
        throw Error(source, line_no,
                    fmt::format("{} ({},{}) is outside the {}x{} map this line names", what, x, y,
                                e.width, e.height));
    const ParsedNumber<double> opt = parse_number<double>(f[8], at_least(0.0));
    if (!opt.error.empty())
      throw Error(source, line_no, "bad optimal length '" + f[8] + "' (expected a number)");
    e.optimal = opt.value;
    scen.entries.push_back(std::move(e));
  }
  return scen;
}

Scenario Scenario::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open scenario file");
  return parse(in, path);
}

void Scenario::write(std::ostream& out) const {
  // MovingAI prints the optimal length with exactly 8 decimals ("13.65685425"); matching it
  // makes a parsed benchmark file write back byte for byte.
  out << "version 1\n";
  for (const auto& e : entries)
    out << fmt::format("{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{:.8f}\n", e.bucket, e.map, e.width,
                       e.height, e.sx, e.sy, e.gx, e.gy, e.optimal);
}

void Scenario::save(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot write scenario file");
  write(out);
  if (!out) throw Error(path + ": write failed");
}

}  // namespace mapfbench
