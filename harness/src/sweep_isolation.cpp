// Running one sweep run in-process or in a forked child that answers over a pipe.
#include "mapfbench/harness/sweep_isolation.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/run.hpp"

namespace mapfbench {

Json failure_record(const SweepRun& run, const SweepVariant& variant, const std::string& status,
                    const std::string& error) {
  Json r = error_record(run.spec, run.run_id, error);
  // The resolved parameters are known from the expansion even when the run never started.
  r["params"] = variant.resolved;
  r["components"] = variant.components;
  if (variant.resolved.contains("horizon")) r["horizon"] = variant.resolved["horizon"];
  r["status"] = status;
  return r;
}

Json run_in_process(const SweepRun& run, const SweepVariant& variant,
                    std::shared_ptr<const Instance>& cache, const OutcomeHook& hook) {
  try {
    if (!cache || cache->map_path != run.spec.map_path || cache->scen_path != run.spec.scen_path ||
        cache->num_agents() != run.spec.agents)
      cache = std::make_shared<const Instance>(
          Instance::load(run.spec.map_path, run.spec.scen_path, run.spec.agents));
    RunOutcome out = run_one(run.spec, cache);
    if (out.record["run_id"] != run.run_id)
      throw Error(
          fmt::format("internal: run_id {} at expansion but {} at run time (resolved "
                      "parameters changed between the two)",
                      run.run_id, out.record["run_id"].get<std::string>()));
    if (hook) hook(out, out.record);
    return out.record;
  } catch (const std::bad_alloc&) {
    return failure_record(run, variant, "error", "out of memory (std::bad_alloc)");
  } catch (const std::exception& e) {
    return failure_record(run, variant, "error", e.what());
  } catch (...) {
    return failure_record(run, variant, "error", "unknown exception");
  }
}

namespace {

void write_all(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += size_t(n);
  }
}

std::string signal_text(int sig) {
  const char* name = sigabbrev_np(sig);
  return name ? fmt::format("signal {} (SIG{})", sig, name) : fmt::format("signal {}", sig);
}

// Resident pages of `pid` (the second field of /proc/PID/statm), or -1 when it cannot be read
// (the process is gone, or there is no /proc).
long resident_pages(pid_t pid) {
  char path[64];
  std::snprintf(path, sizeof(path), "/proc/%d/statm", int(pid));
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return -1;
  char buf[128];
  const ssize_t n = ::read(fd, buf, sizeof(buf) - 1);
  ::close(fd);
  if (n <= 0) return -1;
  buf[n] = 0;
  long size = 0, resident = 0;
  if (std::sscanf(buf, "%ld %ld", &size, &resident) != 2) return -1;
  return resident;
}

double pages_to_mb(long pages) {
  return double(pages) * double(::sysconf(_SC_PAGESIZE)) / 1048576.0;
}

// The child's side: tell the parent its resident size before the run (what it inherited from
// the sweep is not the run's memory), run, send the record, and leave without running the
// parent's destructors.
[[noreturn]] void run_child(int fd, pid_t parent, const SweepRun& run, const SweepVariant& variant,
                            const OutcomeHook& hook) {
  // If the sweep is killed (kill -9, a preempted Slurm task), its runs die with it instead of
  // planning on for minutes and stealing cores from the resumed sweep's timings.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);
  const int64_t baseline = resident_pages(::getpid());
  write_all(fd, std::string(reinterpret_cast<const char*>(&baseline), sizeof(baseline)));
  std::shared_ptr<const Instance> cache;
  Json r = run_in_process(run, variant, cache, hook);
  write_all(fd, r.dump());
  ::close(fd);
  ::_exit(0);
}

// What the parent got from a child: everything it wrote before EOF or the hard deadline.
struct ChildAnswer {
  std::string data;          // the record (after the baseline header)
  bool killed = false;       // still running at the deadline: SIGKILLed
  bool over_memory = false;  // its resident memory grew past the limit: SIGKILLed
  double grown_mb = 0;       // how far it had grown when it was killed for memory
  int status = 0;            // as waitpid reports it
};

// Reads the child's pipe until EOF, reaps it, and kills it first if it runs past
// `hard_limit_s` or (memory_limit_mb > 0) its resident memory grows by more than the limit. The
// memory is polled every 10 ms from /proc/PID/statm: resident memory, not address space, so
// thread stacks and allocator arenas that were reserved but never touched do not count.
ChildAnswer wait_for_child(pid_t pid, int fd, double hard_limit_s, int memory_limit_mb) {
  ChildAnswer a;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(hard_limit_s);
  const long limit_pages =
      memory_limit_mb > 0 ? long(int64_t(memory_limit_mb) * 1048576 / ::sysconf(_SC_PAGESIZE)) : 0;
  const int poll_ms = memory_limit_mb > 0 ? 10 : 1000;
  std::string header;
  int64_t baseline = -1;  // resident pages of the child before its run; -1 until it says
  char buf[65536];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) {
      ::kill(pid, SIGKILL);
      a.killed = true;
      break;
    }
    if (limit_pages > 0 && baseline >= 0) {
      const long now = resident_pages(pid);
      if (now >= 0 && now - baseline > limit_pages) {
        ::kill(pid, SIGKILL);
        a.over_memory = true;
        a.grown_mb = pages_to_mb(now - long(baseline));
        break;
      }
    }
    pollfd p{fd, POLLIN, 0};
    const int rc = ::poll(&p, 1, int(std::min<long long>(left, poll_ms)));
    if (rc < 0 && errno == EINTR) continue;
    if (rc <= 0) continue;
    const ssize_t n = ::read(fd, buf, sizeof(buf));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // EOF: the child closed its end (done or dead)
    size_t used = 0;
    if (baseline < 0) {
      used = std::min(sizeof(baseline) - header.size(), size_t(n));
      header.append(buf, used);
      if (header.size() == sizeof(baseline))
        std::memcpy(&baseline, header.data(), sizeof(baseline));
    }
    a.data.append(buf + used, size_t(n) - used);
  }
  ::close(fd);
  while (::waitpid(pid, &a.status, 0) < 0 && errno == EINTR) {
  }
  return a;
}

// The child's record when it exited cleanly with one; else the parent's account of its end.
Json record_from_child(const ChildAnswer& a, const SweepRun& run, const SweepVariant& variant,
                       int memory_limit_mb, double hard_limit_s) {
  if (a.killed)
    return failure_record(run, variant, "timeout",
                          fmt::format("killed: the run did not return within {:.1f} s (its time "
                                      "limit x {} plus kill_grace_s{})",
                                      hard_limit_s, run.spec.warm_up ? "3" : "1.5",
                                      run.spec.warm_up ? ": the warm-up and the run" : ""));
  if (a.over_memory) {
    Json r = failure_record(
        run, variant, "error",
        fmt::format("out of memory: killed by the sweep when its resident memory had grown by "
                    "{:.0f} MB, over memory_limit_mb {}",
                    a.grown_mb, memory_limit_mb));
    r["stats"]["resident_mb"] = a.grown_mb;
    return r;
  }
  const int status = a.status;
  const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (clean) {
    Json r = Json::parse(a.data, nullptr, false);
    if (!r.is_discarded() && r.is_object()) return r;
  }
  if (WIFSIGNALED(status))
    return failure_record(
        run, variant, "error",
        fmt::format("run crashed: killed by {}{}", signal_text(WTERMSIG(status)),
                    WTERMSIG(status) == SIGKILL
                        ? " from outside the sweep (another process, or the kernel's "
                          "out-of-memory killer)"
                        : ""));
  return failure_record(run, variant, "error",
                        fmt::format("run process exited with status {} without a result",
                                    WIFEXITED(status) ? WEXITSTATUS(status) : -1));
}

}  // namespace

Json run_in_child(const SweepRun& run, const SweepVariant& variant, int memory_limit_mb,
                  double hard_limit_s, const OutcomeHook& hook) {
  // The watchdog reads /proc: without it a memory limit would silently not be enforced.
  if (memory_limit_mb > 0 && resident_pages(::getpid()) < 0)
    return failure_record(run, variant, "error",
                          "memory_limit_mb needs /proc/PID/statm to watch a run's resident "
                          "memory, and this system has none");
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    return failure_record(run, variant, "error",
                          std::string("cannot create a pipe: ") + std::strerror(errno));
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return failure_record(run, variant, "error",
                          std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], parent, run, variant, hook);
  }
  ::close(fds[1]);
  return record_from_child(wait_for_child(pid, fds[0], hard_limit_s, memory_limit_mb), run, variant,
                           memory_limit_mb, hard_limit_s);
}

}  // namespace mapfbench
