# The course's exercises (exercises/README.md): four graded steps, each a skeleton to fill in,
# its checks (ctest -L exercise-<n>) and a golden picture the student's function must draw.
# Built either way:
#   - inside brougham's build:   cmake -S . -B build -DBROUGHAM_BUILD_EXERCISES=ON
#   - on their own, against an installed brougham:
#                                cmake -S exercises -B build-exercises -DCMAKE_PREFIX_PATH=<prefix>
# With -DBROUGHAM_EXERCISE_SOLUTIONS=ON brougham's own functions (exercises/solutions/) stand
# in for the skeletons, every exercise passes, and the grading checks (label `grading`, see
# exercises/grading/) show that the checks fail the classic wrong answers.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(brougham_exercises LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  find_package(brougham 0.2 REQUIRED)
  # The installed package lives in <prefix>/<libdir>/cmake/brougham; the executable in <prefix>/bin.
  find_program(BROUGHAM_EXECUTABLE brougham HINTS "${brougham_DIR}/../../../bin" NO_DEFAULT_PATH
               REQUIRED)
  set(exercise_brougham ${BROUGHAM_EXECUTABLE})
  set(exercise_library brougham::brougham_core)
  enable_testing()
else()
  set(exercise_brougham $<TARGET_FILE:brougham>)
  set(exercise_library brougham_core)
endif()

option(BROUGHAM_EXERCISE_SOLUTIONS
       "Build brougham's own functions in place of the exercises' skeletons (exercises/solutions/)"
       OFF)
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(exercise_common STATIC common/render_exercise.cpp)
target_include_directories(exercise_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(exercise_common PUBLIC ${exercise_library})

# brougham_exercise(<n> <folder> STUDENT <file>... [COMPARE <brougham compare option>...])
#   exercise_<n>_student  the student's file(s) from <folder>/, or from solutions/<folder>/
#   exercise_<n>_checks   <folder>/checks.cpp, one CTest test per check: exercise-<n>.<Check>
#   exercise_<n>_render   <folder>/render.cpp; the test exercise-<n>.golden draws
#                         <folder>/scene.toml with it and compares with <folder>/golden.png
# All of an exercise's tests carry the label exercise-<n>. The checks and the renderer are
# compiled once (exercise_<n>_checks_objects, exercise_<n>_render_objects) and linked with
# whichever answer: the student's, and in the grading build the known answers of grading/.
function(brougham_exercise number folder)
  cmake_parse_arguments(arg "" "" "STUDENT;COMPARE" ${ARGN})
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
  if(BROUGHAM_EXERCISE_SOLUTIONS)
    set(from ${CMAKE_CURRENT_SOURCE_DIR}/solutions/${folder})
  else()
    set(from ${dir})
  endif()
  list(TRANSFORM arg_STUDENT PREPEND ${from}/)
  add_library(exercise_${number}_interface INTERFACE)
  target_include_directories(exercise_${number}_interface INTERFACE ${dir})
  target_link_libraries(exercise_${number}_interface INTERFACE exercise_common)
  add_library(exercise_${number}_student STATIC ${arg_STUDENT})
  target_link_libraries(exercise_${number}_student PUBLIC exercise_${number}_interface)

  add_library(exercise_${number}_checks_objects OBJECT ${dir}/checks.cpp)
  target_link_libraries(exercise_${number}_checks_objects PUBLIC exercise_${number}_interface
                                                                 GTest::gtest)
  target_compile_definitions(exercise_${number}_checks_objects PRIVATE
                             EXERCISE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_executable(exercise_${number}_checks $<TARGET_OBJECTS:exercise_${number}_checks_objects>)
  target_link_libraries(exercise_${number}_checks PRIVATE exercise_${number}_student
                                                          GTest::gtest_main)
  gtest_discover_tests(exercise_${number}_checks TEST_PREFIX exercise-${number}.
                       DISCOVERY_TIMEOUT 60 PROPERTIES LABELS exercise-${number})

  add_library(exercise_${number}_render_objects OBJECT ${dir}/render.cpp)
  target_link_libraries(exercise_${number}_render_objects PUBLIC exercise_${number}_interface)
  add_executable(exercise_${number}_render $<TARGET_OBJECTS:exercise_${number}_render_objects>)
  target_link_libraries(exercise_${number}_render PRIVATE exercise_${number}_student)
  add_test(NAME exercise-${number}.golden
           COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:exercise_${number}_render>
                   -DBROUGHAM=${exercise_brougham} -DSCENE=${dir}/scene.toml
                   -DGOLDEN=${dir}/golden.png -DOUT=${CMAKE_CURRENT_BINARY_DIR}/exercise-${number}.png
                   "-DCOMPARE=${arg_COMPARE}" -P ${CMAKE_CURRENT_SOURCE_DIR}/common/golden_test.cmake)
  set_tests_properties(exercise-${number}.golden PROPERTIES LABELS exercise-${number} TIMEOUT 120)
  set(exercise_${number}_dir ${dir} PARENT_SCOPE)
  set(exercise_${number}_compare ${arg_COMPARE} PARENT_SCOPE)
endfunction()

# A right answer written otherwise than brougham's rounds differently: one 8-bit code on a few
# pixels, which passes (--warn at the --fail default of 0.004, just above one code).
brougham_exercise(1 1-quaternion-matrix STUDENT rotation_matrix.cpp COMPARE --warn 0.004)
# Overdraw counts are whole numbers of fragments, one 8-bit code apart: no tolerance at all.
brougham_exercise(2 2-edge-functions STUDENT edge_function.cpp
                  COMPARE --fail 0 --fail-percent 0 --warn 0)
# Each pixel shows a light or a dark square: a right answer rounding otherwise than brougham's
# may put a pixel on a square's edge into its neighbour, so 0.5 % of the pixels may differ
# (screen-space interpolation changes 17 %).
brougham_exercise(3 3-perspective-interpolation STUDENT perspective_correct.cpp
                  COMPARE --fail-percent 0.5)
brougham_exercise(4 4-blinn-phong STUDENT my_blinn_phong.cpp COMPARE --warn 0.004)

if(BROUGHAM_EXERCISE_SOLUTIONS)
  add_subdirectory(grading)
endif()
