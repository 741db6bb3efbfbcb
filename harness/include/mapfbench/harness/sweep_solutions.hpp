// DIR/solutions/RUN_ID.txt: the solutions of a sweep's runs in the LaCAM result format, written
// when the sweep's `save_solutions` asks for them (true: every run, failed: runs that are not a
// success, none). Each file is written atomically (temporary file, then rename) before its
// record is appended, so a resumed sweep never sees half a file and rewrites the solution of
// every run it re-runs.
#pragma once

#include <optional>
#include <string>

#include "mapfbench/harness/lacam_format.hpp"
#include "mapfbench/harness/run.hpp"
#include "mapfbench/json.hpp"

namespace mapfbench {

// "solutions/RUN_ID.txt", relative to the sweep's output folder.
std::string solution_file_name(const std::string& run_id);

// Whether `policy` (true | failed | none) keeps the solution of the run with this record.
bool keeps_solution(const std::string& policy, const Json& record);

// The LaCAM result of a run: its valid solution (solved=1), or what a failed run returned
// (solved=0, soc and makespan 0: they are not costs of a solution); nullopt when it returned
// nothing.
std::optional<LacamResult> lacam_result_of(const RunOutcome& outcome, const Json& record);

// Writes the run's solution to DIR/solutions/RUN_ID.txt and sets record["solution_file"] to the
// relative name; leaves the record alone when the run returned no solution. Throws Error when
// the file cannot be written.
void save_run_solution(const std::string& out_dir, const RunOutcome& outcome, Json& record);

}  // namespace mapfbench
