# The warning set every aip target compiles with (after Fast Downward's), as an interface target.
# -Wnull-dereference is left out: GCC 12 reports it falsely inside libstdc++ at -O2. GCC 12's
# -Wrestrict reports `"literal" + std::string` falsely inside libstdc++ at -O3 (GCC bug 105329),
# so with -Werror it stays a warning there.
add_library(aip_warnings INTERFACE)
add_library(aip::warnings ALIAS aip_warnings)
target_compile_options(aip_warnings INTERFACE
  $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic -Wnon-virtual-dtor -Wmissing-declarations
    -Wshadow -Wcast-align -Woverloaded-virtual -Wformat=2 -Wimplicit-fallthrough
    $<$<BOOL:${AIP_WERROR}>:-Werror>
    $<$<AND:$<BOOL:${AIP_WERROR}>,$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-error=restrict>>)
