// The entry points of semantic analysis.
#include "aip/model/sema.hpp"

#include "aip/model/analyzer.hpp"
#include "aip/model/modules.hpp"

namespace aip::model {

Model analyse(const std::vector<std::string>& files, diag::SourceManager& sources, diag::DiagnosticEngine& diags,
              const SemaOptions& options) {
  ModuleLoader loader(sources, diags, options);
  for (const std::string& f : files) loader.load_root(f);
  Model model;
  detail::Analyzer(model, sources, diags, options).run(loader.files(), loader.every_import_loaded());
  return model;
}

Model analyse_text(const std::string& name, const std::string& text, diag::SourceManager& sources,
                   diag::DiagnosticEngine& diags, const SemaOptions& options) {
  ModuleLoader loader(sources, diags, options);
  loader.load_text(name, text);
  Model model;
  detail::Analyzer(model, sources, diags, options).run(loader.files(), loader.every_import_loaded());
  return model;
}

}  // namespace aip::model
