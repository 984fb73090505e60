# aipc: the compiler driver, a thin shell over libaip.
add_executable(aipc main.cpp driver.cpp language_commands.cpp plan_commands.cpp temporal_commands.cpp translate_commands.cpp compile_commands.cpp pddl_commands.cpp speak.cpp)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(aipc PRIVATE aip::aip aip::warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS aipc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_definitions(aipc PRIVATE AIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
