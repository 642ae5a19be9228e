find_package(GTest REQUIRED)
include(GoogleTest)

# Real OBJ models nobody here wrote (the Stanford bunny, Spot, tinyobjloader's edge cases, ...)
# live outside the repository. The tests that read them take the folder from here and skip,
# naming it, when it is absent, so a clone without it still runs green.
if(DEFINED ENV{BROUGHAM_MODELS_DIR})
  set(models_dir_default "$ENV{BROUGHAM_MODELS_DIR}")
else()
  get_filename_component(models_dir_default "${PROJECT_SOURCE_DIR}/../shared/models" ABSOLUTE)
endif()
set(BROUGHAM_MODELS_DIR "${models_dir_default}" CACHE PATH
    "Folder of third-party OBJ models the tests read (default ../shared/models)")

# One GoogleTest binary for every unit test (tests/*_test.cpp).
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
                                         ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
# With the executable's operator new (src/huge_page_allocation.cpp), which its test checks.
add_executable(brougham_tests ${unit_sources} ${PROJECT_SOURCE_DIR}/src/huge_page_allocation.cpp)
target_link_libraries(brougham_tests PRIVATE brougham_core brougham_warnings GTest::gtest_main
                                             tinyobjloader::tinyobjloader PkgConfig::OIIO
                                             nlohmann_json::nlohmann_json)
# ${PROJECT_SOURCE_DIR}/src: a test may check a private piece against the one it stands in for.
target_include_directories(brougham_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
# Most test files include GoogleTest, the standard library's containers and GLM; parsing them
# once for the binary instead of once per file takes about a fifth off each file's compile.
target_precompile_headers(brougham_tests PRIVATE <gtest/gtest.h> <filesystem> <string> <vector>
                          <cmath> <glm/glm.hpp>)
target_compile_definitions(brougham_tests PRIVATE
  BROUGHAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BROUGHAM_MODELS_DIR="${BROUGHAM_MODELS_DIR}"
  BROUGHAM_EXECUTABLE="$<TARGET_FILE:brougham>")
add_dependencies(brougham_tests brougham)
gtest_discover_tests(brougham_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Hashes portable::pow, log2 and exp2 over many inputs, for cpu_independent_bits.cmake.
add_executable(portable_math_probe portable_math_probe.cpp)
target_link_libraries(portable_math_probe PRIVATE brougham_core brougham_warnings)

# Integration, golden and fuzz tests register themselves from their own files.
file(GLOB extra_cmake CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${extra_cmake})
  include(${f})
endforeach()
