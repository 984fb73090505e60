# libaip: the engine. Public headers are included as <aip/STAGE/...>; in the build tree an include
# folder of links maps aip/STAGE onto engine/STAGE, and installation copies them to the same names.
set(AIP_STAGES diag support temporal model planner translate codegen pipeline pddl statespace pocl)
set(AIP_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${AIP_INCLUDE_ROOT}/aip)
foreach(stage IN LISTS AIP_STAGES)
  if(NOT EXISTS ${AIP_INCLUDE_ROOT}/aip/${stage})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${stage} ${AIP_INCLUDE_ROOT}/aip/${stage} SYMBOLIC)
  endif()
endforeach()
# The grammar sits at the top of the tree (the design's layout) and is included as <aip/grammar/...>.
if(NOT EXISTS ${AIP_INCLUDE_ROOT}/aip/grammar)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/grammar ${AIP_INCLUDE_ROOT}/aip/grammar SYMBOLIC)
endif()
configure_file(version.hpp.in ${AIP_INCLUDE_ROOT}/aip/version.hpp @ONLY)
# The entry header for embedders, <aip/aip.hpp>.
if(NOT EXISTS ${AIP_INCLUDE_ROOT}/aip/aip.hpp)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/aip.hpp ${AIP_INCLUDE_ROOT}/aip/aip.hpp SYMBOLIC)
endif()

# The code generators: every codegen/NAME/*.cpp (a backend is its folder and its line in
# codegen/backends.def). The simulator's page is compiled in as a string, with three.js (Debian's
# libjs-three, MIT) and its orbit controls inlined into it, so that the page it writes needs no
# other file and no network.
file(GLOB AIP_BACKEND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/codegen/*/*.cpp)
find_file(AIP_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
find_file(AIP_THREE_ORBIT_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH)
if(NOT AIP_THREE_JS OR NOT AIP_THREE_ORBIT_JS)
  message(FATAL_ERROR "three.js is missing (the simulator page inlines it): install Debian's libjs-three "
                      "(scripts/install-deps.sh --build), or set AIP_THREE_JS and AIP_THREE_ORBIT_JS to three.min.js "
                      "and examples/js/controls/OrbitControls.js of three.js r111")
endif()
set(AIP_SIM_PAGE ${CMAKE_CURRENT_BINARY_DIR}/generated/sim_page.inc)
add_custom_command(OUTPUT ${AIP_SIM_PAGE}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/codegen/sim/page.html -DOUTPUT=${AIP_SIM_PAGE}
          -DINLINE_MARKER=@@THREE_JS@@ "-DINLINE_FILES=${AIP_THREE_JS}|${AIP_THREE_ORBIT_JS}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/codegen/sim/page.html ${PROJECT_SOURCE_DIR}/cmake/embed.cmake ${AIP_THREE_JS}
          ${AIP_THREE_ORBIT_JS}
  COMMENT "Embedding the simulator page, three.js inlined" VERBATIM)
list(APPEND AIP_BACKEND_SOURCES ${AIP_SIM_PAGE})

add_library(aip
  diag/source.cpp
  diag/diagnostic.cpp
  diag/render.cpp
  diag/visible.cpp
  support/file.cpp
  support/option_values.cpp
  support/output.cpp
  support/suggest.cpp
  model/units.cpp
  model/model.cpp
  model/roles.cpp
  model/modules.cpp
  model/declare.cpp
  model/inheritance.cpp
  model/values.cpp
  model/quantified.cpp
  model/tasks.cpp
  model/sema.cpp
  model/dump.cpp
  planner/term.cpp
  planner/expansion.cpp
  planner/quantified.cpp
  planner/world.cpp
  planner/check.cpp
  planner/observer.cpp
  planner/planner.cpp
  planner/detail/bindings.cpp
  planner/detail/partial_plan.cpp
  planner/detail/library.cpp
  planner/detail/flaws.cpp
  planner/detail/open_conditions.cpp
  planner/detail/threats.cpp
  planner/detail/backjump.cpp
  planner/detail/search.cpp
  planner/detail/search_text.cpp
  translate/physical.cpp
  translate/binding.cpp
  translate/step_constraints.cpp
  translate/step_model.cpp
  translate/pose.cpp
  translate/simulation.cpp
  translate/agent_network.cpp
  translate/ordering.cpp
  translate/endpoint.cpp
  translate/closure.cpp
  translate/translate.cpp
  codegen/registry.cpp
  codegen/trace.cpp
  pipeline/compilation.cpp
  pipeline/report.cpp
  ${AIP_BACKEND_SOURCES}
  ../grammar/rules.cpp
  ../grammar/parse.cpp
  ../grammar/dump.cpp
  temporal/relation.cpp
  temporal/composition.cpp
  temporal/subclass.cpp
  temporal/network.cpp
  temporal/path_consistency.cpp
  temporal/hierarchy.cpp
  temporal/search.cpp
  temporal/nogoods.cpp
  temporal/sparse.cpp
  temporal/minimal.cpp
  temporal/explain.cpp
  temporal/assertions.cpp
  temporal/dot.cpp
  temporal/io/lexer.cpp
  temporal/io/read.cpp
  temporal/io/write.cpp
  pddl/sexpr.cpp
  pddl/detail/reader.cpp
  pddl/parse_domain.cpp
  pddl/parse_problem.cpp
  pddl/task.cpp
  pddl/plan_file.cpp
  pddl/validate.cpp
  pddl/export.cpp
  pddl/map_back.cpp
  pddl/lift.cpp
  statespace/ground.cpp
  statespace/state.cpp
  statespace/relaxed.cpp
  statespace/search.cpp
  pocl/order.cpp
  pocl/costs.cpp
  pocl/plan.cpp
  pocl/search.cpp
)
add_library(aip::aip ALIAS aip)
target_include_directories(aip PUBLIC
  $<BUILD_INTERFACE:${AIP_INCLUDE_ROOT}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(aip PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Where the .aip libraries are looked for when no program beside them says (support::data_root).
set_property(SOURCE support/file.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  AIP_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/aip" AIP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}")
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(aip PUBLIC fmt::fmt Boost::boost PRIVATE aip::warnings $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_compile_features(aip PUBLIC cxx_std_20)
target_compile_options(aip PUBLIC ${AIP_SANITIZER_FLAGS})
target_link_options(aip PUBLIC ${AIP_SANITIZER_FLAGS})
set_target_properties(aip PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME aip)

# Only the API is installed: the headers a program that embeds aip includes, and what they
# include. The analyser's, the grammar's and the registry's internals, and every detail/ folder,
# stay in the tree.
set(AIP_INTERNAL_HEADERS model/analyzer.hpp model/modules.hpp planner/relations.hpp temporal/io/lexer.hpp
    codegen/register.hpp codegen/backends.def pipeline/report.hpp)
set(AIP_INTERNAL_GRAMMAR_HEADERS rules.hpp rules_def.hpp tokens.hpp ast_adapted.hpp)
set(excluded PATTERN detail EXCLUDE)
foreach(header IN LISTS AIP_INTERNAL_HEADERS)
  string(REPLACE "." "\\." header "${header}")
  list(APPEND excluded REGEX "/engine/${header}$" EXCLUDE)
endforeach()
foreach(stage IN LISTS AIP_STAGES)
  install(DIRECTORY ${stage}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aip/${stage}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "*.def" ${excluded})
endforeach()
set(excluded "")
foreach(header IN LISTS AIP_INTERNAL_GRAMMAR_HEADERS)
  list(APPEND excluded PATTERN ${header} EXCLUDE)
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/grammar/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aip/grammar
        FILES_MATCHING PATTERN "*.hpp" ${excluded})
install(FILES ${AIP_INCLUDE_ROOT}/aip/version.hpp aip.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aip)
