# aip: agent-independent task planning — the build.
cmake_minimum_required(VERSION 3.25)
project(aip VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Agent-independent task planning engine and compiler")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(AIP_WERROR "Treat warnings as errors" OFF)
set(AIP_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address;undefined")
option(AIP_BUILD_TESTS "Build the test suite" ON)
option(AIP_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(AIP_BUILD_TOOLS "Build aipc and aip-repl" ON)
set(AIP_BUILD_PYTHON AUTO CACHE STRING "Build the Python module aip: ON, OFF, or AUTO (when pybind11 is found)")

include(GNUInstallDirs)
include(cmake/warnings.cmake)
include(cmake/sanitizers.cmake)

find_package(fmt 9 REQUIRED)
find_package(Boost 1.74 REQUIRED)          # header-only parts: Spirit X3, Graph's adjacency structures

add_subdirectory(engine)
if(AIP_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(NOT AIP_BUILD_PYTHON STREQUAL "OFF")
  # Debian's interpreter, which Debian's pybind11 and pytest are for (another python3 may come
  # first on PATH).
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  if(AIP_BUILD_PYTHON STREQUAL "AUTO")
    find_package(pybind11 CONFIG QUIET)
  else()
    find_package(pybind11 CONFIG REQUIRED)
  endif()
  if(pybind11_FOUND)
    add_subdirectory(python)
  endif()
endif()
if(AIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AIP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# --- installation: headers, library, CMake package, the .aip libraries -------------------------------------------
include(CMakePackageConfigHelpers)
install(DIRECTORY stdlib agents DESTINATION ${CMAKE_INSTALL_DATADIR}/aip FILES_MATCHING PATTERN "*.aip")
install(TARGETS aip aip_warnings EXPORT aipTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT aipTargets NAMESPACE aip:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aip)
set(AIP_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/aip)
configure_package_config_file(cmake/aipConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/aipConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aip
  PATH_VARS AIP_INSTALL_DATA_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/aipConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/aipConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/aipConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aip)
