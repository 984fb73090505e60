// The diagnostic table and the collecting engine.
#include "aip/diag/diagnostic.hpp"

#include <algorithm>
#include <array>

namespace aip::diag {

namespace {
constexpr std::array table = {
#define AIP_DIAG(id, severity, format) DiagInfo{#id, Severity::severity, format},
#include "aip/diag/messages.def"
#undef AIP_DIAG
};
}  // namespace

const DiagInfo& info(DiagId id) { return table.at(static_cast<std::size_t>(id)); }

std::string_view to_string(Severity s) {
  switch (s) {
    case Severity::note: return "note";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
  }
  return "error";
}

DiagnosticEngine::Builder DiagnosticEngine::add(DiagId id, SourceRange range, std::string message) {
  Severity severity = info(id).severity;
  if (saturated_) return {*this, diagnostics_.size() + 1};  // dropped: notes go nowhere
  if (severity == Severity::error && ++errors_ > error_limit_) {
    saturated_ = true;
    diagnostics_.push_back(make_diagnostic(DiagId::too_many_errors, {}, error_limit_));
    return {*this, diagnostics_.size() + 1};
  }
  diagnostics_.push_back({id, severity, range, std::move(message), {}});
  return {*this, diagnostics_.size() - 1};
}

void DiagnosticEngine::sort_by_location() {
  std::stable_sort(diagnostics_.begin(), diagnostics_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    if (a.id == DiagId::too_many_errors || b.id == DiagId::too_many_errors) {
      return b.id == DiagId::too_many_errors && a.id != DiagId::too_many_errors;
    }
    return std::pair(a.range.file, a.range.begin) < std::pair(b.range.file, b.range.begin);
  });
}

void DiagnosticEngine::clear() {
  diagnostics_.clear();
  errors_ = 0;
  saturated_ = false;
}

}  // namespace aip::diag
