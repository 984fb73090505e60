// Diagnostics shared by every stage: an id from one table, a severity, a message, a source range
// and notes at related places. The library reports; drivers decide how to print and exit.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "aip/diag/source.hpp"

namespace aip::diag {

enum class Severity : std::uint8_t { note, warning, error };

/// Every diagnostic aip can emit, from `messages.def`.
enum class DiagId : std::uint16_t {
#define AIP_DIAG(id, severity, format) id,
#include "aip/diag/messages.def"
#undef AIP_DIAG
};

struct DiagInfo {
  std::string_view name;
  Severity severity;
  std::string_view format;
};

/// The table row of a diagnostic id.
[[nodiscard]] const DiagInfo& info(DiagId id);
[[nodiscard]] std::string_view to_string(Severity s);

struct Note {
  DiagId id;
  SourceRange range;
  std::string message;
};

struct Diagnostic {
  DiagId id;
  Severity severity;
  SourceRange range;
  std::string message;
  std::vector<Note> notes;
};

/// The message of `id`: its format in messages.def with `args`.
template <typename... Args>
[[nodiscard]] std::string format_message(DiagId id, Args&&... args) {
  return fmt::format(fmt::runtime(info(id).format), std::forward<Args>(args)...);
}

/// The diagnostic `id` at `range`, of the table's severity and without notes: for a program that
/// prints each diagnostic as it arises (the REPL) rather than collecting them in an engine.
template <typename... Args>
[[nodiscard]] Diagnostic make_diagnostic(DiagId id, SourceRange range, Args&&... args) {
  return {id, info(id).severity, range, format_message(id, std::forward<Args>(args)...), {}};
}

/// The note `id` at `range`, to add to a diagnostic's `notes`.
template <typename... Args>
[[nodiscard]] Note make_note(DiagId id, SourceRange range, Args&&... args) {
  return {id, range, format_message(id, std::forward<Args>(args)...)};
}

/// Collects diagnostics in the order they are reported. Not thread-safe.
class DiagnosticEngine {
 public:
  /// Adds notes to the diagnostic just reported.
  class Builder {
   public:
    Builder(DiagnosticEngine& engine, std::size_t index) : engine_(&engine), index_(index) {}
    template <typename... Args>
    Builder& note(DiagId id, SourceRange range, Args&&... args) {
      if (index_ < engine_->diagnostics_.size()) {
        engine_->diagnostics_[index_].notes.push_back(make_note(id, range, std::forward<Args>(args)...));
      }
      return *this;
    }

   private:
    DiagnosticEngine* engine_;
    std::size_t index_;
  };

  /// Past `error_limit` errors, one `too_many_errors` diagnostic is added and later ones dropped.
  explicit DiagnosticEngine(std::size_t error_limit = 50) : error_limit_(error_limit) {}

  template <typename... Args>
  Builder report(DiagId id, SourceRange range, Args&&... args) {
    return add(id, range, format_message(id, std::forward<Args>(args)...));
  }

  [[nodiscard]] const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  [[nodiscard]] std::size_t error_count() const { return errors_; }
  [[nodiscard]] bool has_errors() const { return errors_ > 0; }
  /// True once the error limit was reached: callers may stop early.
  [[nodiscard]] bool saturated() const { return saturated_; }
  /// Orders diagnostics by file and position (stable), so output does not depend on stage order.
  void sort_by_location();
  void clear();

 private:
  Builder add(DiagId id, SourceRange range, std::string message);

  std::vector<Diagnostic> diagnostics_;
  std::size_t errors_ = 0;
  std::size_t error_limit_;
  bool saturated_ = false;
};

}  // namespace aip::diag
