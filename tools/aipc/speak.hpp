// Speaking a procedure with espeak-ng, for `aipc compile --target english --speak FILE.wav`.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace aip::cli {

struct SpeakError {
  bool missing = false;  ///< espeak-ng is not installed (not found on PATH)
  std::string message;   ///< otherwise: what went wrong
};

/// Speaks `words` into the WAV file `path` with espeak-ng (US English voice), written whole or
/// not at all: espeak-ng writes a temporary file beside `path` (an unpredictable name, removed by
/// support::remove_temporary_files), renamed once it has succeeded. `path` is checked as any
/// output is (support::output_target).
[[nodiscard]] std::optional<SpeakError> speak_to_wav(const std::string& words, const std::string& path,
                                                     const std::vector<std::string>& inputs = {});

/// Sends SIGTERM to the espeak-ng child, if one runs. Async-signal-safe: for aipc's handler of
/// SIGINT and SIGTERM, so that the child does not outlive it.
void stop_speaking() noexcept;

}  // namespace aip::cli
