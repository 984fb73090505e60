# --speak: the English procedure spoken into a WAV file by espeak-ng, measured with sox. The
# duration must be plausible for the words spoken (espeak-ng runs at 160 words a minute; pauses
# at sentence ends make it slower), and without espeak-ng on PATH aipc must say so, exit 69 and
# write nothing.
#   cmake -DPROGRAM=aipc -DSOURCE=<tree> -DWORK=<dir> -DESPEAK=<espeak-ng or empty>
#         -DSOXI=<soxi or empty> -P speak.cmake
# Exits 77 (the test's SKIP_RETURN_CODE) when espeak-ng or sox is not installed.
cmake_minimum_required(VERSION 3.20)  # policies of a current CMake in script mode
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(args -I ${SOURCE} compile ${SOURCE}/examples/replace-pcb.aip --problem replace-board-7 --agent crew-novice
         --target english)

# Without espeak-ng: a clear error, exit 69, no file.
execute_process(COMMAND ${CMAKE_COMMAND} -E env PATH=${WORK}/nowhere ${PROGRAM} ${args} --speak ${WORK}/none.wav
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 69 OR NOT err MATCHES "espeak-ng is not installed" OR NOT out STREQUAL "")
  message(FATAL_ERROR "without espeak-ng: exit ${code}, standard error:\n${err}")
endif()
file(GLOB left ${WORK}/none.wav*)
if(left)
  message(FATAL_ERROR "without espeak-ng a file was left: ${left}")
endif()

# --speak with another target is a usage error.
execute_process(COMMAND ${PROGRAM} -I ${SOURCE} compile ${SOURCE}/examples/replace-pcb.aip --problem replace-board-7
                        --agent puma-560 --target val2 --speak ${WORK}/val2.wav
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT code EQUAL 64 OR NOT err MATCHES "needs --target english")
  message(FATAL_ERROR "--speak with --target val2: exit ${code}, standard error:\n${err}")
endif()

if(NOT ESPEAK OR NOT SOXI)
  message("espeak-ng or sox is not installed (scripts/install-deps.sh installs them): the spoken procedure is not measured")
  cmake_language(EXIT 77)
endif()
set(wav ${WORK}/procedure.wav)
execute_process(COMMAND ${PROGRAM} ${args} --speak ${wav} RESULT_VARIABLE code OUTPUT_VARIABLE procedure ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT EXISTS ${wav})
  message(FATAL_ERROR "aipc --speak failed (exit ${code}):\n${err}")
endif()
file(GLOB left ${WORK}/procedure.wav.tmp*)
if(left)
  message(FATAL_ERROR "a temporary file was left: ${left}")
endif()
execute_process(COMMAND ${SOXI} -t ${wav} OUTPUT_VARIABLE type OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE code)
if(NOT code EQUAL 0 OR NOT type STREQUAL "wav")
  message(FATAL_ERROR "soxi does not read ${wav} as WAV: '${type}'")
endif()
execute_process(COMMAND ${SOXI} -D ${wav} OUTPUT_VARIABLE seconds OUTPUT_STRIP_TRAILING_WHITESPACE)
# The words of the procedure (what espeak-ng reads), counted as runs of letters or digits.
string(REGEX MATCHALL "[A-Za-z0-9]+" words "${procedure}")
list(LENGTH words count)
math(EXPR fastest "${count} * 60 / 320")   # twice the rate asked for
math(EXPR slowest "${count} * 60 / 60")    # well under half of it, with every pause
string(REGEX REPLACE "\\..*" "" whole "${seconds}")
if(whole LESS fastest OR whole GREATER slowest)
  message(FATAL_ERROR "${count} words spoken in ${seconds} s: not between ${fastest} and ${slowest} s")
endif()
message("${count} words spoken in ${seconds} s")
