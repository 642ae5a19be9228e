# Run by the install_consumer test (tests/install.cmake) in script mode:
#   cmake -D BUILD_DIR=... -D CONSUMER_SOURCE_DIR=... -D WORK_DIR=... -D GENERATOR=...
#         -D CXX_COMPILER=... -P run_consumer.cmake
# Each step must succeed; the first failure stops the test with that step's output.
foreach(var BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake: ${var} is not set")
  endif()
endforeach()

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${what}:\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc})")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

# Start clean, so nothing from an earlier run (or the source tree) can satisfy the consumer.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
step("configure consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR}/build
     -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
step("build consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
step("run consumer" ${WORK_DIR}/build/brougham_consumer)
# The plugin is the installed package's, found through the consumer's run path: not the build
# tree's, which this build's library also knows (src/image/oiio_plugin.hpp).
string(REGEX MATCH "OpenImageIO plugin: [^\n]*" plugin_line "${step_output}")
file(REAL_PATH ${prefix} real_prefix)
string(REPLACE "OpenImageIO plugin: " "" plugin "${plugin_line}")
if(plugin STREQUAL "")
  message(FATAL_ERROR "the consumer did not say where its OpenImageIO plugin came from")
endif()
file(REAL_PATH ${plugin} real_plugin)
if(NOT real_plugin MATCHES "^${real_prefix}/")
  message(FATAL_ERROR "the consumer loaded ${plugin}, not the plugin installed in ${prefix}")
endif()
