# The simulator page in headless Chromium: it loads without a script error, stepping through
# every stage ends in the final world state of its command stream, the goal is unmet before the
# first stage and met after the last, and a screenshot is taken.
#   cmake -DPROGRAM=aipc -DCHROMIUM=chromium -DSOURCE=<tree> -DWORK=<dir> -DFILE=<.aip>
#         -DPROBLEM=<problem> -DAGENT=<agent> -P sim_browser.cmake
# Exits 77 (the test's SKIP_RETURN_CODE) when Chromium is not installed.
cmake_minimum_required(VERSION 3.20)  # policies of a current CMake in script mode
if(NOT CHROMIUM)
  message("chromium is not installed (scripts/install-deps.sh installs it): skipped")
  cmake_language(EXIT 77)
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(page ${WORK}/page.html)
execute_process(COMMAND ${PROGRAM} -I ${SOURCE} compile ${SOURCE}/${FILE} --problem ${PROBLEM} --agent ${AGENT}
                        --target sim -o ${page}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "aipc compile --target sim failed (exit ${code}):\n${out}${err}")
endif()
if(NOT EXISTS ${WORK}/page.commands.json)
  message(FATAL_ERROR "no command stream beside the page: ${WORK}/page.commands.json")
endif()
file(READ ${WORK}/page.commands.json stream)

# Chromium as the issue of the page's tests asks: headless, sandbox and services off, a fresh
# profile each run.
set(run 0)
function(chromium result)
  math(EXPR n "${run} + 1")
  set(run ${n} PARENT_SCOPE)
  execute_process(COMMAND ${CHROMIUM} --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking
                          --disable-component-update --disable-sync --user-data-dir=${WORK}/profile-${n}
                          --virtual-time-budget=10000 ${ARGN}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "chromium failed (exit ${code}): ${ARGN}\n${err}")
  endif()
  set(${result} "${out}" PARENT_SCOPE)
endfunction()

# What the DOM writes for a value inside an attribute.
function(attribute_text value result)
  string(REPLACE "&" "&amp;" value "${value}")
  string(REPLACE "\"" "&quot;" value "${value}")
  string(REPLACE "<" "&lt;" value "${value}")
  string(REPLACE ">" "&gt;" value "${value}")
  set(${result} "${value}" PARENT_SCOPE)
endfunction()

function(expect_page dom what)
  if(dom MATCHES "data-errors=")
    string(REGEX MATCH "<pre id=\"errors\"[^>]*>[^<]*" shown "${dom}")
    message(FATAL_ERROR "${what}: the page reported script errors: ${shown}")
  endif()
  if(NOT dom MATCHES "<body[^>]*data-status=\"(ready|done)\"")
    message(FATAL_ERROR "${what}: the page's script did not finish (body data-status is not ready or done)")
  endif()
endfunction()

string(JSON stages LENGTH "${stream}" stages)
string(JSON goals LENGTH "${stream}" goal)

# Before the first stage: no stage done, some goal unmet (the plan has work to do).
chromium(dom --dump-dom "file://${page}?stage=0")
expect_page("${dom}" "the initial page")
if(NOT dom MATCHES "<body[^>]*data-stage=\"0\"")
  message(FATAL_ERROR "the initial page does not show stage 0")
endif()
if(goals GREATER 0 AND NOT dom MATCHES "data-met=\"false\"")
  message(FATAL_ERROR "every goal is shown met before the first stage")
endif()

# Stepped to the end: every stage done, the state of the stream's "final", every goal met.
chromium(dom --dump-dom "file://${page}?run=end")
expect_page("${dom}" "the page stepped to the end")
if(NOT dom MATCHES "<body[^>]*data-status=\"done\"" OR NOT dom MATCHES "<body[^>]*data-stage=\"${stages}\"")
  message(FATAL_ERROR "stepping to the end did not perform the ${stages} stages")
endif()
string(JSON count LENGTH "${stream}" final)
if(count EQUAL 0)
  message(FATAL_ERROR "the command stream's final state is empty: the plan writes nothing")
endif()
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON object GET "${stream}" final ${i} object)
  string(JSON attr GET "${stream}" final ${i} attr)
  string(JSON arm GET "${stream}" final ${i} arm)
  string(JSON type TYPE "${stream}" final ${i} value)
  if(type STREQUAL "NULL")
    set(value unknown)
  else()
    string(JSON value GET "${stream}" final ${i} value)
  endif()
  set(key "${object}.${attr}")
  if(NOT arm STREQUAL "")
    set(key "${key}#${arm}")
  endif()
  attribute_text("${key}" key_text)
  attribute_text("${value}" value_text)
  string(FIND "${dom}" "data-fluent=\"${key_text}\" data-value=\"${value_text}\"" at)
  if(at EQUAL -1)
    string(REGEX MATCH "data-fluent=\"${key_text}\" data-value=\"[^\"]*\"" shown "${dom}")
    message(FATAL_ERROR "after the last stage the page shows ${shown}, the stream's final state says ${key} = ${value}")
  endif()
endforeach()
if(dom MATCHES "data-met=\"false\"")
  string(REGEX MATCH "data-goal=\"[^\"]*\" data-met=\"false\"" shown "${dom}")
  message(FATAL_ERROR "a goal is unmet after the last stage: ${shown}")
endif()

# A screenshot of the end.
chromium(ignored --screenshot=${WORK}/page.png --window-size=1280,1000 "file://${page}?run=end")
if(NOT EXISTS ${WORK}/page.png)
  message(FATAL_ERROR "no screenshot was written")
endif()
file(SIZE ${WORK}/page.png size)
file(READ ${WORK}/page.png signature LIMIT 8 HEX)
if(NOT signature STREQUAL "89504e470d0a1a0a" OR size LESS 20000)
  message(FATAL_ERROR "the screenshot is not a picture of the page (${size} bytes, signature ${signature})")
endif()
message("${FILE} ${PROBLEM} for ${AGENT}: ${stages} stages, ${count} fluents checked, screenshot ${WORK}/page.png")
