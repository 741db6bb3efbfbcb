// Reserving and releasing complete agent paths.
#include "mapfbench/kernels/path_reservation_table.hpp"

#include <algorithm>

namespace mapfbench::kernels {
namespace {

struct ByTimeThenAgent {
  template <class V>
  bool operator()(const V& a, const V& b) const {
    return a.t != b.t ? a.t < b.t : a.agent < b.agent;
  }
};

}  // namespace

void PathReservationTable::reset(const std::vector<Path>& paths) {
  for (int32_t c : touched_) {
    visits_[size_t(c)].clear();
    park_time_[size_t(c)] = kNever;
    park_agent_[size_t(c)] = kNoAgent;
    is_touched_[size_t(c)] = 0;
  }
  touched_.clear();
  paths_ = &paths;
}

void PathReservationTable::add(int agent) {
  const Path& p = (*paths_)[size_t(agent)];
  const int T = int(p.size()) - 1;
  for (int t = 0; t < T; ++t) {
    touch(p[size_t(t)]);
    auto& list = visits_[size_t(p[size_t(t)])];
    const Visit v{t, agent};
    if (list.empty() || ByTimeThenAgent{}(list.back(), v)) {
      list.push_back(v);  // the common case: later than every visit so far
    } else {
      list.insert(std::upper_bound(list.begin(), list.end(), v, ByTimeThenAgent{}), v);
    }
  }
  touch(p.back());
  park_time_[size_t(p.back())] = T;
  park_agent_[size_t(p.back())] = agent;
}

void PathReservationTable::remove(int agent) {
  const Path& p = (*paths_)[size_t(agent)];
  const int T = int(p.size()) - 1;
  for (int t = 0; t < T; ++t) {
    auto& list = visits_[size_t(p[size_t(t)])];
    const Visit v{t, agent};
    const auto it = std::lower_bound(list.begin(), list.end(), v, ByTimeThenAgent{});
    if (it != list.end() && it->t == t && it->agent == agent) list.erase(it);
  }
  if (park_agent_[size_t(p.back())] == agent) {
    park_time_[size_t(p.back())] = kNever;
    park_agent_[size_t(p.back())] = kNoAgent;
  }
}

}  // namespace mapfbench::kernels
