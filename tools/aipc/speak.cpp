// espeak-ng run as a child process: the words on its standard input, the speech into a WAV file.
#include "speak.hpp"

#include <fcntl.h>
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX declares sigaction here
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "aip/support/output.hpp"

namespace aip::cli {

namespace {

std::atomic<pid_t> speaking{0};  // the espeak-ng child while it runs, for stop_speaking

// Forgets the temporary file when the run is over, whichever way.
struct Forget {
  int slot;
  ~Forget() { support::forget_temporary_file(slot); }
};

}  // namespace

void stop_speaking() noexcept {
  if (pid_t child = speaking.load(); child > 0 && ::kill(child, SIGTERM) == 0) {
    while (::waitpid(child, nullptr, 0) < 0 && errno == EINTR) {  // gone before aipc is
    }
  }
}

std::optional<SpeakError> speak_to_wav(const std::string& words, const std::string& path,
                                       const std::vector<std::string>& inputs) {
  // The WAV goes where any output goes (a regular file, its mode kept), through a temporary
  // file with an unpredictable name that a signal handler removes.
  std::string reason;
  std::optional<std::string> target = support::output_target(path, inputs, reason);
  if (!target) return SpeakError{false, reason};
  struct stat before {};
  const bool existed = ::stat(target->c_str(), &before) == 0;
  std::string temporary;
  int slot = -1;
  int fd = support::open_temporary_beside(*target, existed ? (before.st_mode & 0777) : 0666, temporary, slot, reason);
  if (fd < 0) return SpeakError{false, reason};
  Forget forget{slot};
  ::close(fd);
  int in[2];
  if (::pipe(in) != 0) {
    SpeakError e{false, std::strerror(errno)};
    ::unlink(temporary.c_str());
    return e;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, in[1]);
  posix_spawn_file_actions_addclose(&actions, in[0]);
  std::vector<std::string> args{"espeak-ng", "-v", "en-us", "-s", "160", "-w", temporary, "--stdin"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t child = 0;
  const int spawned = ::posix_spawnp(&child, "espeak-ng", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in[0]);
  if (spawned != 0) {
    ::close(in[1]);
    ::unlink(temporary.c_str());
    if (spawned == ENOENT) return SpeakError{true, {}};
    return SpeakError{false, std::strerror(spawned)};
  }
  speaking.store(child);
  // The words, then end of input. A child that stops reading early is reported by its status.
  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &old);
  std::size_t done = 0;
  while (done < words.size()) {
    const ssize_t n = ::write(in[1], words.data() + done, words.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(in[1]);
  ::sigaction(SIGPIPE, &old, nullptr);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  speaking.store(0);
  std::error_code ec;
  // posix_spawnp finds no program only through the child's exit 127 on some C libraries.
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    std::filesystem::remove(temporary, ec);
    return SpeakError{true, {}};
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || done < words.size()) {
    std::filesystem::remove(temporary, ec);
    return SpeakError{false, WIFEXITED(status) ? fmt::format("it exited with status {}", WEXITSTATUS(status)) : "it was killed"};
  }
  if (existed) ::chmod(temporary.c_str(), before.st_mode & 07777);
  std::filesystem::rename(temporary, *target, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    return SpeakError{false, ec.message()};
  }
  return std::nullopt;
}

}  // namespace aip::cli
