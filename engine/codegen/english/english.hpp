// What the english backend shares: values as a crewmember reads them, and the procedure as a
// speech synthesiser should read it.
#pragma once

#include <string>

#include "aip/model/model.hpp"

namespace aip::codegen {

/// A value as a crewmember reads it: angles in degrees, lengths under a metre in millimetres,
/// `yes`/`no`, names as written.
[[nodiscard]] std::string spoken_value(const model::Value& v);

/// The procedure `text` (the english target's output) as words to speak: names read as words
/// (`board-7` → `board 7`), units spelt out (`12 mm` → `12 millimetres`), each step announced
/// (`Step 3.`), checks read as `Check:`, traces and layout dropped, each line a sentence.
[[nodiscard]] std::string speakable(const std::string& text);

}  // namespace aip::codegen
