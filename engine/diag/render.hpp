// Diagnostic consumers: clang-style text for people, JSON for tools.
#pragma once

#include <functional>
#include <optional>
#include <ostream>
#include <span>
#include <string>

#include "aip/diag/diagnostic.hpp"

namespace aip::diag {

/// Names a position in place of `path:line:col`: given the file and the line and column there, the
/// text to print before the severity, or nullopt for the usual `path:line:col`.
using PositionName = std::function<std::optional<std::string>(FileId file, LineCol at)>;

struct TextStyle {
  bool color = false;           ///< ANSI colours, for terminals
  std::string program = "aip";  ///< names diagnostics that have no source position
  /// Where set, names positions its own way; an empty name leaves the position out (the source
  /// line and caret still show it). A shell that keeps each input line as a file of one line
  /// numbers them as lines of one session with it (`<stdin>:4:3`).
  PositionName position_name;
};

/// `file:line:col: error: message`, the source line, a caret under the range (with `~` to its end
/// on the same line), then each note the same way. Without a position: `program: error: message`.
void render_text(std::ostream& out, const SourceManager& sources, const Diagnostic& d, const TextStyle& style = {});
void render_text(std::ostream& out, const SourceManager& sources, std::span<const Diagnostic> ds,
                 const TextStyle& style = {});

/// A JSON array: [{"id", "severity", "message", "file", "line", "column", "end_line",
/// "end_column", "notes": [...]}]; positions are omitted for diagnostics without one.
[[nodiscard]] std::string render_json(const SourceManager& sources, std::span<const Diagnostic> ds);

/// Escapes a string for a JSON string literal (without the quotes).
[[nodiscard]] std::string json_escape(std::string_view s);

}  // namespace aip::diag
