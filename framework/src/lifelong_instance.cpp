// The checks of a lifelong instance.
#include "mapfbench/lifelong_instance.hpp"

#include <fmt/format.h>

#include "mapfbench/error.hpp"

namespace mapfbench {

void LifelongInstance::add_task(std::span<const int32_t> task_errands) {
  errands.insert(errands.end(), task_errands.begin(), task_errands.end());
  task_begin.push_back(int32_t(errands.size()));
}

void LifelongInstance::validate() const {
  const std::string& src = source;
  if (!grid) throw Error(fmt::format("{}: lifelong instance without a grid", src));
  const Grid& g = *grid;
  if (starts.empty()) throw Error(fmt::format("{}: no agents", src));
  if (num_tasks() < 1) throw Error(fmt::format("{}: no tasks", src));
  if (reveal < 1)
    throw Error(fmt::format("{}: tasks revealed at once must be at least 1, got {}", src, reveal));
  auto cell_text = [&](int32_t c) { return fmt::format("({},{})", g.x(c), g.y(c)); };
  std::vector<int32_t> owner(size_t(g.size()), -1);
  const int32_t comp = g.passable(starts[0]) ? g.component(starts[0]) : -1;
  for (int i = 0; i < num_agents(); ++i) {
    const int32_t s = starts[size_t(i)];
    if (s < 0 || s >= g.size() || !g.passable(s))
      throw Error(
          fmt::format("{}: agent {} starts on cell {}, which is not a passable cell of "
                      "the map",
                      src, i, s));
    if (owner[size_t(s)] >= 0)
      throw Error(fmt::format("{}: agents {} and {} have the same start {}", src, owner[size_t(s)],
                              i, cell_text(s)));
    if (g.component(s) != comp)
      throw Error(
          fmt::format("{}: agent {} starts at {}, which is not connected to agent 0's "
                      "start",
                      src, i, cell_text(s)));
    owner[size_t(s)] = i;
  }
  for (int k = 0; k < num_tasks(); ++k) {
    const auto errs = task(k);
    if (errs.empty()) throw Error(fmt::format("{}: task {} has no errand", src, k));
    for (const int32_t e : errs) {
      if (e < 0 || e >= g.size() || !g.passable(e))
        throw Error(
            fmt::format("{}: task {} has errand cell {}, which is not a passable cell of "
                        "the map",
                        src, k, e));
      if (g.component(e) != comp)
        throw Error(fmt::format("{}: task {} has errand {}, which the agents cannot reach", src, k,
                                cell_text(e)));
    }
  }
}

}  // namespace mapfbench
