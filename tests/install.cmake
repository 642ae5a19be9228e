# The installed package works for a user: `cmake --install` this build into a scratch prefix
# under the build directory, then configure, build and run examples/consumer against it with
# CMAKE_PREFIX_PATH (find_package(brougham) -> brougham::brougham_core).
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND}
                 -D BUILD_DIR=${PROJECT_BINARY_DIR}
                 -D CONSUMER_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/consumer
                 -D WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                 -D GENERATOR=${CMAKE_GENERATOR}
                 -D CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 900)

# examples/custom_shader built against the installed package alone, its own `check` passing on
# its scene and golden (docs/write-your-own-shader.md shows its files).
add_test(NAME install_custom_shader
         COMMAND ${CMAKE_COMMAND}
                 -D BUILD_DIR=${PROJECT_BINARY_DIR}
                 -D SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -D WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_custom_shader
                 -D GENERATOR=${CMAKE_GENERATOR}
                 -D CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_custom_shader.cmake)
set_tests_properties(install_custom_shader PROPERTIES LABELS install TIMEOUT 900)
