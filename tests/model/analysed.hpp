// What the semantic-analysis tests share: one text (or set of files) analysed, with its sources
// and diagnostics kept for inspection, and typed access into the model.
#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/model/sema.hpp"

namespace aip::model::testing {

struct Analysed {
  diag::SourceManager sources;
  diag::DiagnosticEngine diags{1000};
  Model model;

  explicit Analysed(const std::string& text, const SemaOptions& options = {})
      : model(analyse_text("test.aip", text, sources, diags, options)) {}
  Analysed(const std::vector<std::string>& files, const SemaOptions& options)
      : model(analyse(files, sources, diags, options)) {}

  /// The ids of the diagnostics, in the order reported.
  [[nodiscard]] std::vector<std::string> ids() const {
    std::vector<std::string> out;
    for (const diag::Diagnostic& d : diags.diagnostics()) out.emplace_back(diag::info(d.id).name);
    return out;
  }
  /// `line:col: message`, with notes indented: what a failing expectation prints.
  [[nodiscard]] std::string messages() const {
    std::string out;
    for (const diag::Diagnostic& d : diags.diagnostics()) {
      out += where(d.range) + ": " + d.message + "\n";
      for (const diag::Note& n : d.notes) out += "  " + where(n.range) + ": note: " + n.message + "\n";
    }
    return out;
  }
  [[nodiscard]] std::string where(diag::SourceRange r) const {
    if (!r.valid()) return "-";
    diag::LineCol p = sources.position(r);
    return std::to_string(p.line) + ":" + std::to_string(p.column);
  }
  /// The text a range covers.
  [[nodiscard]] std::string_view text(diag::SourceRange r) const {
    if (!r.valid()) return "<no range>";
    return std::string_view(sources.file(r.file).text()).substr(r.begin, r.end - r.begin);
  }
  /// The one diagnostic reported; fails the test if there is not exactly one.
  [[nodiscard]] const diag::Diagnostic& only() const {
    EXPECT_EQ(diags.diagnostics().size(), 1U) << messages();
    if (diags.diagnostics().empty()) throw std::logic_error("no diagnostic");
    return diags.diagnostics().front();
  }
  [[nodiscard]] const Characteristic& characteristic(std::string_view name) const {
    const Characteristic* c = model.characteristic(name);
    if (!c) throw std::logic_error("no characteristic " + std::string(name));
    return *c;
  }
  [[nodiscard]] const Instance& instance(std::string_view name) const {
    const Instance* i = model.instance(name);
    if (!i) throw std::logic_error("no instance " + std::string(name));
    return *i;
  }
  [[nodiscard]] const Task& task(std::string_view name) const {
    const Task* t = model.task(name);
    if (!t) throw std::logic_error("no task " + std::string(name));
    return *t;
  }
  [[nodiscard]] const Value& value(std::string_view object, const std::string& property) const {
    return instance(object).values.at(property);
  }
  /// The names of a characteristic's linearisation, itself first.
  [[nodiscard]] std::vector<std::string> linearization(std::string_view name) const {
    return names(characteristic(name).linearization);
  }
  [[nodiscard]] std::vector<std::string> instance_linearization(std::string_view name) const {
    return names(instance(name).linearization);
  }

 private:
  static std::vector<std::string> names(const std::vector<const Characteristic*>& cs) {
    std::vector<std::string> out;
    for (const Characteristic* c : cs) out.push_back(c->name);
    return out;
  }
};

}  // namespace aip::model::testing
