// Generated maps and scenarios of a sweep, written deterministically under the output folder.
#include "mapfbench/harness/sweep_assets.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/generators.hpp"
#include "mapfbench/harness/sweep_snapshot.hpp"

namespace mapfbench {

namespace fs = std::filesystem;

namespace {

// Writes `text` unless the file already holds exactly it; other bytes mean the generator or the
// config changed under existing results, which must not pass silently.
bool put(const fs::path& path, const std::string& text, const std::string& where) {
  std::error_code ec;
  if (fs::exists(path, ec)) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    if (ss.str() == text) return false;
    throw Error(where + ": " + path.string() +
                " exists with different content than this config generates (the config or the "
                "generator changed); use a new --out or delete the file");
  }
  fs::create_directories(path.parent_path(), ec);
  write_file_atomically(path.string(), text);
  return true;
}

}  // namespace

int materialize_sweep_assets(const SweepConfig& cfg, const std::string& out_dir) {
  int written = 0;
  for (const auto& m : cfg.maps) {
    bool any_generated = m.generate.has_value();
    for (const auto& s : m.scenarios) any_generated = any_generated || s.generated;
    if (!any_generated) continue;
    Grid grid;
    if (m.generate) {
      const auto& g = *m.generate;
      grid = g.kind == "warehouse"
                 ? generate_warehouse_map(g.warehouse)
                 : generate_random_map(g.width, g.height, g.obstacle_ratio, g.seed);
      std::ostringstream text;
      grid.write(text);
      written += put(fs::path(out_dir) / m.path, text.str(), m.where);
    } else {
      grid = Grid::load(m.path);
    }
    for (const auto& s : m.scenarios) {
      if (!s.generated) continue;
      const Scenario scen = generate_random_scenario(grid, s.agents, s.seed, m.name + ".map");
      std::ostringstream text;
      scen.write(text);
      written += put(fs::path(out_dir) / s.path, text.str(), m.where);
    }
  }
  return written;
}

}  // namespace mapfbench
