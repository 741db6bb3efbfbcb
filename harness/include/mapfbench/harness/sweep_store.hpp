// DIR/results.jsonl: one JSON object per run, appended whole and fsync'ed before the next run
// starts, so a sweep killed at any moment loses at most the run in flight. Opening it for a
// resume repairs a torn last line (a kill mid-write) by truncating to the last complete line.
// DIR/sweep.lock makes sure only one sweep writes a folder at a time.
#pragma once

#include <sys/types.h>

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "mapfbench/json.hpp"

namespace mapfbench {

// The right to write a sweep's output folder: one sweep at a time. DIR/sweep.lock names the
// owner (pid, host, start time) for the message a second sweep gets; the lock itself is a POSIX
// record lock on that file, which the kernel drops when its owner exits however it exits, so the
// file a killed sweep leaves behind is simply taken over. Record locks belong to a process and
// are not inherited by fork(), so a run's child never holds the lock of its sweep.
class SweepLock {
 public:
  // Creates `dir` if needed. Throws Error when another sweep (another process, or another
  // SweepLock in this one) holds the folder.
  explicit SweepLock(const std::string& dir);
  ~SweepLock();
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;

  // What the lock file said when it was taken over from a sweep that is no longer running
  // ("pid 123 on host, since ..."), or "" when the folder was free.
  const std::string& taken_over_from() const { return taken_over_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string key_;  // the folder's canonical path, for the in-process registry
  int fd_ = -1;
  std::string taken_over_;
};

class SweepStore {
 public:
  // Creates `dir` if needed. Without `resume`, an existing non-empty results.jsonl is an error
  // (a sweep never appends to a result it did not start); with it, existing records are read,
  // and a run recorded twice (two sweeps wrote at once) is an error naming both lines.
  SweepStore(const std::string& dir, bool resume);
  ~SweepStore();
  SweepStore(const SweepStore&) = delete;
  SweepStore& operator=(const SweepStore&) = delete;

  bool contains(const std::string& run_id) const;
  // The stored record of run_id, reduced to run_id, label, status, total_ms and error (what a
  // matched budget needs, also after a resume).
  std::optional<Json> find(const std::string& run_id) const;
  size_t size() const;
  // Writes one line and fsyncs; thread-safe. When the write or the fsync fails (a full disk),
  // the partial line is cut off again, so the file keeps exactly the records appended before,
  // and this and every later append throw Error.
  void append(const Json& record);

  const std::string& path() const { return path_; }
  // What opening did: bytes cut from a torn last line (0 if none), records read.
  size_t repaired_bytes() const { return repaired_bytes_; }

  // Reads a results file without modifying it: complete lines only. A torn last line is
  // reported through `torn` (when given) instead of failing; any other bad line throws Error.
  static std::vector<Json> read(const std::string& path, bool* torn = nullptr);

 private:
  std::string path_;
  int fd_ = -1;
  size_t repaired_bytes_ = 0;
  off_t size_ = 0;       // bytes of complete records in the file
  bool failed_ = false;  // a write failed: no more appends
  mutable std::mutex mutex_;
  std::map<std::string, Json> records_;  // run_id -> slim record
};

}  // namespace mapfbench
