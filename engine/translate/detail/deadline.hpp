// The time limit and the cancel flag of one translation (TranslateLimits::timeout and ::cancel),
// which binding and both methods' searches look at as they go.
// Internal to engine/translate: the headers of detail/ are not part of the public API.
#pragma once

#include <atomic>
#include <chrono>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "aip/translate/translate.hpp"

namespace aip::translate::detail {

class Deadline {
 public:
  /// Starts the clock: the limit counts from the translation's start.
  explicit Deadline(const TranslateLimits& limits)
      : at_(std::chrono::steady_clock::now() + limits.timeout), timeout_(limits.timeout), cancel_(limits.cancel) {}

  /// Why the translation must stop now: the flag was raised, or the time limit passed; nullopt
  /// while neither. Reads the clock at each call (a call per partial ordering costs far less
  /// than the ordering).
  [[nodiscard]] std::optional<std::string> passed() const {
    if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) return std::string("interrupted");
    if (timeout_.count() > 0 && std::chrono::steady_clock::now() >= at_)
      return fmt::format("the time limit ({} ms) was reached (raise it with --timeout)", timeout_.count());
    return std::nullopt;
  }

 private:
  std::chrono::steady_clock::time_point at_;
  std::chrono::milliseconds timeout_;
  const std::atomic<bool>* cancel_;
};

}  // namespace aip::translate::detail
