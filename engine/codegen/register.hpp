// The registration functions of the built-in backends, one per line of backends.def.
#pragma once

#include "aip/codegen/codegen.hpp"

namespace aip::codegen {

#define AIP_BACKEND(name) void register_##name(Registry& r);
#include "aip/codegen/backends.def"
#undef AIP_BACKEND

}  // namespace aip::codegen
