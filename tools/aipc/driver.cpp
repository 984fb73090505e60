// Shared plumbing of the aipc commands.
#include "driver.hpp"

#include <iostream>

#include <unistd.h>

#include <fmt/format.h>

#include "aip/support/file.hpp"

namespace aip::cli {

std::optional<diag::FileId> Driver::load(const std::string& path) {
  auto id = support::load_file(sources, diags, path, options.max_input_bytes);
  if (!id) load_failed_ = true;
  return id;
}

void Driver::flush_diagnostics() { print(sources, diags); }

void Driver::flush_diagnostics(pipeline::Compilation& c) {
  print(c.sources(), c.diagnostics());
  print(sources, diags);
}

void Driver::print(const diag::SourceManager& from, diag::DiagnosticEngine& engine) {
  engine.sort_by_location();
  if (options.diagnostics == "json") {
    if (!engine.diagnostics().empty()) std::cerr << diag::render_json(from, engine.diagnostics());
  } else {
    diag::TextStyle style;
    style.program = "aipc";
    style.color = options.color == "always" || (options.color == "auto" && ::isatty(STDERR_FILENO));
    diag::render_text(std::cerr, from, engine.diagnostics(), style);
  }
  std::cerr.flush();
  printed_errors_ += engine.error_count();
  engine.clear();
}

std::chrono::milliseconds Driver::timeout() const {
  return std::chrono::milliseconds(static_cast<std::int64_t>(options.timeout_seconds * 1000));
}

temporal::SearchLimits Driver::search_limits() const {
  temporal::SearchLimits limits;
  limits.max_nodes = options.max_search_nodes != 0 ? options.max_search_nodes : 10'000'000;
  limits.timeout = timeout();
  limits.strategy = options.strategy;
  return limits;
}

model::SemaOptions Driver::sema_options() const {
  model::SemaOptions o;
  o.include_dirs = options.include_dirs;
  o.installed_root = support::data_root();
  o.verbose = options.verbose;
  o.max_files = options.max_files;
  o.max_ancestors = options.max_ancestors;
  o.max_input_bytes = options.max_input_bytes;
  o.temporal_limits = search_limits();
  return o;
}

pipeline::Options Driver::pipeline_options() const {
  pipeline::Options o;
  o.sema = sema_options();
  o.data_root = o.sema.installed_root;
  if (options.max_search_nodes != 0) o.planner.max_nodes = options.max_search_nodes;
  o.planner.timeout = timeout();
  return o;
}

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
