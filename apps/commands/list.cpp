// `mapfbench list`: every registered planner and component with its parameters (type, range,
// default, doc), read from the components themselves (built once with their registered
// defaults), so the listing can never drift from the code.
#include <fmt/format.h>

#include <iostream>

#include "apps/commands/command.hpp"
#include "mapfbench/harness/component_catalog.hpp"

namespace mapfbench::cli {
namespace {

const bool kRegistered = register_command(
    "list", "List registered planners and components with their parameters", 30, [](CLI::App& sub) {
      auto json = std::make_shared<bool>(false);
      sub.add_flag("--json", *json, "print the catalogue as JSON");
      return [json]() {
        const auto catalog = component_catalog();
        if (*json) {
          std::cout << catalog.dump(2) << "\n";
          return 0;
        }
        for (const auto& role : catalog) {
          std::cout << role["role"].get<std::string>() << "s:\n";
          for (const auto& c : role["components"]) {
            std::cout << fmt::format("  {:<20} {}\n", c["name"].get<std::string>(),
                                     c["doc"].get<std::string>());
            for (const auto& p : c["params"]) {
              // The type with its declared range, e.g. "int >= 1", "float in [0, 1]".
              const std::string range = p["range"].get<std::string>();
              std::cout << fmt::format(
                  "      {:<30} {:<16} {:<12} {}\n", p["key"].get<std::string>(),
                  p["type"].get<std::string>() + (range.empty() ? "" : " ") + range,
                  "= " + p["default"].get<std::string>(), p["doc"].get<std::string>());
            }
          }
        }
        return 0;
      };
    });

}  // namespace
}  // namespace mapfbench::cli
