// The planner interface every planner implements, offline or online.
#pragma once

#include <string>

#include "mapfbench/budget.hpp"
#include "mapfbench/instance.hpp"
#include "mapfbench/json.hpp"
#include "mapfbench/observer.hpp"
#include "mapfbench/registry.hpp"
#include "mapfbench/solution.hpp"

namespace mapfbench {

enum class Status { solved, timeout, infeasible, failed };
const char* to_string(Status status);

struct Capabilities {
  bool anytime = false;        // keeps improving until the deadline
  bool online = false;         // executes while it plans (an OnlinePlanner's default; see there)
  bool multithreaded = false;  // uses more than one thread when given them
  bool goal_changes = false;   // an OnlinePlanner that accepts new goals between steps (lifelong)
};

struct PlanResult {
  Status status = Status::failed;
  Solution solution;  // for solved: the full solution; otherwise possibly a partial one
  Json stats = Json::object();
  std::string message;  // why it failed, when it did
};

class Planner {
 public:
  static constexpr const char* kRole = "planner";
  virtual ~Planner() = default;
  virtual Capabilities capabilities() const = 0;
  // Must return within a few ms of budget.deadline(). The harness validates whatever comes back;
  // "solved" with an invalid solution is reported as a failure of the planner.
  virtual PlanResult solve(const Instance& instance, const Budget& budget, Observer& obs) = 0;
};

}  // namespace mapfbench
