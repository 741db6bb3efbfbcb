// Missing runs of a sharded sweep, counted per shard.
#include "mapfbench/harness/sweep_completeness.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "mapfbench/error.hpp"

namespace mapfbench {

int shard_of_unit(size_t unit, int count) {
  if (count < 1) throw Error(fmt::format("shard count {}: need at least 1", count));
  return int(unit % size_t(count));
}

std::vector<ShardShortfall> shard_shortfalls(const std::vector<Json>& plan,
                                             const std::vector<bool>& recorded, int count) {
  if (recorded.size() != plan.size())
    throw Error(fmt::format("shard_shortfalls: {} flags for {} planned runs", recorded.size(),
                            plan.size()));
  std::vector<ShardShortfall> per(size_t(std::max(count, 1)));
  for (size_t i = 0; i < plan.size(); ++i) {
    const int s = shard_of_unit(plan[i].at("unit").get<size_t>(), count);
    per[size_t(s)].shard = s;
    ++per[size_t(s)].planned;
    if (!recorded[i]) ++per[size_t(s)].missing;
  }
  std::vector<ShardShortfall> out;
  for (const auto& p : per)
    if (p.missing > 0) out.push_back(p);
  return out;
}

std::pair<int, int> parse_shard_text(const std::string& text) {
  // Digits only on both sides of one '/'; a bound keeps the arithmetic far from overflow.
  auto number = [](const std::string& s) {
    if (s.empty() || s.size() > 7 || s.find_first_not_of("0123456789") != std::string::npos)
      return -1;
    return std::stoi(s);
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) return {-1, 0};
  const int i = number(text.substr(0, slash));
  const int n = number(text.substr(slash + 1));
  if (i < 0 || n < 1 || i >= n) return {-1, 0};
  return {i, n};
}

}  // namespace mapfbench
