// `mapfbench generate`: MovingAI-format maps (warehouse, random) and random scenarios, so the
// demo and the tests need no download.
#include <filesystem>
#include <iostream>
#include <optional>

#include "apps/commands/command.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/harness/generators.hpp"

namespace mapfbench::cli {
namespace {

struct WarehouseOptions {
  std::string name, output;
  std::optional<int> shelf_cols, shelf_rows, shelf_length, shelf_width, corridor, border;
};

struct RandomOptions {
  int width = 32, height = 32;
  double obstacles = 0.1;
  uint64_t seed = 0;
  std::string output;
};

struct ScenOptions {
  std::string map, output;
  int agents = 0;
  uint64_t seed = 0;
};

void report_map(const Grid& g, const std::string& path) {
  std::cout << "wrote " << path << ": " << g.width() << "x" << g.height() << ", "
            << g.num_passable() << " free cells\n";
}

const bool kRegistered = register_command(
    "generate", "Generate MovingAI maps (warehouse, random) and random scenarios", 40,
    [](CLI::App& sub) {
      sub.require_subcommand(1);
      CLI::App* map = sub.add_subcommand("map", "Generate a MovingAI .map");
      map->require_subcommand(1);

      auto wo = std::make_shared<WarehouseOptions>();
      CLI::App* wh = map->add_subcommand(
          "warehouse",
          "Shelf blocks in rows with corridors between them and a free border left and right");
      wh->add_option("--name", wo->name,
                     "start from a MovingAI name, warehouse-<shelf_cols>-<shelf_rows>-"
                     "<shelf_length>-<shelf_width>-<corridor> (default warehouse-10-20-10-2-1)");
      wh->add_option("--shelf-cols", wo->shelf_cols, "shelf blocks per row (along x)")
          ->transform(within<int>(at_least(1)));
      wh->add_option("--shelf-rows", wo->shelf_rows, "rows of shelf blocks (along y)")
          ->transform(within<int>(at_least(1)));
      wh->add_option("--shelf-length", wo->shelf_length, "cells per shelf block along x")
          ->transform(within<int>(at_least(1)));
      wh->add_option("--shelf-width", wo->shelf_width, "cells per shelf block along y")
          ->transform(within<int>(at_least(1)));
      wh->add_option("--corridor", wo->corridor, "free cells between shelf blocks")
          ->transform(within<int>(at_least(1)));
      wh->add_option("--border", wo->border,
                     "free columns left and right of the shelves (default 25 * corridor)")
          ->transform(within<int>(at_least(0)));
      wh->add_option("--output,-o", wo->output, "the .map file to write")->required();

      auto ro = std::make_shared<RandomOptions>();
      CLI::App* rnd = map->add_subcommand("random", "Uniformly random obstacles");
      rnd->add_option("--width", ro->width, "columns")
          ->capture_default_str()
          ->transform(within<int>(at_least(1)));
      rnd->add_option("--height", ro->height, "rows")
          ->capture_default_str()
          ->transform(within<int>(at_least(1)));
      rnd->add_option("--obstacles", ro->obstacles, "obstacle ratio")
          ->capture_default_str()
          ->transform(within<double>(in_half_open_range(0.0, 1.0)));
      rnd->add_option("--seed", ro->seed, "random seed")
          ->capture_default_str()
          ->transform(within<uint64_t>({}));
      rnd->add_option("--output,-o", ro->output, "the .map file to write")->required();

      auto so = std::make_shared<ScenOptions>();
      CLI::App* scen = sub.add_subcommand(
          "scen",
          "Random scenario: distinct starts and goals in the largest connected component, "
          "MovingAI's bucket and octile optimal length");
      scen->add_option("--map", so->map, "MovingAI .map file")->required();
      scen->add_option("--agents,-N", so->agents, "number of agents")
          ->required()
          ->transform(within<int>(at_least(1)));
      scen->add_option("--seed", so->seed, "random seed")
          ->capture_default_str()
          ->transform(within<uint64_t>({}));
      scen->add_option("--output,-o", so->output, "the .scen file to write")->required();

      return [wh, rnd, scen, wo, ro, so]() {
        if (wh->parsed()) {
          WarehouseSpec spec =
              WarehouseSpec::from_name(wo->name.empty() ? "warehouse-10-20-10-2-1" : wo->name);
          auto apply = [](const std::optional<int>& v, int& field) {
            if (v) field = *v;
          };
          apply(wo->shelf_cols, spec.shelf_cols);
          apply(wo->shelf_rows, spec.shelf_rows);
          apply(wo->shelf_length, spec.shelf_length);
          apply(wo->shelf_width, spec.shelf_width);
          apply(wo->corridor, spec.corridor);
          apply(wo->border, spec.border);
          const Grid g = generate_warehouse_map(spec);
          g.save(wo->output);
          report_map(g, wo->output);
        } else if (rnd->parsed()) {
          const Grid g = generate_random_map(ro->width, ro->height, ro->obstacles, ro->seed);
          g.save(ro->output);
          report_map(g, ro->output);
        } else if (scen->parsed()) {
          const Grid g = Grid::load(so->map);
          // MovingAI writes the map's file name (with extension) into every line.
          const std::string map_name = std::filesystem::path(so->map).filename().string();
          generate_random_scenario(g, so->agents, so->seed, map_name).save(so->output);
          std::cout << "wrote " << so->output << ": " << so->agents << " agents on " << map_name
                    << "\n";
        }
        return 0;
      };
    });

}  // namespace
}  // namespace mapfbench::cli
