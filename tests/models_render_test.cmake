# Every OBJ under BROUGHAM_MODELS_DIR (default ../shared/models) renders or fails with one clear
# message, within 10 s each (docs/robustness.md). This file has two modes:
#  - included by tests/CMakeLists.txt: registers one CTest test per OBJ (label `models`), or
#    one skipped test saying why when that folder is absent;
#  - run as `cmake -DBROUGHAM=... -DMODEL=... -DWORK=... -P models_render_test.cmake`: writes a
#    small scene (fit = true, 64x48) for MODEL, renders it and checks the outcome: exit 0 with
#    the image written, or exit 1 with exactly one `brougham: error: ` line on stderr naming
#    the file (warnings, one line each, are allowed) and no image left behind.
if(CMAKE_SCRIPT_MODE_FILE)
  file(REMOVE_RECURSE "${WORK}")
  file(MAKE_DIRECTORY "${WORK}")
  # A TOML literal string takes the path as is (spaces, backslashes); a path holding a single
  # quote needs a basic string instead.
  string(FIND "${MODEL}" "'" quote_at)
  if(quote_at EQUAL -1)
    set(mesh "'${MODEL}'")
  else()
    string(REPLACE "\\" "\\\\" escaped "${MODEL}")
    string(REPLACE "\"" "\\\"" escaped "${escaped}")
    set(mesh "\"${escaped}\"")
  endif()
  file(WRITE "${WORK}/model.toml" "[image]\nwidth = 64\nheight = 48\n"
       "[camera]\nposition = [0.0, 0.5, 3.0]\nlook_at = [0.0, 0.0, 0.0]\n"
       "[[light]]\ntype = \"directional\"\ndirection = [-0.5, -1.0, -0.3]\n"
       "[[object]]\nmesh = ${mesh}\nfit = true\ncull = \"none\"\n")
  execute_process(COMMAND "${BROUGHAM}" render model.toml -o out.png
                  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 10)
  # Count the error lines and check that every line is an error or a warning. (Not a
  # per-line loop: MATCHALL refuses a pattern that can match empty, and a CMake list would
  # split a message at its semicolons.)
  set(text "\n${err}")
  string(REGEX MATCHALL "\nbrougham: error: " error_lines "${text}")
  list(LENGTH error_lines errors)
  string(REGEX REPLACE "\nbrougham: (error|warning): [^\n]*" "" other "${text}")
  # ... and, after a success, the one summary line every command ends with.
  string(REGEX REPLACE "\nrender: 1 frame written to [^\n]*" "" other "${other}")
  string(STRIP "${other}" other)
  if(NOT other STREQUAL "")
    message(FATAL_ERROR "${MODEL}: stderr has lines that are neither errors nor warnings:\n${err}")
  endif()
  if(status EQUAL 0)
    if(NOT EXISTS "${WORK}/out.png" OR errors GREATER 0)
      message(FATAL_ERROR "${MODEL}: exit 0 but no image or an error message:\n${err}")
    endif()
    message(STATUS "${MODEL}: rendered")
  elseif(status EQUAL 1)
    if(NOT errors EQUAL 1)
      message(FATAL_ERROR "${MODEL}: exit 1 needs exactly one error line, got ${errors}:\n${err}")
    endif()
    if(EXISTS "${WORK}/out.png")
      message(FATAL_ERROR "${MODEL}: failed but left out.png behind")
    endif()
    message(STATUS "${MODEL}: refused: ${err}")
  else()
    message(FATAL_ERROR "${MODEL}: exit status '${status}' (crash or timeout):\n${err}")
  endif()
  file(REMOVE_RECURSE "${WORK}")
  return()
endif()

set(shared_models "${BROUGHAM_MODELS_DIR}")
if(NOT IS_DIRECTORY "${shared_models}")
  add_test(NAME models_render_skipped
           COMMAND ${CMAKE_COMMAND} -E echo
                   "SKIP: BROUGHAM_MODELS_DIR (${shared_models}) is absent, no models to render")
  set_tests_properties(models_render_skipped PROPERTIES LABELS models
                       SKIP_REGULAR_EXPRESSION "SKIP:")
  return()
endif()
file(GLOB_RECURSE shared_objs CONFIGURE_DEPENDS "${shared_models}/*.obj")
list(SORT shared_objs)
foreach(model IN LISTS shared_objs)
  file(RELATIVE_PATH name "${shared_models}" "${model}")
  string(MAKE_C_IDENTIFIER "${name}" id)
  add_test(NAME models_render.${id}
           COMMAND ${CMAKE_COMMAND} -DBROUGHAM=$<TARGET_FILE:brougham> "-DMODEL=${model}"
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/models_render/${id}
                   -P ${CMAKE_CURRENT_LIST_FILE})
  # 10 s for the render (execute_process TIMEOUT) plus CMake's start-up.
  set_tests_properties(models_render.${id} PROPERTIES LABELS models TIMEOUT 15)
endforeach()
