// Faults during a sweep, each recorded with its cause while the sweep goes on: a run's child
// killed from outside, one over its memory limit (resident memory, not address space), one far
// past its time limit; one sweep per output folder (the lock); duplicates found on resume; a
// write that fails (a full disk) keeps exactly the records written before it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "mapfbench/error.hpp"
#include "tests/harness/sweep_test_util.hpp"

namespace mapfbench::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// One scenario, two agents: the runs themselves take no time.
std::string one_instance() {
  return "maps: [tiny-10-10.map]\nscenarios: {files: tiny-10-10-random-1.scen}\nagents: [2]\n"
         "isolation: process\n";
}

// The sweep's records, keyed by label.
std::map<std::string, Json> by_label(const std::string& out) {
  std::map<std::string, Json> m;
  for (const auto& r : results_of(out)) m[r["label"].get<std::string>()] = r;
  return m;
}

TEST(SweepFaults, AChildKilledFromOutsideIsRecordedAndTheSweepGoesOn) {
  const std::string dir = fresh_dir("sweep-kill-child");
  const std::string pid_file = dir + "/pid";
  const SweepConfig cfg = parse_cfg(one_instance() +
                                    "time_limit_s: 60\nplanners:\n"
                                    "  - planner: test_sleep\n    label: victim\n"
                                    "    params: {pid_file: '" +
                                    pid_file + "'}\n  - planner: pibt\n");
  const std::string out = dir + "/out";
  const SweepPlan plan = expand_sweep(cfg, out);
  std::thread sweep([&] { run_quiet(cfg, plan, out); });
  // The victim writes its pid as it starts; kill it as someone else would.
  pid_t pid = 0;
  for (int i = 0; i < 6000 && pid == 0; ++i) {
    std::ifstream(pid_file) >> pid;
    if (pid == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GT(pid, 0) << "the victim never started";
  EXPECT_NE(pid, ::getpid()) << "the run must be in a child";
  ::kill(pid, SIGKILL);
  sweep.join();
  const auto r = by_label(out);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r.at("victim")["status"], "error");
  EXPECT_EQ(r.at("victim")["error"],
            "run crashed: killed by signal 9 (SIGKILL) from outside the sweep (another process, "
            "or the kernel's out-of-memory killer)");
  EXPECT_TRUE(r.at("pibt")["success"].get<bool>()) << r.at("pibt").dump();
}

TEST(SweepFaults, ARunOverItsMemoryLimitIsKilledForItAndTheSweepGoesOn) {
  const SweepConfig cfg = parse_cfg(one_instance() +
                                    "memory_limit_mb: 64\nplanners:\n"
                                    "  - planner: test_alloc\n    params: {max_mb: 1024}\n"
                                    "  - planner: pibt\n");
  const std::string out = fresh_dir("sweep-memory");
  run_quiet(cfg, expand_sweep(cfg, out), out);
  const auto r = by_label(out);
  ASSERT_EQ(r.size(), 2u);
  const Json& a = r.at("test_alloc");
  EXPECT_EQ(a["status"], "error");
  EXPECT_THAT(a["error"].get<std::string>(),
              StartsWith("out of memory: killed by the sweep when its resident memory had grown "
                         "by "));
  EXPECT_THAT(a["error"].get<std::string>(), HasSubstr(" MB, over memory_limit_mb 64"));
  // Killed soon after it passed the limit (polled every 10 ms, 8 MB every 2 ms), long before
  // its own stop at 1024 MB.
  EXPECT_GT(a["stats"]["resident_mb"].get<double>(), 64.0);
  EXPECT_LT(a["stats"]["resident_mb"].get<double>(), 512.0);
  EXPECT_TRUE(r.at("pibt")["success"].get<bool>()) << r.at("pibt").dump();
}

TEST(SweepFaults, TheMemoryLimitIgnoresAddressSpaceThatIsNeverTouched) {
  // Under an address-space limit, two TBB threads (each with its stack and allocator arena
  // reserved) made the same runs fail or pass from one run to the next at limits like this.
  const SweepConfig cfg = parse_cfg(one_instance() +
                                    "memory_limit_mb: 24\nthreads: 2\nseeds: [0, 1, 2]\n"
                                    "planners: [{planner: lacam_star}, {planner: fhhf}]\n");
  const std::string out = fresh_dir("sweep-memory-threads");
  run_quiet(cfg, expand_sweep(cfg, out), out);
  const auto records = results_of(out);
  ASSERT_EQ(records.size(), 6u);
  for (const auto& rec : records)
    EXPECT_TRUE(rec["success"].get<bool>() && rec["valid"].get<bool>()) << rec.dump();
}

TEST(SweepFaults, ARunFarPastItsTimeLimitIsKilledAsATimeoutAndTheSweepGoesOn) {
  const SweepConfig cfg = parse_cfg(one_instance() +
                                    "time_limit_s: 0.2\nkill_grace_s: 0.3\nplanners:\n"
                                    "  - planner: test_sleep\n    params: {obey: false}\n"
                                    "  - planner: pibt\n");
  const std::string out = fresh_dir("sweep-hang");
  run_quiet(cfg, expand_sweep(cfg, out), out);
  const auto r = by_label(out);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r.at("test_sleep")["status"], "timeout");
  EXPECT_EQ(r.at("test_sleep")["error"],
            "killed: the run did not return within 0.9 s (its time limit x 3 plus "
            "kill_grace_s: the warm-up and the run)");
  EXPECT_TRUE(r.at("pibt")["success"].get<bool>()) << r.at("pibt").dump();
}

TEST(SweepFaults, WithoutTheWarmUpTheHardLimitIsOneAndAHalfTimesTheTimeLimit) {
  const SweepConfig cfg =
      parse_cfg(one_instance() +
                "time_limit_s: 0.2\nkill_grace_s: 0.3\nwarmup: false\n"
                "planners:\n  - planner: test_sleep\n    params: {obey: false}\n");
  const std::string out = fresh_dir("sweep-hang-cold");
  run_quiet(cfg, expand_sweep(cfg, out), out);
  const auto r = by_label(out);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r.at("test_sleep")["error"],
            "killed: the run did not return within 0.6 s (its time limit x 1.5 plus "
            "kill_grace_s)");
}

TEST(SweepFaults, OneSweepPerFolderInThisProcess) {
  const std::string dir = fresh_dir("sweep-lock-self");
  const SweepLock a(dir);
  try {
    const SweepLock b(dir);
    FAIL() << "two locks on one folder";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              dir + ": another sweep of this process is writing this folder");
  }
}

TEST(SweepFaults, OneSweepPerFolderAcrossProcessesNamingTheOwner) {
  const std::string dir = fresh_dir("sweep-lock-other");
  int ready[2], release[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(release), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    {
      const SweepLock mine(dir);
      char c = 1;
      [[maybe_unused]] ssize_t n = ::write(ready[1], &c, 1);
      n = ::read(release[0], &c, 1);  // hold the lock until the parent has tried
    }
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  try {
    const SweepLock mine(dir);
    FAIL() << "the folder was locked by pid " << child;
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), StartsWith(dir + ": another sweep is writing this folder (pid " +
                                     std::to_string(child) + " on "));
    EXPECT_THAT(e.what(), HasSubstr("); wait for it to finish, or give this one another --out"));
  }
  ASSERT_EQ(::write(release[1], &c, 1), 1);
  int status = 0;
  ::waitpid(child, &status, 0);
  // Released on exit: the folder is free again, and the file names no owner.
  const SweepLock again(dir);
  EXPECT_EQ(again.taken_over_from(), "");
}

TEST(SweepFaults, TheLockOfASweepThatDiedIsTakenOver) {
  const std::string dir = fresh_dir("sweep-lock-stale");
  // What a sweep killed with -9 leaves: the file still names it, but no process holds the lock.
  std::ofstream(dir + "/sweep.lock") << "pid 4000000 on elsewhere, since 2020-01-01T00:00:00Z\n";
  {
    const SweepLock lock(dir);
    EXPECT_EQ(lock.taken_over_from(), "pid 4000000 on elsewhere, since 2020-01-01T00:00:00Z");
    std::ifstream in(dir + "/sweep.lock");
    std::string owner;
    std::getline(in, owner);
    EXPECT_THAT(owner, StartsWith("pid " + std::to_string(::getpid()) + " on "));
  }
  EXPECT_EQ(fs::file_size(dir + "/sweep.lock"), 0u) << "a clean release leaves no owner";
}

TEST(SweepFaults, ResumeRefusesAResultsFileWithDuplicates) {
  const std::string dir = fresh_dir("sweep-dups");
  std::ofstream(dir + "/results.jsonl") << "{\"run_id\": \"a\"}\n{\"run_id\": \"b\"}\n"
                                           "{\"run_id\": \"a\"}\n{\"run_id\": \"b\"}\n"
                                           "{\"run_id\": \"c\"}\n";
  try {
    SweepStore store(dir, /*resume=*/true);
    FAIL() << "duplicates accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              dir +
                  "/results.jsonl:3: run a is recorded twice (also at line 1); 2 records in "
                  "this file repeat an earlier run, so two sweeps wrote it at once. Keep one "
                  "line per run_id, then resume");
  }
}

// A file size limit stands in for a full disk: write() fails part-way, as it does with ENOSPC.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = ::signal(SIGXFSZ, SIG_IGN);
    rlimit lim = old_;
    lim.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &lim);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    ::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  sighandler_t old_handler_;
};

TEST(SweepFaults, AFailedWriteKeepsExactlyTheRecordsWrittenBefore) {
  const std::string dir = fresh_dir("sweep-full");
  const std::string path = dir + "/results.jsonl";
  {
    SweepStore store(dir, false);
    for (const char* id : {"a", "b", "c"}) store.append(Json{{"run_id", id}});
    const auto before = fs::file_size(path);
    Json big{{"run_id", "d"}, {"pad", std::string(4096, 'x')}};
    {
      const FileSizeLimit full(before + 100);  // room for part of the next line only
      try {
        store.append(big);
        FAIL() << "the write succeeded";
      } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  path +
                      ": write failed: File too large; 3 complete records are kept (resume "
                      "with --resume once there is room)");
      }
    }
    EXPECT_EQ(fs::file_size(path), before) << "the partial line is cut off again";
    try {
      store.append(Json{{"run_id", "e"}});
      FAIL() << "an append after a failed one succeeded";
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr("an earlier write failed"));
    }
  }
  // A resume finds the three records and nothing to repair.
  SweepStore again(dir, true);
  EXPECT_EQ(again.size(), 3u);
  EXPECT_EQ(again.repaired_bytes(), 0u);
}

}  // namespace
}  // namespace mapfbench::testing
