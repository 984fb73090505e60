// libedit glue. The readline-compatible interface takes plain C callbacks, so the completer and
// the current candidates live in this file's state.
#include "line_editor.hpp"

#include <editline/readline.h>
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX declares sigaction here

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace aip::repl {

namespace {

constexpr int history_limit = 1000;

LineEditor::Completer completer;     // NOLINT: libedit calls back without a context pointer
std::vector<std::string> candidates;  // NOLINT
std::size_t next_candidate = 0;       // NOLINT
std::string last_line;                // NOLINT: the newest history entry, not repeated
volatile std::sig_atomic_t interrupted = 0;  // NOLINT: set by Ctrl-C

std::atomic<bool> stop_command{false};      // NOLINT: set by Ctrl-C, read by the searches

void on_interrupt(int /*signal*/) {
  interrupted = 1;
  stop_command.store(true, std::memory_order_relaxed);
}

char* next_match(const char* /*text*/, int state) {
  if (state == 0) next_candidate = 0;
  if (next_candidate >= candidates.size()) return nullptr;
  return strdup(candidates[next_candidate++].c_str());
}

char** attempt_completion(const char* text, int start, int /*end*/) {
  std::string_view word(text);
  Completions c = completer ? completer(std::string_view(rl_line_buffer, static_cast<std::size_t>(start)), word)
                            : Completions{};
  if (c.files) {
    rl_attempted_completion_over = 0;  // let libedit complete file names
    return nullptr;
  }
  rl_attempted_completion_over = 1;
  candidates.clear();
  for (std::string& w : c.words) {
    if (w.starts_with(word)) candidates.push_back(std::move(w));
  }
  if (candidates.empty()) return nullptr;
  return rl_completion_matches(text, next_match);
}

}  // namespace

LineEditor::LineEditor(std::string history_file, Completer c) : history_file_(std::move(history_file)) {
  completer = std::move(c);
  rl_readline_name = "aip-repl";  // selects this program's section of ~/.editrc
  rl_basic_word_break_characters = " \t\n[](),";
  rl_attempted_completion_function = attempt_completion;
  // Ctrl-C abandons the line being typed instead of ending the session.
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  using_history();
  stifle_history(history_limit);
  if (!history_file_.empty()) read_history(history_file_.c_str());
}

LineEditor::~LineEditor() {
  if (!history_file_.empty() && write_history(history_file_.c_str()) == 0) {
    history_truncate_file(history_file_.c_str(), history_limit);
  }
  rl_attempted_completion_function = nullptr;
  completer = nullptr;
}

const std::atomic<bool>& LineEditor::interrupt_flag() { return stop_command; }

std::optional<std::string> LineEditor::read(const std::string& prompt) {
  for (;;) {
    interrupted = 0;
    stop_command.store(false, std::memory_order_relaxed);  // a Ctrl-C from now on is for the next command
    char* raw = readline(prompt.c_str());
    if (raw != nullptr || !interrupted) {
      return finish(raw);
    }
    std::fputs("\n", stdout);  // Ctrl-C: drop the line, prompt again
  }
}

std::optional<std::string> LineEditor::finish(char* raw) {
  if (raw == nullptr) return std::nullopt;
  std::string line(raw);
  std::free(raw);  // NOLINT: readline allocates with malloc
  if (line.find_first_not_of(" \t") != std::string::npos && line != last_line) {
    add_history(line.c_str());
    last_line = line;
    if (!history_file_.empty()) write_history(history_file_.c_str());  // survives a crash or a kill
  }
  return line;
}

}  // namespace aip::repl
