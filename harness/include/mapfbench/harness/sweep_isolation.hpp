// One sweep run, in this process or in a forked child (isolation: process). A child reports its
// record over a pipe; if it crashes, is killed for memory, or hangs past a hard deadline, the
// parent writes the record itself, so one bad run never takes the sweep down.
#pragma once

#include <functional>
#include <memory>

#include "mapfbench/harness/run.hpp"
#include "mapfbench/harness/sweep_plan.hpp"
#include "mapfbench/instance.hpp"
#include "mapfbench/json.hpp"

namespace mapfbench {

// Called with a finished run's outcome and record, in the process that ran it (the child under
// isolation: process), before the record is returned; the sweep writes solution files here.
using OutcomeHook = std::function<void(const RunOutcome& outcome, Json& record)>;

// Runs in this process; bad input and every exception become an error record. `cache` holds
// the last instance loaded so the runs of one unit load their instance once.
Json run_in_process(const SweepRun& run, const SweepVariant& variant,
                    std::shared_ptr<const Instance>& cache, const OutcomeHook& hook = {});

// Runs in a forked child. The parent kills a child that has not answered after `hard_limit_s`,
// and (memory_limit_mb > 0) one whose resident memory grows by more than `memory_limit_mb` over
// what it inherited from the sweep (polled every 10 ms, so a run may overshoot by what it
// allocates in that time). Each is recorded with its cause, as is a child killed by anyone
// else.
Json run_in_child(const SweepRun& run, const SweepVariant& variant, int memory_limit_mb,
                  double hard_limit_s, const OutcomeHook& hook = {});

// The record for a run that produced none (it did not start, crashed, or was killed).
Json failure_record(const SweepRun& run, const SweepVariant& variant, const std::string& status,
                    const std::string& error);

}  // namespace mapfbench
