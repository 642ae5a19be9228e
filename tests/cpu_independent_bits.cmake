# The output bits do not depend on the CPU (include/brougham/math/portable_math.hpp): a scene
# with Blinn-Phong highlights, mipmapped textures, point lights and an exposure renders to the
# same PNG bytes when glibc is told to hide FMA, AVX2 and AVX-512 from its own function
# selection — which makes libm's pow and powf take their SSE2 variants, whose last bits
# differ from the FMA ones on some inputs.
#
# glibc.cpu.hwcaps takes the feature names of glibc 2.33 and later (AVX2, FMA, AVX512F; the
# older AVX2_Usable spellings are ignored without a word). On a CPU without FMA both runs
# take the same variants and the test cannot tell; on this project's machines it can.
#
# This file has two modes: included from tests/CMakeLists.txt it registers the test; run as
# `cmake -DBROUGHAM=... -DPROBE=... -DSOURCE=... -DWORK=... -P cpu_independent_bits.cmake` it
# runs portable_math_probe (tests/portable_math_probe.cpp) twice and compares the hashes of
# brougham's functions, then writes the scene, renders it twice and compares the files.

if(CMAKE_SCRIPT_MODE_FILE)
  file(REMOVE_RECURSE "${WORK}")
  file(MAKE_DIRECTORY "${WORK}")
  set(meshes "${SOURCE}/scenes/meshes")
  file(WRITE "${WORK}/scene.toml"
       "[image]\nwidth = 320\nheight = 180\nexposure = 0.5\n"
       "[camera]\nposition = [0.0, 1.2, 3.0]\nlook_at = [0.0, 0.2, 0.0]\nfov_y = 42.0\n"
       "[[light]]\ntype = 'point'\nposition = [-1.4, 1.5, 1.8]\ncolor = [1.0, 0.6, 0.3]\n"
       "intensity = 3.0\n"
       "[[light]]\ntype = 'directional'\ndirection = [0.4, -1.0, -0.5]\nintensity = 0.8\n"
       "[[object]]\nmesh = '${meshes}/spot/cow.obj'\nfit = true\nnormals = 'smooth'\n"
       "orientation = { axis = [0.0, 1.0, 0.0], angle = -140.0 }\n"
       "material = { shading = 'blinn-phong', texture = '${meshes}/spot/cow_texture.png', "
       "specular = [0.7, 0.7, 0.7], shininess = 60.0 }\n"
       "[[object]]\nmesh = '${meshes}/checker_floor.obj'\nposition = [0.0, -0.5, 0.0]\n"
       "material = { shading = 'blinn-phong', texture = '${SOURCE}/scenes/textures/checker.png', "
       "specular = [0.5, 0.5, 0.5], shininess = 8.0 }\n")
  foreach(run plain masked)
    if(run STREQUAL "masked")
      set(ENV{GLIBC_TUNABLES} "glibc.cpu.hwcaps=-AVX2,-FMA,-AVX512F")
    endif()
    execute_process(COMMAND "${PROBE}" OUTPUT_VARIABLE probe_${run} RESULT_VARIABLE status
                    TIMEOUT 60)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "portable_math_probe (${run}) exited ${status}")
    endif()
    execute_process(COMMAND "${BROUGHAM}" render scene.toml -o ${run}.png
                    WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status ERROR_VARIABLE err
                    TIMEOUT 60)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "render (${run}) exited ${status}:\n${err}")
    endif()
  endforeach()
  string(REGEX MATCH "portable [0-9a-f]+" portable_plain "${probe_plain}")
  string(REGEX MATCH "portable [0-9a-f]+" portable_masked "${probe_masked}")
  if(NOT portable_plain STREQUAL portable_masked)
    message(FATAL_ERROR "portable_math_probe: ${portable_plain} plain, ${portable_masked} with "
                        "FMA/AVX2/AVX-512 hidden from glibc")
  endif()
  string(REGEX MATCH "libm [0-9a-f]+" libm_plain "${probe_plain}")
  string(REGEX MATCH "libm [0-9a-f]+" libm_masked "${probe_masked}")
  if(NOT libm_plain STREQUAL libm_masked)
    message(STATUS "libm's pow/log2/exp2 differ with the FMA variants hidden; brougham's do not")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/plain.png"
                          "${WORK}/masked.png" RESULT_VARIABLE different)
  if(different)
    message(FATAL_ERROR "the render with FMA/AVX2/AVX-512 hidden from glibc differs from the "
                        "plain one: ${WORK}/plain.png vs ${WORK}/masked.png")
  endif()
  return()
endif()

add_test(NAME cpu_independent_bits
         COMMAND ${CMAKE_COMMAND} -DBROUGHAM=$<TARGET_FILE:brougham>
                 -DPROBE=$<TARGET_FILE:portable_math_probe> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${PROJECT_BINARY_DIR}/cpu-independent-bits -P ${CMAKE_CURRENT_LIST_FILE})
set_tests_properties(cpu_independent_bits PROPERTIES LABELS unit TIMEOUT 120)
