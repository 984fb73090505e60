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

# The installed package works for a project outside the tree.
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer -DROOT=${PROJECT_SOURCE_DIR} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install)

# libFuzzer targets, clang only (scripts/fuzz.sh; docs/fuzzing.md).
option(AIP_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
if(AIP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
