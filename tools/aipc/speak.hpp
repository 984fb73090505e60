// Speaking a procedure with espeak-ng, for `aipc compile --target english --speak FILE.wav`.
#pragma once

#include <optional>
#include <string>

namespace aip::cli {

struct SpeakError {
  bool missing = false;  ///< espeak-ng is not installed (not found on PATH)
  std::string message;   ///< otherwise: what went wrong
};

/// Speaks `words` into the WAV file `path` with espeak-ng (US English voice), written whole or
/// not at all: espeak-ng writes a temporary file beside `path`, renamed once it has succeeded.
[[nodiscard]] std::optional<SpeakError> speak_to_wav(const std::string& words, const std::string& path);

}  // namespace aip::cli
