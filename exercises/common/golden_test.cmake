# An exercise's golden test, in script mode:
#   cmake -DRENDER=<exercise_N_render> -DBROUGHAM=<brougham> -DSCENE=<scene.toml>
#         -DGOLDEN=<golden.png> -DOUT=<new.png> [-DCOMPARE="--fail;0"] -P golden_test.cmake
# Renders the scene with the student's function and compares the picture with the golden
# through `brougham compare` (exit 0 passes; anything else fails with compare's report).
foreach(var RENDER BROUGHAM SCENE GOLDEN OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "golden_test.cmake: ${var} is not set")
  endif()
endforeach()
execute_process(COMMAND ${RENDER} ${SCENE} ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${RENDER} could not draw ${SCENE} (exit ${rc})")
endif()
execute_process(COMMAND ${BROUGHAM} compare ${OUT} ${GOLDEN} ${COMPARE} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${OUT} is not ${GOLDEN}: brougham compare exited ${rc} (look at both "
                      "pictures; `brougham compare ${OUT} ${GOLDEN} --diff diff.png` shows where)")
endif()
