// aip's entry header for programs that embed the engine: the compilation (load → plan →
// translate → generate) and what its results are made of. docs/embedding.md shows its use.
#pragma once

#include <string>
#include <utility>

#include "aip/codegen/codegen.hpp"
#include "aip/diag/diagnostic.hpp"
#include "aip/diag/render.hpp"
#include "aip/diag/source.hpp"
#include "aip/model/model.hpp"
#include "aip/pipeline/compilation.hpp"
#include "aip/planner/planner.hpp"
#include "aip/translate/translate.hpp"
#include "aip/version.hpp"

namespace aip {

using pipeline::AgentNeed;
using pipeline::Options;
using pipeline::Planned;
using pipeline::Report;
using pipeline::Translation;

/// The folder of the installed package's .aip libraries (`stdlib/`, `agents/`) when this program
/// is built against an installed aip (`find_package(aip)` defines AIP_DATA_DIR for it); empty
/// otherwise, and the library finds the folder itself (support::data_root).
[[nodiscard]] inline std::string packaged_data_root() {
#ifdef AIP_DATA_DIR
  return AIP_DATA_DIR;
#else
  return {};
#endif
}

/// A compilation that finds the standard library and the shipped agents where the package it
/// was built against installed them, unless `options.data_root` says otherwise.
class Compilation : public pipeline::Compilation {
 public:
  explicit Compilation(Options options = {}) : pipeline::Compilation(with_package_data(std::move(options))) {}

 private:
  static Options with_package_data(Options o) {
    if (o.data_root.empty()) o.data_root = packaged_data_root();
    return o;
  }
};

}  // namespace aip
