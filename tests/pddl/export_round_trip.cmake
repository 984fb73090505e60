# The export's round trip through aipc, for every shipped problem with a goal: `aipc pddl
# export` writes the PDDL task, `aipc pddl solve` finds a plan, `aipc pddl validate` accepts it
# and `aipc pddl check` maps it back to .aip steps that the .aip plan checker accepts.
#   cmake -DPROGRAM=aipc -DSOURCE=repo -DWORK=dir -P export_round_trip.cmake
foreach(case IN ITEMS "replace-pcb replace-board-7" "replace-pcb replace-board-7-rack-off"
                      "replace-pcb replace-boards-2-and-7" "replace-pump replace-pump-27"
                      "change-filter change-bfe-3" "swap-oru swap-mbsu-1")
  separate_arguments(case)
  list(GET case 0 example)
  list(GET case 1 problem)
  set(dir ${WORK}/${problem})
  set(aip ${SOURCE}/examples/${example}.aip)
  execute_process(COMMAND ${PROGRAM} -I ${SOURCE} -o ${dir} pddl export ${aip} --problem ${problem}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code STREQUAL "0")
    message(FATAL_ERROR "${problem}: export exited ${code}\n${err}")
  endif()
  execute_process(COMMAND ${PROGRAM} --timeout 120 -o ${dir}/plan.txt pddl solve ${dir}/domain.pddl ${dir}/problem.pddl
                  RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code STREQUAL "0")
    message(FATAL_ERROR "${problem}: solve exited ${code}\n${err}")
  endif()
  execute_process(COMMAND ${PROGRAM} pddl validate ${dir}/domain.pddl ${dir}/problem.pddl ${dir}/plan.txt
                  RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code STREQUAL "0")
    message(FATAL_ERROR "${problem}: the plan is not valid\n${err}")
  endif()
  execute_process(COMMAND ${PROGRAM} -I ${SOURCE} pddl check ${aip} --problem ${problem} --plan ${dir}/plan.txt
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code STREQUAL "0")
    message(FATAL_ERROR "${problem}: the .aip checker rejects the plan (exit ${code})\n${err}")
  endif()
  message(STATUS "${problem}: ${out}")
endforeach()
