# End-to-end tests of aipc and aip-repl: golden cases (see golden.cmake), and the REPL's sessions.
file(GLOB AIPC_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/aipc/*.args)
foreach(args_file IN LISTS AIPC_CASES)
  get_filename_component(name ${args_file} NAME_WE)
  get_filename_component(dir ${args_file} DIRECTORY)
  add_test(NAME aipc.${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aipc> -DCASE=${dir}/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake)
  set_tests_properties(aipc.${name} PROPERTIES LABELS "cli;golden")
endforeach()

# An output file is written whole or not at all.
add_test(NAME aipc.output_is_atomic
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aipc> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/atomic -P ${CMAKE_CURRENT_SOURCE_DIR}/atomic_output.cmake)
set_tests_properties(aipc.output_is_atomic PROPERTIES LABELS cli)

add_subdirectory(repl)

# The examples in the language reference compile.
add_test(NAME docs.language_examples
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aipc> -DDOC=${PROJECT_SOURCE_DIR}/docs/language.md
                 -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/doc_examples
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/doc_examples.cmake)
set_tests_properties(docs.language_examples PROPERTIES LABELS "cli;docs")

# Every Graphviz output of the golden cases renders.
find_program(DOT_EXECUTABLE dot REQUIRED)
add_test(NAME aipc.dot_outputs_render
         COMMAND ${CMAKE_COMMAND} -DDOT=${DOT_EXECUTABLE} -DCASES=${CMAKE_CURRENT_SOURCE_DIR}/aipc
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/render_dot.cmake)
set_tests_properties(aipc.dot_outputs_render PROPERTIES LABELS "cli;golden")
