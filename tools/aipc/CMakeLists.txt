# aipc: the compiler driver, a thin shell over libaip.
add_executable(aipc main.cpp driver.cpp language_commands.cpp plan_commands.cpp temporal_commands.cpp translate_commands.cpp compile_commands.cpp pddl_commands.cpp speak.cpp)
target_link_libraries(aipc PRIVATE aip::aip aip::warnings CLI11::CLI11)
install(TARGETS aipc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_definitions(aipc PRIVATE AIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
