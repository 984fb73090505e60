// Analysing .aip text or shipped files for the planner tests, with the repository on the import
// path and any error shown in the failure.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <string>

#include "aip/diag/render.hpp"
#include "aip/model/sema.hpp"

namespace aip::planner::testing {

struct Loaded {
  diag::SourceManager sources;
  diag::DiagnosticEngine diags;
  model::Model model;
};

inline std::unique_ptr<Loaded> finish(std::unique_ptr<Loaded> l) {
  std::ostringstream listing;
  diag::render_text(listing, l->sources, l->diags.diagnostics());
  EXPECT_FALSE(l->diags.has_errors()) << listing.str();
  return l;
}

inline model::SemaOptions options() {
  model::SemaOptions o;
  o.include_dirs = {AIP_SOURCE_DIR};
  return o;
}

inline std::unique_ptr<Loaded> load_text(const std::string& text) {
  auto l = std::make_unique<Loaded>();
  l->model = model::analyse_text("test.aip", text, l->sources, l->diags, options());
  return finish(std::move(l));
}

/// `path` is relative to the repository: "examples/replace-pcb.aip".
inline std::unique_ptr<Loaded> load_file(const std::string& path) {
  auto l = std::make_unique<Loaded>();
  l->model = model::analyse({std::string(AIP_SOURCE_DIR) + "/" + path}, l->sources, l->diags, options());
  return finish(std::move(l));
}

}  // namespace aip::planner::testing
