// Output files written whole or not at all, in place of regular files only (POSIX).
#include "aip/support/output.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <pthread.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

namespace aip::support {

namespace {

namespace fs = std::filesystem;

// --- temporary files a signal handler removes ---------------------------------------------------

constexpr std::size_t path_capacity = 4096;
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 holds a path
  std::array<char, path_capacity> path{};
};
std::array<Slot, 64> slots;

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

// A name no other process can guess: `.NAME.tmp-` and 16 random letters and digits.
std::string random_suffix() {
  static constexpr char alphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::array<unsigned char, 16> bytes{};
  std::size_t got = 0;
  while (got < bytes.size()) {
    ssize_t n = ::getrandom(bytes.data() + got, bytes.size() - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  std::string out;
  for (unsigned char b : bytes) out += alphabet[b % (sizeof alphabet - 1)];
  return out;
}

// A file being written: its temporary, and what was at the target before the renames.
struct Pending {
  std::string target;
  std::string temporary;
  int slot = -1;
  bool existed = false;
  std::string backup;  // a hard link to the old file while the renames run
  int backup_slot = -1;
};

void discard(Pending& p) {
  if (!p.temporary.empty()) ::unlink(p.temporary.c_str());
  forget_temporary_file(p.slot);
  p.slot = -1;
}

// Creates the temporary file beside `p.target` and writes `contents` into it, flushed.
std::optional<std::string> write_temporary(Pending& p, std::string_view contents, const struct stat* old) {
  // A new file gets 0666 less the umask, applied by the kernel; an existing one at most its own
  // mode until fchmod gives it exactly that (the umask may have taken bits away).
  std::string reason;
  int fd = open_temporary_beside(p.target, old ? (old->st_mode & 0777) : 0666, p.temporary, p.slot, reason);
  if (fd < 0) return reason;
  auto fail = [&](const char* what) {
    std::string why = errno_text(what);
    ::close(fd);
    discard(p);
    return why;
  };
  std::size_t written = 0;
  while (written < contents.size()) {
    ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail("cannot write");
    }
    written += static_cast<std::size_t>(n);
  }
  if (old && ::fchmod(fd, old->st_mode & 07777) != 0) return fail("cannot keep the file's mode");
  if (::fsync(fd) != 0) return fail("cannot flush");
  if (::close(fd) != 0) {
    reason = errno_text("cannot close");
    discard(p);
    return reason;
  }
  return std::nullopt;
}

// Puts back what the renames before a failed one replaced.
void roll_back(std::vector<Pending>& done) {
  for (Pending& p : done) {
    if (p.existed && !p.backup.empty()) ::rename(p.backup.c_str(), p.target.c_str());
    else if (!p.existed) ::unlink(p.target.c_str());
  }
}

// SIGINT, SIGTERM and SIGHUP held back in this thread while the renames run, so that a handler
// does not end the program between two of them.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
    ::pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t old_{};
};

std::optional<WriteFailure> rename_all(std::vector<Pending>& pending) {
  SignalsHeld held;
  for (Pending& p : pending) {  // keep the old files reachable until every rename has succeeded
    if (!p.existed) continue;
    p.backup = p.temporary + ".old";
    p.backup_slot = remember_temporary_file(p.backup);
    if (::link(p.target.c_str(), p.backup.c_str()) != 0) {
      WriteFailure f{p.target, errno_text("cannot keep the old file until the new one is complete")};
      forget_temporary_file(p.backup_slot);
      p.backup.clear();
      for (Pending& q : pending) {
        if (!q.backup.empty()) ::unlink(q.backup.c_str());
        forget_temporary_file(q.backup_slot);
        discard(q);
      }
      return f;
    }
  }
  std::vector<Pending> done;
  for (std::size_t i = 0; i < pending.size(); ++i) {
    Pending& p = pending[i];
    if (::rename(p.temporary.c_str(), p.target.c_str()) != 0) {
      WriteFailure f{p.target, errno_text("cannot rename into place")};
      roll_back(done);
      for (Pending& q : pending) {
        if (!q.backup.empty()) ::unlink(q.backup.c_str());
        forget_temporary_file(q.backup_slot);
      }
      for (std::size_t k = i; k < pending.size(); ++k) discard(pending[k]);
      for (Pending& q : done) forget_temporary_file(q.slot);
      return f;
    }
    done.push_back(p);
  }
  for (Pending& p : pending) {
    if (!p.backup.empty()) ::unlink(p.backup.c_str());
    forget_temporary_file(p.backup_slot);
    forget_temporary_file(p.slot);
  }
  return std::nullopt;
}

}  // namespace

int open_temporary_beside(const std::string& target, unsigned mode, std::string& temporary, int& slot,
                          std::string& reason) {
  fs::path t(target);
  fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
  for (int attempt = 0; attempt < 100; ++attempt) {
    temporary = (dir / ("." + t.filename().string() + ".tmp-" + random_suffix())).string();
    slot = remember_temporary_file(temporary);
    int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, static_cast<mode_t>(mode));
    if (fd >= 0) return fd;
    int error = errno;
    forget_temporary_file(slot);
    slot = -1;
    if (error != EEXIST) {
      reason = "cannot create a temporary file in '" + dir.string() + "': " + std::strerror(error);
      temporary.clear();
      return -1;
    }
  }
  reason = "cannot create a temporary file in '" + dir.string() + "'";
  temporary.clear();
  return -1;
}

std::optional<std::string> output_target(const std::string& path, const std::vector<std::string>& inputs,
                                         std::string& reason) {
  struct stat st {};
  std::string target = path;
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    std::error_code ec;
    fs::path resolved = fs::canonical(path, ec);
    if (ec) {
      reason = "it is a symbolic link to nothing (" + ec.message() + ")";
      return std::nullopt;
    }
    target = resolved.string();
  }
  if (::stat(target.c_str(), &st) != 0) {
    if (errno == ENOENT) return target;  // a new file; whether its folder exists, creating it tells
    reason = std::strerror(errno);
    return std::nullopt;
  }
  if (!S_ISREG(st.st_mode)) {
    reason = S_ISDIR(st.st_mode)   ? "it is a directory"
             : S_ISFIFO(st.st_mode) ? "it is a FIFO; outputs replace regular files only"
             : S_ISSOCK(st.st_mode) ? "it is a socket; outputs replace regular files only"
                                    : "it is a device; outputs replace regular files only";
    return std::nullopt;
  }
  for (const std::string& in : inputs) {
    struct stat other {};
    if (in != "-" && ::stat(in.c_str(), &other) == 0 && other.st_dev == st.st_dev && other.st_ino == st.st_ino) {
      reason = "it is one of the inputs ('" + in + "'), which the output would replace";
      return std::nullopt;
    }
  }
  return target;
}

std::optional<WriteFailure> write_files_atomically(const std::vector<OutputFile>& files,
                                                   const std::vector<std::string>& inputs) {
  std::vector<Pending> pending;
  auto give_up = [&](WriteFailure f) {
    for (Pending& p : pending) discard(p);
    return f;
  };
  for (const OutputFile& f : files) {
    std::string reason;
    std::optional<std::string> target = output_target(f.path, inputs, reason);
    if (!target) return give_up({f.path, reason});
    for (const Pending& p : pending) {
      if (p.target == *target) return give_up({f.path, "it is named twice in one output"});
    }
    struct stat old {};
    Pending p;
    p.target = *target;
    p.existed = ::stat(target->c_str(), &old) == 0;
    if (auto failure = write_temporary(p, f.contents, p.existed ? &old : nullptr)) return give_up({f.path, *failure});
    pending.push_back(std::move(p));
  }
  if (auto failure = rename_all(pending)) {
    for (const OutputFile& f : files) {  // name the file as it was given, not as resolved
      std::string reason;
      if (output_target(f.path, {}, reason) == failure->path) failure->path = f.path;
    }
    return failure;
  }
  return std::nullopt;
}

std::optional<std::string> write_file_atomically(const std::string& path, std::string_view contents,
                                                 const std::vector<std::string>& inputs) {
  if (auto failure = write_files_atomically({{path, contents}}, inputs)) return failure->reason;
  return std::nullopt;
}

int remember_temporary_file(const std::string& path) {
  if (path.size() >= path_capacity) return -1;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    int expected = 0;
    if (!slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(slots[i].path.data(), path.c_str(), path.size() + 1);
    slots[i].state.store(2, std::memory_order_release);
    return static_cast<int>(i);
  }
  return -1;
}

void forget_temporary_file(int slot) {
  if (slot < 0 || static_cast<std::size_t>(slot) >= slots.size()) return;
  slots[static_cast<std::size_t>(slot)].state.store(0, std::memory_order_release);
}

void remove_temporary_files() noexcept {
  for (Slot& s : slots) {
    if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path.data());
  }
}

}  // namespace aip::support
