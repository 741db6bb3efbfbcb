// Walks the registry index (planners first, then the other roles by name).
#include "mapfbench/harness/component_catalog.hpp"

#include <algorithm>

#include "mapfbench/planner.hpp"
#include "mapfbench/registry.hpp"

namespace mapfbench {

Json component_catalog() {
  (void)Registry<Planner>::instance();  // make sure the planner role is listed even if empty
  auto roles = RegistryIndex::roles();
  std::stable_sort(roles.begin(), roles.end(), [](const auto& a, const auto& b) {
    if ((a.role == "planner") != (b.role == "planner")) return a.role == "planner";
    return a.role < b.role;
  });
  Json out = Json::array();
  for (const auto& r : roles) out.push_back({{"role", r.role}, {"components", r.describe()}});
  return out;
}

}  // namespace mapfbench
