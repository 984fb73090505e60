# The commands of a documentation page run as the page shows them. Each ```console block holds
# commands (lines starting with "$ ") each followed by its output (standard output and error
# together); a line "…" in an output stands for any lines. The commands run in a fresh folder
# that links the tree's stdlib, agents, examples and docs, with aipc first on PATH; every .aip
# file of DOC's own folder (docs/tutorial/ for docs/tutorial.md) must appear in the page whole.
#   cmake -DPROGRAM=aipc -DDOC=docs/tutorial.md -DSOURCE=<tree> -DWORK=<dir> -P doc_commands.cmake
cmake_minimum_required(VERSION 3.20)  # policies of a current CMake in script mode
file(READ ${DOC} text)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
foreach(dir stdlib agents examples docs)
  file(CREATE_LINK ${SOURCE}/${dir} ${WORK}/${dir} SYMBOLIC)
endforeach()
get_filename_component(program_dir ${PROGRAM} DIRECTORY)

# The files the page walks through are shown whole.
get_filename_component(stem ${DOC} NAME_WE)
get_filename_component(doc_dir ${DOC} DIRECTORY)
file(GLOB shown ${doc_dir}/${stem}/*.aip)
foreach(f IN LISTS shown)
  file(READ ${f} content)
  string(FIND "${text}" "```aip\n${content}```" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${DOC} does not show ${f} as it is (an ```aip block with the whole file)")
  endif()
endforeach()

# Semicolons would split the list of blocks: they travel as a placeholder.
string(REPLACE ";" "<semicolon>" text "${text}")
string(REGEX MATCHALL "```console\n[^`]*```" blocks "${text}")
list(LENGTH blocks count)
if(count EQUAL 0)
  message(FATAL_ERROR "no console blocks in ${DOC}")
endif()
set(commands 0)
foreach(block IN LISTS blocks)
  string(REGEX REPLACE "^```console\n" "" body "${block}")
  string(REGEX REPLACE "\n```$" "" body "${body}")
  # Line by line (not as a CMake list: outputs hold semicolons), a final "$ " flushing the last
  # command.
  string(APPEND body "\n$ ")
  set(command "")
  set(expected "")
  while(NOT body STREQUAL "")
    string(FIND "${body}" "\n" eol)
    if(eol EQUAL -1)
      set(line "${body}")
      set(body "")
    else()
      string(SUBSTRING "${body}" 0 ${eol} line)
      math(EXPR next "${eol} + 1")
      string(SUBSTRING "${body}" ${next} -1 body)
    endif()
    string(REPLACE "<semicolon>" ";" line "${line}")
    string(SUBSTRING "${line}" 0 2 head)
    if(head STREQUAL "$ ")
      if(NOT command STREQUAL "")
        math(EXPR commands "${commands} + 1")
        message(STATUS "$ ${command}")
        execute_process(COMMAND ${CMAKE_COMMAND} -E env "PATH=${program_dir}:$ENV{PATH}" sh -c "${command} 2>&1"
                        WORKING_DIRECTORY ${WORK} OUTPUT_VARIABLE out TIMEOUT 300)
        # The expected output as a pattern: literal text, "…" lines matching any lines.
        string(REGEX REPLACE "([][.*+?^$()|\\])" "\\\\\\1" pattern "${expected}")
        string(REPLACE "…\n" "(.*\n)?" pattern "${pattern}")
        if(NOT out MATCHES "^${pattern}$")
          message(FATAL_ERROR "${DOC}: `${command}` printed\n${out}--- where the page shows\n${expected}---")
        endif()
      endif()
      string(SUBSTRING "${line}" 2 -1 command)
      set(expected "")
    else()
      string(APPEND expected "${line}\n")
    endif()
  endwhile()
endforeach()
message("${DOC}: ${commands} commands print what the page shows")
