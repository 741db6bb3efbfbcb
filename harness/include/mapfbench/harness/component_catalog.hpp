// The catalogue of every registered planner and component, with the parameters each declares.
#pragma once

#include "mapfbench/json.hpp"

namespace mapfbench {

// [{role, components: [{name, doc, params: [{key, type, default, doc}]}]}], planners first.
Json component_catalog();

}  // namespace mapfbench
