# The test suite: GoogleTest unit and property tests (every tests/<stage>/*_test.cpp joins one
# executable), and end-to-end runs of the tools (tests/cli).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB AIP_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cpp)
add_executable(aip_unit_tests ${AIP_UNIT_TEST_SOURCES})
target_include_directories(aip_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aip_unit_tests PRIVATE aip::aip aip::warnings GTest::gtest GTest::gmock GTest::gtest_main)
target_compile_definitions(aip_unit_tests PRIVATE AIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(aip_unit_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS unit)

if(AIP_BUILD_TOOLS)
  add_subdirectory(cli)
endif()

# A sanitized library in a Python module needs the sanitizer's runtime loaded before the
# interpreter (which is not built with it).
set(AIP_PRELOAD "")
if(AIP_SANITIZE MATCHES "address")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(runtime libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so)
  else()
    set(runtime libasan.so)
  endif()
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime} OUTPUT_VARIABLE AIP_PRELOAD
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
# Leaks are the interpreter's own at exit, not the module's.
set(AIP_PYTHON_ENV "LD_PRELOAD=${AIP_PRELOAD}" "ASAN_OPTIONS=detect_leaks=0")

# The Python module, with pytest (tests/python).
if(TARGET _aip AND AIP_BUILD_TOOLS)
  add_test(NAME python.module COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.module PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${AIP_PYTHON_DIR};AIPC=$<TARGET_FILE:aipc>;${AIP_PYTHON_ENV}")
endif()

# The installed package works for a project outside the tree (it runs the installed aipc, so
# only where the tools are built: a fuzzing build is configured without them).
if(AIP_BUILD_TOOLS)
  add_test(NAME install.consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install
                   -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer -DROOT=${PROJECT_SOURCE_DIR} -DAIPC=$<TARGET_FILE:aipc>
                   -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                   -DCXX=${CMAKE_CXX_COMPILER} -DPYTHON=$<$<TARGET_EXISTS:_aip>:${Python_EXECUTABLE}> -DPRELOAD=${AIP_PRELOAD}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer.cmake)
  set_tests_properties(install.consumer PROPERTIES LABELS install)
endif()

# libFuzzer targets, clang only (scripts/fuzz.sh; docs/fuzzing.md); the replay of their
# regression corpus in every build.
option(AIP_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
add_subdirectory(fuzz)
