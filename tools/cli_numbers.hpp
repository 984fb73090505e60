// Strict number options for the tools' command lines: CLI11 glue over support/option_values.hpp,
// shared by aipc and aip-repl so that both refuse -5, 2^64, nan or 0.0005 the same way.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "aip/support/option_values.hpp"

namespace aip::tools {

/// Adds `name`, a whole number in [min, max] stored in `target` (which must outlive parsing);
/// anything else is a CLI11 validation error naming the option.
template <typename T>
CLI::Option* add_count_option(CLI::App& app, const std::string& name, T& target, std::uint64_t min, std::uint64_t max,
                              const std::string& help) {
  return app.add_option_function<std::string>(
      name,
      [&target, name, min, max](const std::string& text) {
        std::string error;
        std::optional<std::uint64_t> v = support::parse_count(text, min, max, error);
        if (!v) throw CLI::ValidationError(name, error);
        target = static_cast<T>(*v);
      },
      help);
}

/// Adds `name`, seconds as support::parse_timeout reads them, handed to `set` in milliseconds.
template <typename Set>
CLI::Option* add_timeout_option(CLI::App& app, const std::string& name, Set set, const std::string& help) {
  return app.add_option_function<std::string>(
      name,
      [set, name](const std::string& text) {
        std::string error;
        std::optional<std::chrono::milliseconds> t = support::parse_timeout(text, error);
        if (!t) throw CLI::ValidationError(name, error);
        set(*t);
      },
      help);
}

}  // namespace aip::tools
