// Solution files of sweep runs, written atomically beside results.jsonl.
#include "mapfbench/harness/sweep_solutions.hpp"

#include <filesystem>
#include <sstream>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/sweep_snapshot.hpp"

namespace mapfbench {

namespace fs = std::filesystem;

std::string solution_file_name(const std::string& run_id) { return "solutions/" + run_id + ".txt"; }

bool keeps_solution(const std::string& policy, const Json& record) {
  if (policy == "true") return true;
  if (policy != "failed") return false;
  return !(record.value("success", false) && record.value("valid", false));
}

std::optional<LacamResult> lacam_result_of(const RunOutcome& outcome, const Json& record) {
  const bool solved = !outcome.solution.empty();
  const Solution& sol = solved ? outcome.solution : outcome.partial;
  if (sol.empty() || !outcome.instance) return std::nullopt;
  const double ms = record["total_ms"].is_number() ? record["total_ms"].get<double>() : 0.0;
  LacamResult r = make_lacam_result(*outcome.instance, sol, record.value("planner", std::string()),
                                    ms, record.value("seed", uint64_t(0)));
  if (!solved || !record.value("success", false)) {
    // A partial or rejected solution: the file says so, and carries no costs to trust.
    r.solved = false;
    r.soc = 0;
    r.makespan = 0;
  }
  return r;
}

void save_run_solution(const std::string& out_dir, const RunOutcome& outcome, Json& record) {
  const auto lr = lacam_result_of(outcome, record);
  if (!lr) return;
  const std::string name = solution_file_name(record["run_id"].get<std::string>());
  const fs::path path = fs::path(out_dir) / name;
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) throw Error(path.parent_path().string() + ": cannot create: " + ec.message());
  std::ostringstream text;
  write_lacam(text, *outcome.instance->grid, *lr);
  write_file_atomically(path.string(), text.str());
  record["solution_file"] = name;
}

}  // namespace mapfbench
