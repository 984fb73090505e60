// Generating a target for a plan translated in a test.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "aip/codegen/codegen.hpp"
#include "translate/support.hpp"

namespace aip::codegen::testing {

/// Generates `target` for a translated plan, with its side files; with `errors`, the messages
/// reported go there instead of failing the test.
inline Output generate_output(const translate::testing::Translated& t, const std::string& target,
                              const std::map<std::string, std::string>& options = {}, std::string* errors = nullptr) {
  const Plugin* p = registry().find(target);
  OptionValues v;
  std::string error;
  EXPECT_TRUE(Registry::check_options(*p, options, v, error)) << error;
  const model::Problem* problem = t.world.problem;
  diag::DiagnosticEngine diags;
  const Input in{Document::program, *problem, *t.domain, t.world, t.planned, &t.result, t.loaded->sources};
  Output out = p->make()->generate(in, v, diags);
  if (!errors) {
    EXPECT_FALSE(diags.has_errors());
  }
  for (const diag::Diagnostic& x : diags.diagnostics()) {
    if (errors) *errors += x.message + "\n";
  }
  return out;
}

/// The main output of `target` for a translated plan.
inline std::string generate(const translate::testing::Translated& t, const std::string& target,
                            const std::map<std::string, std::string>& options = {}, std::string* errors = nullptr) {
  return generate_output(t, target, options, errors).text;
}

}  // namespace aip::codegen::testing
