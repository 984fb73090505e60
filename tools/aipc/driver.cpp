// Shared plumbing of the aipc commands.
#include "driver.hpp"

#include <iostream>

#include <unistd.h>

#include <fmt/format.h>

#include "aip/codegen/trace.hpp"
#include "aip/support/file.hpp"

namespace aip::cli {

std::optional<diag::FileId> Driver::load(const std::string& path) {
  auto id = support::load_file(sources, diags, path, options.max_input_bytes);
  if (!id) load_failed_ = true;
  return id;
}

void Driver::flush_diagnostics() {
  diags.sort_by_location();
  if (options.diagnostics == "json") {
    if (!diags.diagnostics().empty()) std::cerr << diag::render_json(sources, diags.diagnostics());
  } else {
    diag::TextStyle style;
    style.program = "aipc";
    style.color = options.color == "always" || (options.color == "auto" && ::isatty(STDERR_FILENO));
    diag::render_text(std::cerr, sources, diags.diagnostics(), style);
  }
  std::cerr.flush();
  printed_errors_ += diags.error_count();
  diags.clear();
}

temporal::SearchLimits Driver::search_limits() const {
  temporal::SearchLimits limits;
  limits.max_nodes = options.max_search_nodes != 0 ? options.max_search_nodes : 10'000'000;
  limits.timeout = std::chrono::milliseconds(static_cast<std::int64_t>(options.timeout_seconds * 1000));
  return limits;
}

model::SemaOptions Driver::sema_options() const {
  model::SemaOptions o;
  o.include_dirs = options.include_dirs;
  o.installed_root = installed_root();
  o.verbose = options.verbose;
  o.max_files = options.max_files;
  o.max_ancestors = options.max_ancestors;
  o.max_input_bytes = options.max_input_bytes;
  o.temporal_limits = search_limits();
  return o;
}

std::string Driver::position(const diag::SourceRange& where) const { return codegen::position(sources, where); }

std::string installed_root() { return support::data_root(AIP_SOURCE_DIR); }

bool Driver::emit(const std::string& text) {
  if (options.output.empty() || options.output == "-") {
    std::cout << text;
    std::cout.flush();
    return static_cast<bool>(std::cout);
  }
  if (auto err = support::write_file_atomically(options.output, text)) {
    diags.report(diag::DiagId::cannot_write, {}, options.output, *err);
    return false;
  }
  return true;
}

}  // namespace aip::cli
