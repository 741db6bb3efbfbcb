// The append-only results file of a sweep, and its repair on resume.
#include "mapfbench/harness/sweep_store.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "mapfbench/error.hpp"

namespace mapfbench {

namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Splits into complete lines; `tail` gets the bytes after the last newline.
std::vector<std::string> complete_lines(const std::string& text, std::string& tail) {
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t nl = text.find('\n'); nl != std::string::npos; nl = text.find('\n', start)) {
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  tail = text.substr(start);
  return lines;
}

// What a sweep needs of a stored record (matched budgets): a whole paper sweep of records with
// their stats would hold hundreds of MB for nothing.
Json slim(const Json& r) {
  Json s = Json::object();
  for (const char* k : {"run_id", "label", "status", "total_ms", "error"})
    if (r.contains(k)) s[k] = r[k];
  return s;
}

// A result record: a JSON object with a string run_id.
bool is_record(const Json& j) {
  return !j.is_discarded() && j.is_object() && j.contains("run_id") && j["run_id"].is_string();
}

void fsync_dir(const fs::path& dir) {
  const int d = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (d >= 0) {
    ::fsync(d);
    ::close(d);
  }
}

}  // namespace

namespace {

// The folders this process holds: record locks never conflict within one process, so two
// sweeps on one folder in one process (a library user's threads) are caught here.
std::mutex& held_mutex() {
  static std::mutex m;
  return m;
}
std::set<std::string>& held_folders() {
  static std::set<std::string> s;
  return s;
}

std::string read_fd(int fd) {
  std::string out;
  char buf[512];
  for (off_t off = 0;;) {
    const ssize_t n = ::pread(fd, buf, sizeof(buf), off);
    if (n <= 0) break;
    out.append(buf, size_t(n));
    off += n;
    if (out.size() > 4096) break;  // a lock file is one short line
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

SweepLock::SweepLock(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the output folder: " + ec.message());
  path_ = (fs::path(dir) / "sweep.lock").string();
  key_ = fs::weakly_canonical(dir, ec).string();
  {
    std::lock_guard<std::mutex> lock(held_mutex());
    if (!held_folders().insert(key_).second)
      throw Error(dir + ": another sweep of this process is writing this folder");
  }
  const auto release_key = [&] {
    std::lock_guard<std::mutex> lock(held_mutex());
    held_folders().erase(key_);
  };
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int err = errno;
    release_key();
    throw Error(path_ + ": cannot open the lock file: " + std::strerror(err));
  }
  struct flock fl {};
  fl.l_type = F_WRLCK;
  fl.l_whence = SEEK_SET;
  if (::fcntl(fd_, F_SETLK, &fl) != 0) {
    const int err = errno;
    if (err == ENOLCK || err == EOPNOTSUPP || err == ENOSYS || err == EINVAL) {
      // A file system without record locks (some network mounts): refusing would make sweeps
      // impossible there, so say what is not guarded and go on (still one sweep per folder
      // within this process).
      std::fprintf(stderr,
                   "sweep: warning: %s: this file system cannot lock files (%s); make sure no "
                   "other sweep writes this folder\n",
                   path_.c_str(), std::strerror(err));
      ::close(fd_);
      fd_ = -1;
      return;
    }
    std::string owner = read_fd(fd_);
    struct flock who {};
    who.l_type = F_WRLCK;
    who.l_whence = SEEK_SET;
    if (owner.empty() && ::fcntl(fd_, F_GETLK, &who) == 0 && who.l_type != F_UNLCK)
      owner = fmt::format("pid {}", who.l_pid);
    ::close(fd_);
    fd_ = -1;
    release_key();
    if (err == EACCES || err == EAGAIN)
      throw Error(
          fmt::format("{}: another sweep is writing this folder ({}); wait for it to "
                      "finish, or give this one another --out",
                      dir, owner.empty() ? "its pid is not known" : owner));
    throw Error(path_ + ": cannot lock the output folder: " + std::strerror(err));
  }
  // A file that still names an owner was left by a sweep that died holding it (a clean exit
  // empties it): its lock went with it.
  taken_over_ = read_fd(fd_);
  char host[256] = {0};
  if (::gethostname(host, sizeof(host) - 1) != 0) std::strcpy(host, "unknown");
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char date[32];
  std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%SZ", &tm);
  const std::string me = fmt::format("pid {} on {}, since {}\n", ::getpid(), host, date);
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != ssize_t(me.size()))
    std::fprintf(stderr, "sweep: warning: %s: cannot record the owner: %s\n", path_.c_str(),
                 std::strerror(errno));
}

SweepLock::~SweepLock() {
  if (fd_ >= 0) {
    // Emptied, never removed: removing it would let a sweep that opened it just before lock a
    // file no one else can see any more.
    [[maybe_unused]] const int rc = ::ftruncate(fd_, 0);
    ::close(fd_);  // drops the record lock
  }
  std::lock_guard<std::mutex> lock(held_mutex());
  held_folders().erase(key_);
}

std::vector<Json> SweepStore::read(const std::string& path, bool* torn) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path + ": no such results file");
  std::string tail;
  const auto lines = complete_lines(slurp(path), tail);
  std::vector<Json> out;
  bool bad_tail = !tail.empty();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t\r") == std::string::npos) continue;
    Json j = Json::parse(lines[i], nullptr, false);
    if (!is_record(j)) {
      // Only the very last line can be torn by a kill; anything earlier is corruption.
      if (i + 1 == lines.size() && tail.empty()) {
        bad_tail = true;
        break;
      }
      throw Error(path, int(i + 1), "not a result record (a JSON object with run_id)");
    }
    out.push_back(std::move(j));
  }
  if (torn) {
    *torn = bad_tail;
  } else if (bad_tail) {
    throw Error(path, int(lines.size() + (tail.empty() ? 0 : 1)),
                "torn last line (the sweep was killed mid-write); resume it with --resume");
  }
  return out;
}

SweepStore::SweepStore(const std::string& dir, bool resume) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the output folder: " + ec.message());
  path_ = (fs::path(dir) / "results.jsonl").string();
  const bool exists = fs::exists(path_, ec) && fs::file_size(path_, ec) > 0;
  if (exists && !resume)
    throw Error(path_ +
                ": already holds results; pass --resume to continue this sweep, or "
                "choose another --out");
  if (exists) {
    // Repair: keep every complete, parsable line; cut whatever a kill left after them.
    const std::string text = slurp(path_);
    std::string tail;
    const auto lines = complete_lines(text, tail);
    size_t keep = 0;                        // bytes of the good prefix
    std::map<std::string, int> first_line;  // run_id -> 1-based line of its first record
    struct Duplicate {
      int line, earlier;
      std::string id;
    };
    std::optional<Duplicate> first_dup;
    size_t dups = 0;
    for (size_t i = 0; i < lines.size(); ++i) {
      if (lines[i].find_first_not_of(" \t\r") == std::string::npos) {
        keep += lines[i].size() + 1;
        continue;
      }
      Json j = Json::parse(lines[i], nullptr, false);
      if (!is_record(j)) {
        if (i + 1 == lines.size() && tail.empty()) break;  // a torn line that got its newline
        throw Error(path_, int(i + 1),
                    "not a result record; refusing to repair the middle of "
                    "a results file");
      }
      keep += lines[i].size() + 1;
      const std::string id = j["run_id"].get<std::string>();
      if (const auto [it, fresh] = first_line.emplace(id, int(i + 1)); !fresh) {
        ++dups;
        if (!first_dup) first_dup = Duplicate{int(i + 1), it->second, id};
        continue;
      }
      records_[id] = slim(j);
    }
    if (first_dup)
      throw Error(path_, first_dup->line,
                  fmt::format("run {} is recorded twice (also at line {}); {} in this file "
                              "repeat{} an earlier run, so two sweeps wrote it at once. Keep "
                              "one line per run_id, then resume",
                              first_dup->id, first_dup->earlier,
                              dups == 1 ? "1 record" : fmt::format("{} records", dups),
                              dups == 1 ? "s" : ""));
    if (keep < text.size()) {
      repaired_bytes_ = text.size() - keep;
      if (::truncate(path_.c_str(), off_t(keep)) != 0)
        throw Error(path_ + ": cannot repair the torn last line: " + std::strerror(errno));
    }
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path_ + ": cannot open for writing: " + std::strerror(errno));
  size_ = ::lseek(fd_, 0, SEEK_END);
  ::fsync(fd_);
  fsync_dir(fs::path(path_).parent_path());
}

SweepStore::~SweepStore() {
  if (fd_ >= 0) ::close(fd_);
}

bool SweepStore::contains(const std::string& run_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return records_.count(run_id) > 0;
}

std::optional<Json> SweepStore::find(const std::string& run_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = records_.find(run_id);
  if (it == records_.end()) return std::nullopt;
  return it->second;
}

size_t SweepStore::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return records_.size();
}

void SweepStore::append(const Json& record) {
  const std::string line = record.dump() + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  if (failed_)
    throw Error(path_ +
                ": an earlier write failed; no more records are written (resume with "
                "--resume once it is fixed)");
  // A failed write or fsync (a full disk, an I/O error) cuts the partial line off again, so the
  // file stays a whole number of records: exactly the ones appended before.
  const auto give_up = [&](const char* what) {
    const int err = errno;
    failed_ = true;
    const bool cut = ::ftruncate(fd_, size_) == 0;
    throw Error(
        fmt::format("{}: {} failed: {}; {} complete records are kept{} (resume with "
                    "--resume once there is room)",
                    path_, what, std::strerror(err), records_.size(),
                    cut ? "" : ", but the partial last line could not be cut off"));
  };
  // One write() per record where the kernel allows it; a torn line is still repaired on resume.
  size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      give_up("write");
    }
    if (n == 0) {
      errno = ENOSPC;
      give_up("write");
    }
    done += size_t(n);
  }
  if (::fsync(fd_) != 0) give_up("fsync");
  size_ += off_t(line.size());
  records_[record["run_id"].get<std::string>()] = slim(record);
}

}  // namespace mapfbench
