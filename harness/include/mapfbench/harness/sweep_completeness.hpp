// Which shards of a sharded sweep still miss runs. Shards take units round-robin (shard_units),
// so every planned run belongs to exactly one shard, and a missing run names the shard to run
// again: what `mapfbench merge` reports and what a cluster script resubmits.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mapfbench/json.hpp"

namespace mapfbench {

// The shard (0..count-1) that runs `unit`: the inverse of shard_units(plan, shard, count).
int shard_of_unit(size_t unit, int count);

struct ShardShortfall {
  int shard = 0;
  size_t planned = 0;  // runs of the shard in the plan
  size_t missing = 0;  // of those, runs without a record
};

// `plan` as read_plan returns it (each entry holds its "unit"); `recorded[i]` says whether plan
// entry i has a record. Returns the shards with at least one missing run, in shard order.
// Throws Error when `count` < 1 or the sizes differ.
std::vector<ShardShortfall> shard_shortfalls(const std::vector<Json>& plan,
                                             const std::vector<bool>& recorded, int count);

// "I/N" as recorded in config.resolved.yaml (provenance.shard): {I, N}; {-1, 0} when `text` is
// not of that form.
std::pair<int, int> parse_shard_text(const std::string& text);

}  // namespace mapfbench
