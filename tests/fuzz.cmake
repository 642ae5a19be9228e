# Fuzzing (docs/robustness.md).
#
# Always: the harnesses join the unit-test binary, where
# tests/robustness_fuzz_regressions_test.cpp replays every input under tests/fuzz/regressions/
# (each one a crasher fuzzing once found, fixed since).
#
# With BROUGHAM_FUZZ=ON (the `fuzz` preset: clang, -fsanitize=fuzzer-no-link,address,undefined
# and BROUGHAM_VENDORED_PARSERS so tinyobjloader and toml++ are instrumented too): one libFuzzer
# executable per harness, and a CTest test per target, label `fuzz`, that runs it for
# BROUGHAM_FUZZ_SECONDS from the seed corpus tests/fuzz/corpus/<target>/ (plus, for obj, the
# OBJ files of BROUGHAM_MODELS_DIR/tinyobjloader when present). New inputs go to the build tree's
# corpus, never to the source tree. A crash fails the test and leaves crash-* in
# <build>/fuzz-artifacts/<target>/: fix the bug, then add the file to tests/fuzz/regressions/.
option(BROUGHAM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
set(BROUGHAM_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under ctest -L fuzz")
# CI fuzzes deterministically: a fixed seed and a fixed number of inputs (whichever of the two
# bounds comes first), so a run that passed once passes again on the same commit, and a new
# finding comes from a code change, not from luck. Raise both for a longer search.
set(BROUGHAM_FUZZ_RUNS 20000 CACHE STRING "Inputs each fuzz target tries under ctest -L fuzz")
set(BROUGHAM_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed for ctest -L fuzz")

target_sources(brougham_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_harnesses.cpp)

if(BROUGHAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BROUGHAM_FUZZ needs clang (libFuzzer): use the `fuzz` preset")
  endif()
  set(shared_tinyobj_models "${BROUGHAM_MODELS_DIR}/tinyobjloader/models")
  foreach(target scene overrides obj image_compare png_texture)
    add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${target}.cpp
                                  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_harnesses.cpp)
    target_link_libraries(fuzz_${target} PRIVATE brougham_core brougham_warnings)
    target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                      ${PROJECT_SOURCE_DIR}/src)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set(work_corpus ${CMAKE_BINARY_DIR}/fuzz-corpus/${target})
    set(artifacts ${CMAKE_BINARY_DIR}/fuzz-artifacts/${target})
    # Only folders that exist: git keeps no empty folder, and libFuzzer stops at a missing one.
    set(seeds)
    foreach(folder corpus regressions)
      if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${folder}/${target})
        list(APPEND seeds ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${folder}/${target})
      endif()
    endforeach()
    if(target STREQUAL "obj" AND EXISTS ${shared_tinyobj_models})
      list(APPEND seeds ${shared_tinyobj_models})
    endif()
    # -rss_limit_mb: an input that makes the code allocate gigabytes is a finding too (the
    # resource limits of docs/robustness.md); -timeout: one input taking seconds is a hang.
    # The text targets get a dictionary of their format's tokens (tests/fuzz/dict/) and inputs
    # long enough to nest past the text guard's limit or hold a face of a few hundred corners.
    set(dictionary_options)
    if(target STREQUAL "scene" OR target STREQUAL "overrides")
      set(dictionary_options -dict=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/dict/scene.dict -max_len=16384)
    elseif(target STREQUAL "obj")
      set(dictionary_options -dict=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/dict/obj.dict -max_len=16384)
    endif()
    file(MAKE_DIRECTORY ${work_corpus} ${artifacts})
    add_test(NAME fuzz_${target}
             COMMAND $<TARGET_FILE:fuzz_${target}> -max_total_time=${BROUGHAM_FUZZ_SECONDS}
                     -runs=${BROUGHAM_FUZZ_RUNS} -seed=${BROUGHAM_FUZZ_SEED}
                     -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 ${dictionary_options}
                     -artifact_prefix=${artifacts}/ ${work_corpus} ${seeds})
    math(EXPR ctest_timeout "${BROUGHAM_FUZZ_SECONDS} + 120")
    set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz TIMEOUT ${ctest_timeout}
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/lsan.supp")
  endforeach()
endif()
