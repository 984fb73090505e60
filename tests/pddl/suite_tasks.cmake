# Solves a handful of the shared IPC suite's small tasks with `aipc pddl solve` and checks each
# plan with `aipc pddl validate`.
#   cmake -DPROGRAM=aipc -DSUITE=dir -DWORK=dir -P suite_tasks.cmake
# Prints "skipped: …" and passes when the suite is not beside the repository (the test's
# SKIP_REGULAR_EXPRESSION makes ctest report it as skipped).
if(NOT IS_DIRECTORY ${SUITE})
  message(STATUS "skipped: no benchmark suite at ${SUITE}")
  return()
endif()
file(MAKE_DIRECTORY ${WORK})
foreach(task IN ITEMS gripper/p03 blocks/p05 logistics/p07 depots/p02 driverlog/p03 zenotravel/p03 satellite/p01
                      miconic/p11 rovers/p01 pipesworld/p01)
  get_filename_component(domain ${task} DIRECTORY)
  string(REPLACE "/" "-" name ${task})
  set(plan ${WORK}/${name}.plan)
  file(REMOVE ${plan})
  execute_process(COMMAND ${PROGRAM} --timeout 60 pddl solve ${SUITE}/${domain}/domain.pddl ${SUITE}/${task}.pddl -o ${plan}
                  RESULT_VARIABLE code ERROR_VARIABLE err TIMEOUT 90)
  if(NOT code STREQUAL "0")
    message(FATAL_ERROR "${task}: solve exited ${code}\n${err}")
  endif()
  execute_process(COMMAND ${PROGRAM} pddl validate ${SUITE}/${domain}/domain.pddl ${SUITE}/${task}.pddl ${plan}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code STREQUAL "0")
    message(FATAL_ERROR "${task}: the plan is not valid\n${err}")
  endif()
  message(STATUS "${task}: ${out}")
endforeach()
