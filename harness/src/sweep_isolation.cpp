// Running one sweep run in-process or in a forked child that answers over a pipe.
#include "mapfbench/harness/sweep_isolation.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <exception>
#include <new>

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

// The child's side: run, send the record, and leave without running the parent's destructors.
[[noreturn]] void run_child(int fd, pid_t parent, const SweepRun& run, const SweepVariant& variant,
                            int memory_limit_mb, const OutcomeHook& hook) {
  // If the sweep is killed (kill -9, a preempted Slurm task), its runs die with it instead of
  // planning on for minutes and stealing cores from the resumed sweep's timings.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);
  if (memory_limit_mb > 0) {
    rlimit lim{};
    lim.rlim_cur = lim.rlim_max = rlim_t(memory_limit_mb) * 1024 * 1024;
    ::setrlimit(RLIMIT_AS, &lim);
  }
  std::shared_ptr<const Instance> cache;
  Json r = run_in_process(run, variant, cache, hook);
  write_all(fd, r.dump());
  ::close(fd);
  ::_exit(0);
}

// What the parent got from a child: everything it wrote before EOF or the hard deadline.
struct ChildAnswer {
  std::string data;
  bool killed = false;  // still running at the deadline: SIGKILLed
  int status = 0;       // as waitpid reports it
};

// Reads the child's pipe until EOF, killing the child at `hard_limit_s`, then reaps it.
ChildAnswer wait_for_child(pid_t pid, int fd, double hard_limit_s) {
  ChildAnswer a;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(hard_limit_s);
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
    pollfd p{fd, POLLIN, 0};
    const int rc = ::poll(&p, 1, int(std::min<long long>(left, 1000)));
    if (rc < 0 && errno == EINTR) continue;
    if (rc <= 0) continue;
    const ssize_t n = ::read(fd, buf, sizeof(buf));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // EOF: the child closed its end (done or dead)
    a.data.append(buf, size_t(n));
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
                                      "limit plus grace)",
                                      hard_limit_s));
  const int status = a.status;
  const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (clean) {
    Json r = Json::parse(a.data, nullptr, false);
    if (!r.is_discarded() && r.is_object()) return r;
  }
  const std::string mem =
      memory_limit_mb > 0 ? fmt::format(" (memory limit {} MB)", memory_limit_mb) : "";
  if (WIFSIGNALED(status))
    return failure_record(
        run, variant, "error",
        fmt::format("run crashed: killed by {}{}", signal_text(WTERMSIG(status)), mem));
  return failure_record(run, variant, "error",
                        fmt::format("run process exited with status {} without a result{}",
                                    WIFEXITED(status) ? WEXITSTATUS(status) : -1, mem));
}

}  // namespace

Json run_in_child(const SweepRun& run, const SweepVariant& variant, int memory_limit_mb,
                  double hard_limit_s, const OutcomeHook& hook) {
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
    run_child(fds[1], parent, run, variant, memory_limit_mb, hook);
  }
  ::close(fds[1]);
  return record_from_child(wait_for_child(pid, fds[0], hard_limit_s), run, variant, memory_limit_mb,
                           hard_limit_s);
}

}  // namespace mapfbench
