// MovingAI map parsing and the precomputed adjacency of a Grid.
#include "mapfbench/grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>

#include "mapfbench/error.hpp"
#include "mapfbench/line_reader.hpp"
#include "mapfbench/param_range.hpp"

namespace mapfbench {

namespace {

bool passable_char(char c) { return c == '.' || c == 'G' || c == 'S'; }
bool blocked_char(char c) { return c == '@' || c == 'O' || c == 'T' || c == 'W'; }

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// Header lines are a keyword and a number; anything longer is not a MovingAI header.
constexpr size_t kMaxHeaderLine = 4096;
// Reserved up front at most (the rest grows with the rows actually read).
constexpr size_t kReserveCells = size_t(1) << 22;

std::vector<std::string> split_ws(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream ss(line);
  std::string f;
  while (ss >> f) out.push_back(f);
  return out;
}

// A cell character as a message shows it: 'x', or its code when it would not print.
std::string printable(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string("'") + c + "'";
  return fmt::format("0x{:02x}", unsigned(u));
}

}  // namespace

Grid::Grid(int width, int height, std::vector<uint8_t> cells, std::string name)
    : width_(width), height_(height), name_(std::move(name)), passable_(std::move(cells)) {
  if (width <= 0 || height <= 0 || int64_t(width) * int64_t(height) > kMaxCells ||
      passable_.size() != size_t(width) * size_t(height))
    throw Error("grid: size " + std::to_string(width) + "x" + std::to_string(height) +
                " does not match its " + std::to_string(passable_.size()) + " cells");
  const int32_t n = size();
  offsets_.assign(size_t(n) + 1, 0);
  passable_index_.assign(size_t(n), -1);
  adjacency_.reserve(size_t(n) * 4);
  for (int32_t c = 0; c < n; ++c) {
    offsets_[size_t(c)] = int32_t(adjacency_.size());
    if (!passable(c)) continue;
    passable_index_[size_t(c)] = num_passable_++;
    const int cx = x(c), cy = y(c);
    // Fixed order (up, left, right, down) so every tie-break downstream is reproducible.
    const int dx[4] = {0, -1, 1, 0};
    const int dy[4] = {-1, 0, 0, 1};
    for (int k = 0; k < 4; ++k) {
      const int nx = cx + dx[k], ny = cy + dy[k];
      if (inside(nx, ny) && passable(id(nx, ny))) adjacency_.push_back(id(nx, ny));
    }
  }
  offsets_[size_t(n)] = int32_t(adjacency_.size());

  component_.assign(size_t(n), -1);
  std::vector<int32_t> queue;
  queue.reserve(size_t(n));
  int32_t label = 0, best_size = 0;
  for (int32_t s = 0; s < n; ++s) {
    if (!passable(s) || component_[size_t(s)] >= 0) continue;
    queue.clear();
    queue.push_back(s);
    component_[size_t(s)] = label;
    for (size_t h = 0; h < queue.size(); ++h)
      for (int32_t v : neighbors(queue[h]))
        if (component_[size_t(v)] < 0) {
          component_[size_t(v)] = label;
          queue.push_back(v);
        }
    if (int32_t(queue.size()) > best_size) {
      best_size = int32_t(queue.size());
      largest_component_ = label;
    }
    ++label;
  }
}

bool Grid::adjacent(int32_t a, int32_t b) const {
  const auto nb = neighbors(a);
  return std::find(nb.begin(), nb.end(), b) != nb.end();
}

Grid Grid::parse(std::istream& in, const std::string& source) {
  // Header lines are short; rows are bounded by the width once it is known.
  LineReader lines(in, source, kMaxHeaderLine);
  std::string line;
  auto next_line = [&](const char* what) {
    if (!lines.next(line))
      throw Error(source, lines.line_number() + 1,
                  std::string("unexpected end of file, expected ") + what);
  };
  auto header_value = [&](const char* key) {
    next_line(key);
    const auto f = split_ws(line);
    if (f.size() != 2 || f[0] != key || !parse_number<int64_t>(f[1], at_least(1)).error.empty())
      throw Error(source, lines.line_number(),
                  std::string("garbled header: expected '") + key + " <positive integer>', got '" +
                      line + "'");
    return parse_number<int64_t>(f[1], at_least(1)).value;
  };

  next_line("'type octile'");
  {
    const auto f = split_ws(line);
    if (f.size() != 2 || f[0] != "type")
      throw Error(source, lines.line_number(),
                  "garbled header: expected 'type octile', got '" + line + "'");
  }
  const int64_t h = header_value("height");
  const int64_t w = header_value("width");
  // Checked before a single cell is stored: a header may claim any size, the rows decide.
  if (w > kMaxCells || h > kMaxCells || w * h > kMaxCells)
    throw Error(source, lines.line_number(),
                fmt::format("map is {} x {}{} cells; at most {} cells are supported", w, h,
                            w > kMaxCells || h > kMaxCells ? "" : " = " + std::to_string(w * h),
                            kMaxCells));
  const int width = int(w), height = int(h);
  next_line("'map'");
  if (line != "map")
    throw Error(source, lines.line_number(), "garbled header: expected 'map', got '" + line + "'");

  // Cells are stored row by row as the rows arrive, so memory follows the input, not the header.
  std::vector<uint8_t> cells;
  for (int y = 0; y < height; ++y) {
    lines.set_limit(size_t(width), "row " + std::to_string(y) + " has more than " +
                                       std::to_string(width) + " cells, header says width " +
                                       std::to_string(width));
    if (!lines.next(line))
      throw Error(
          source, lines.line_number() + 1,
          "map has " + std::to_string(y) + " rows, header says height " + std::to_string(height));
    if (int(line.size()) != width)
      throw Error(source, lines.line_number(),
                  "row " + std::to_string(y) + " has " + std::to_string(line.size()) +
                      " cells, header says width " + std::to_string(width));
    if (cells.empty()) cells.reserve(std::min<size_t>(size_t(w * h), kReserveCells));
    for (int x = 0; x < width; ++x) {
      const char c = line[size_t(x)];
      if (passable_char(c)) {
        cells.push_back(1);
      } else if (blocked_char(c)) {
        cells.push_back(0);
      } else {
        throw Error(source, lines.line_number(),
                    std::string("unknown cell character ") + printable(c) + " at column " +
                        std::to_string(x));
      }
    }
  }
  // Anything after the rows must be blank; a long trailing line is still bounded.
  lines.set_limit(kMaxHeaderLine + size_t(width),
                  "extra row after the " + std::to_string(height) + " rows the header announces");
  while (lines.next(line))
    if (line.find_first_not_of(" \t") != std::string::npos)
      throw Error(source, lines.line_number(),
                  "extra row after the " + std::to_string(height) + " rows the header announces");
  return Grid(width, height, std::move(cells), stem(source));
}

Grid Grid::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open map file");
  return parse(in, path);
}

void Grid::write(std::ostream& out) const {
  out << "type octile\nheight " << height_ << "\nwidth " << width_ << "\nmap\n";
  std::string row(size_t(width_), '.');
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) row[size_t(x)] = passable(id(x, y)) ? '.' : '@';
    out << row << '\n';
  }
}

void Grid::save(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot write map file");
  write(out);
  if (!out) throw Error(path + ": write failed");
}

}  // namespace mapfbench
