// The REPL's input as source text, and its diagnostics printed through diag's renderer.
#pragma once

#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/diag/render.hpp"
#include "aip/diag/source.hpp"

namespace aip::repl {

/// Every text the session has read: one source file per input line (so that an assertion points
/// at the line that made it) and each loaded network file whole.
class Sources {
 public:
  /// `session_name` names the input lines in diagnostics, e.g. `<stdin>`.
  explicit Sources(std::string session_name) : session_name_(std::move(session_name)) {}

  /// Adds the next input line (without its terminator); its line number is one more than the last.
  diag::FileId add_line(std::string text);
  /// Where commands add the files they read; any file added here that add_line did not make
  /// counts as a loaded file.
  diag::SourceManager& files() { return manager_; }

  [[nodiscard]] const diag::SourceManager& manager() const { return manager_; }
  [[nodiscard]] const std::string& session_name() const { return session_name_; }
  /// The session line number of a file made by add_line; 0 for a loaded file.
  [[nodiscard]] std::uint32_t session_line(diag::FileId f) const;
  /// Where a range is, for people: `line 4` for session input, `net.txt:3` for a file.
  [[nodiscard]] std::string describe(diag::SourceRange r) const;

 private:
  std::string session_name_;
  diag::SourceManager manager_;
  std::vector<std::uint32_t> session_line_;  // by FileId
  std::uint32_t lines_ = 0;
};

struct ReportStyle {
  bool positions = true;  ///< print `<stdin>:LINE:COL:` before messages about session lines
  bool color = false;     ///< ANSI colours
};

/// Prints each diagnostic as it is reported (diag::render_text, as aipc does) and counts the errors
/// among them. A session line is named by its number in the session, not as line 1 of its file.
class Reporter {
 public:
  Reporter(std::ostream& err, const Sources& sources, ReportStyle style);

  /// One message of messages.def (the REPL's section, or the library's where they share a situation).
  template <typename... Args>
  void report(diag::DiagId id, diag::SourceRange where, Args&&... args) {
    report(diag::make_diagnostic(id, where, std::forward<Args>(args)...));
  }
  void report(const diag::Diagnostic& d);
  /// The library's diagnostics, e.g. from a network reader.
  void report(std::span<const diag::Diagnostic> diagnostics);

  [[nodiscard]] std::size_t error_count() const { return errors_; }

 private:
  std::ostream* err_;
  const Sources* sources_;
  diag::TextStyle style_;
  std::size_t errors_ = 0;
};

}  // namespace aip::repl
