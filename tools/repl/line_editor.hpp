// Line editing for the interactive REPL: libedit's readline interface (BSD licensed), with
// history and tab completion.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aip::repl {

/// What may complete the word under the cursor.
struct Completions {
  std::vector<std::string> words;  ///< candidates; only those starting with the word are offered
  bool files = false;              ///< complete file names instead
};

/// Reads lines from the terminal. One instance at a time: libedit keeps global state.
class LineEditor {
 public:
  /// `before` is the line up to the word being completed, `word` the word itself.
  using Completer = std::function<Completions(std::string_view before, std::string_view word)>;

  /// Loads history from `history_file` when it is not empty; the file is rewritten on destruction.
  LineEditor(std::string history_file, Completer completer);
  ~LineEditor();
  LineEditor(const LineEditor&) = delete;
  LineEditor& operator=(const LineEditor&) = delete;

  /// The next line without its terminator, or nullopt at end of input (Ctrl-D). Ctrl-C drops
  /// the line being typed and prompts again.
  std::optional<std::string> read(const std::string& prompt);
  /// Raised by Ctrl-C while a command runs (cleared at each prompt): the session's search limits
  /// point at it, so a search stops with `unknown` ("interrupted") and the session goes on.
  static const std::atomic<bool>& interrupt_flag();

 private:
  std::optional<std::string> finish(char* raw);

  std::string history_file_;
};

}  // namespace aip::repl
