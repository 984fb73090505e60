# libFuzzer targets for the .aip front end (clang only; AIP_BUILD_FUZZERS=ON, default OFF).
# scripts/fuzz.sh configures a separate build folder, builds and runs them; see docs/fuzzing.md.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "AIP_BUILD_FUZZERS: libFuzzer needs clang, the compiler is ${CMAKE_CXX_COMPILER_ID}; "
                  "no fuzzers are built (configure with CXX=clang++, or run scripts/fuzz.sh)")
  return()
endif()

set(AIP_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
# The code under test gets coverage feedback and the sanitizers, and so does everything linking it.
target_compile_options(aip PRIVATE -fsanitize=fuzzer-no-link PUBLIC ${AIP_FUZZ_SANITIZERS})
target_link_options(aip PUBLIC ${AIP_FUZZ_SANITIZERS})

add_executable(aip_parse_fuzz parse_fuzz.cpp)
target_include_directories(aip_parse_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(aip_parse_fuzz PRIVATE aip::aip aip::warnings)
target_compile_options(aip_parse_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(aip_parse_fuzz PRIVATE -fsanitize=fuzzer)

add_executable(aip_network_fuzz network_fuzz.cpp)
target_link_libraries(aip_network_fuzz PRIVATE aip::aip aip::warnings)
target_compile_options(aip_network_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(aip_network_fuzz PRIVATE -fsanitize=fuzzer)
