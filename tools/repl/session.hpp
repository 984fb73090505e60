// One REPL session: the assertion network, every line read so far, and what the commands share.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "aip/pipeline/compilation.hpp"
#include "aip/temporal/assertions.hpp"
#include "line_editor.hpp"
#include "report.hpp"

namespace aip::repl {

/// A word of a command line and where it was typed.
struct Word {
  std::string text;
  diag::SourceRange range;
};

struct SessionOptions {
  temporal::SearchLimits limits;
  std::size_t max_input_bytes = std::size_t{64} << 20U;  ///< larger files are not loaded
  std::size_t max_network_nodes = 4096;                  ///< larger networks are not loaded
  /// As aipc's: `plan` keeps plans and expansions within `max_steps` steps; `load FILE.aip` and
  /// `plan` read at most `max_files` files holding at most `max_declarations` declarations, and
  /// no characteristic with more than `max_ancestors` ancestors.
  std::size_t max_steps = planner::PlannerLimits{}.max_steps;
  std::size_t max_declarations = model::SemaOptions{}.max_declarations;
  std::size_t max_files = model::SemaOptions{}.max_files;
  std::size_t max_ancestors = model::SemaOptions{}.max_ancestors;
  ReportStyle style;
  std::string input_name = "<stdin>";  ///< names session lines in diagnostics
  std::vector<std::string> include_dirs;  ///< -I DIR: where `load FILE.aip` finds imports
  std::string data_root;                  ///< the folder holding the installed stdlib/
};

class Session {
 public:
  SessionOptions options;
  std::string last_aip;  ///< the .aip file last loaded or planned from: `plan PROBLEM` plans from it

  /// How `load FILE.aip` and `plan` compile files: the session's -I, stdlib and limits.
  [[nodiscard]] pipeline::Options compilation_options() const {
    pipeline::Options o;
    o.sema.include_dirs = options.include_dirs;
    o.sema.max_input_bytes = options.max_input_bytes;
    o.sema.max_declarations = options.max_declarations;
    o.sema.max_files = options.max_files;
    o.sema.max_ancestors = options.max_ancestors;
    o.sema.temporal_limits = options.limits;
    o.data_root = options.data_root;
    o.sema.cancel = options.limits.cancel;  // Ctrl-C stops reading, analysis and planning too
    o.planner = planner::PlannerLimits{};
    o.planner.timeout = options.limits.timeout;
    o.planner.max_steps = options.max_steps;
    o.planner.cancel = options.limits.cancel;
    return o;
  }

  Session(SessionOptions opts, std::ostream& out, std::ostream& err);

  /// Runs one input line (a command, an assertion, a comment or nothing). False once the session
  /// should end.
  bool execute(std::string line);
  /// 0 if no command failed so far, 1 otherwise.
  [[nodiscard]] int exit_status() const { return reporter_.error_count() == 0 ? 0 : 1; }
  /// The errors reported so far.
  [[nodiscard]] std::size_t error_count() const { return reporter_.error_count(); }
  /// Candidates for tab completion of `word`, given the line before it.
  [[nodiscard]] Completions complete(std::string_view before, std::string_view word) const;

  // --- for the commands ------------------------------------------------------------------------
  temporal::AssertionNetwork& network() { return network_; }
  [[nodiscard]] const temporal::AssertionNetwork& network() const { return network_; }
  void replace_network(temporal::AssertionNetwork n) { network_ = std::move(n); }
  /// Prints one of messages.def's messages at `where` (an error makes the exit status 1).
  template <typename... Args>
  void report(diag::DiagId id, diag::SourceRange where, Args&&... args) {
    reporter_.report(id, where, std::forward<Args>(args)...);
  }
  void report(const diag::Diagnostic& d) { reporter_.report(d); }
  void report(std::span<const diag::Diagnostic> ds) { reporter_.report(ds); }
  Sources& sources() { return sources_; }
  std::ostream& out() { return *out_; }
  void end() { ended_ = true; }

  /// The node a word names; otherwise reports an error (with a suggestion) and returns nullopt.
  std::optional<temporal::NodeId> node(const Word& w);
  [[nodiscard]] std::vector<std::string> node_names() const;
  /// `t1 [s] t2`, in the names of `net`.
  [[nodiscard]] static std::string describe(const temporal::Network& net, const temporal::Assertion& a);
  /// Where a refused assertion came from, which decides what its error says happened.
  enum class RefusedFrom : std::uint8_t {
    prompt,  ///< typed: the network is unchanged
    file,    ///< read from a file: a note that nothing was loaded follows
  };
  /// The error refusing `assertion` (`a [<] b`) at `where`: `'a [<] b' refused: it contradicts
  /// the 2 assertions noted below`, with a note at each assertion of the conflict in `net` (the
  /// refused one, index `assertions().size()`, is left out: the error itself is about it).
  [[nodiscard]] static diag::Diagnostic refusal(const temporal::AssertionNetwork& net,
                                                std::span<const std::size_t> conflict, diag::SourceRange where,
                                                const std::string& assertion, RefusedFrom from);

 private:
  void assert_line(diag::FileId file, const std::string& line);
  void unknown_command(const Word& w);

  std::ostream* out_;
  Sources sources_;
  Reporter reporter_;
  temporal::AssertionNetwork network_;
  bool ended_ = false;
};

/// Splits a line into words: blanks separate, `"…"` quotes, `#` at the start of a word begins a
/// comment, and a leading `?` is a word of its own (`?t1 t2` is `? t1 t2`).
[[nodiscard]] std::vector<Word> split_words(std::string_view line, diag::FileId file);

struct Command;

/// How the session reads one input line, decided before anything runs.
struct ParsedLine {
  enum class Kind : std::uint8_t {
    empty,      ///< blanks or a comment: nothing to do
    invalid,    ///< a NUL or a byte that is not UTF-8: `error` says where
    command,    ///< a command of the table: `command`, its arguments `words[1…]`
    assertion,  ///< `A REL B`, read by the network reader
    unknown,    ///< neither: reported as an unknown command at `words[0]`
  };
  Kind kind = Kind::empty;
  std::vector<Word> words;
  const Command* command = nullptr;
  std::optional<diag::Diagnostic> error;
};

/// Reads `line` (without its terminator) of `file`: a line is a command when its first word names
/// one, unless a relation set follows (so a node may be called `show`: `show [<] t2`); otherwise
/// an assertion when it looks like one (a relation after the first word, or a first word naming a
/// node of `known`), so that a mistyped relation gets the reader's diagnostic and a mistyped
/// command an unknown-command error.
[[nodiscard]] ParsedLine parse_line(std::string_view line, diag::FileId file, const temporal::AssertionNetwork& known);

}  // namespace aip::repl
