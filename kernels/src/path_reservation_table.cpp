// Reserving and releasing complete agent paths.
#include "mapfbench/kernels/path_reservation_table.hpp"

#include <algorithm>

namespace mapfbench::kernels {

void PathReservationTable::add(int agent) {
  const Path& p = (*paths_)[size_t(agent)];
  const int T = int(p.size()) - 1;
  for (int t = 0; t < T; ++t) visits_[size_t(p[size_t(t)])].push_back({t, agent});
  park_time_[size_t(p.back())] = T;
  park_agent_[size_t(p.back())] = agent;
}

void PathReservationTable::remove(int agent) {
  const Path& p = (*paths_)[size_t(agent)];
  const int T = int(p.size()) - 1;
  for (int t = 0; t < T; ++t) {
    auto& list = visits_[size_t(p[size_t(t)])];
    auto it = std::find_if(list.begin(), list.end(),
                           [&](const Visit& v) { return v.t == t && v.agent == agent; });
    if (it != list.end()) {
      *it = list.back();
      list.pop_back();
    }
  }
  if (park_agent_[size_t(p.back())] == agent) {
    park_time_[size_t(p.back())] = kNever;
    park_agent_[size_t(p.back())] = kNoAgent;
  }
}

}  // namespace mapfbench::kernels
