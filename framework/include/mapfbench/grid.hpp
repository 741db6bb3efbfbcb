// A 4-connected MovingAI grid. Cells are int32 ids (y * width + x); the passable neighbours of
// every cell are precomputed into one flat array so hot loops never branch on the border.
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

namespace mapfbench {

class Grid {
 public:
  // The largest map (width x height) a Grid holds: cell ids stay far inside int32, and a map of
  // this size needs a few GB with its adjacency. MovingAI's largest maps are near 10^6 cells.
  static constexpr int64_t kMaxCells = 100'000'000;

  Grid() = default;
  // rows[y][x]; '.', 'G', 'S' are passable, '@', 'O', 'T', 'W' blocked.
  Grid(int width, int height, std::vector<uint8_t> cells, std::string name = "");

  // Parses a MovingAI .map (any line ending, an optional UTF-8 byte order mark); errors name
  // `source` and the line. The header's size is checked against kMaxCells and against the rows
  // before any cell is stored.
  static Grid parse(std::istream& in, const std::string& source);
  static Grid load(const std::string& path);
  void write(std::ostream& out) const;
  void save(const std::string& path) const;

  int width() const { return width_; }
  int height() const { return height_; }
  int32_t size() const { return static_cast<int32_t>(passable_.size()); }
  const std::string& name() const { return name_; }  // map file basename, e.g. "random-32-32-10"

  int32_t id(int x, int y) const { return y * width_ + x; }
  int x(int32_t cell) const { return cell % width_; }
  int y(int32_t cell) const { return cell / width_; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool passable(int32_t cell) const { return passable_[static_cast<size_t>(cell)] != 0; }
  int32_t num_passable() const { return num_passable_; }
  // Dense numbering of the passable cells, 0 .. num_passable() - 1 in cell order (-1 for a
  // blocked cell): per-cell tables of sparse maps index by it (orz900d: 10 % of its cells pass).
  int32_t passable_index(int32_t cell) const { return passable_index_[static_cast<size_t>(cell)]; }
  const int32_t* passable_index_data() const { return passable_index_.data(); }

  // Passable 4-neighbours of `cell` (order: up, left, right, down, skipping blocked ones).
  std::span<const int32_t> neighbors(int32_t cell) const {
    const auto c = static_cast<size_t>(cell);
    return {adjacency_.data() + offsets_[c], adjacency_.data() + offsets_[c + 1]};
  }
  bool adjacent(int32_t a, int32_t b) const;

  // Connected-component label per cell (-1 for blocked), computed once on construction.
  int32_t component(int32_t cell) const { return component_[static_cast<size_t>(cell)]; }
  int32_t largest_component() const { return largest_component_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::string name_;
  std::vector<uint8_t> passable_;
  std::vector<int32_t> offsets_;
  std::vector<int32_t> adjacency_;
  std::vector<int32_t> component_;
  std::vector<int32_t> passable_index_;
  int32_t num_passable_ = 0;
  int32_t largest_component_ = -1;
};

}  // namespace mapfbench
