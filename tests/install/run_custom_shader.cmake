# Run by the install_custom_shader test (tests/install.cmake) in script mode:
#   cmake -D BUILD_DIR=... -D SOURCE_DIR=... -D WORK_DIR=... -D GENERATOR=... -D CXX_COMPILER=...
#         -P run_custom_shader.cmake
# examples/custom_shader as a student builds it: brougham installed into a scratch prefix, the
# example configured against that prefix alone and built, then its own `check` run on its scenes
# and goldens. Nothing of this build tree is on the example's paths, and the installed library
# holds no path into it, so a plugin found only in the build tree fails `check` (which reads the
# goldens through the plugin). The example is built without optimization: only its shader is
# compiled there, and one small scene is drawn, so the test stays short.
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_custom_shader.cmake: ${var} is not set")
  endif()
endforeach()

# Runs a command; `expect` is "pass" (exit 0) or "fail" (any other exit code).
function(step what expect)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${what}:\n${out}${err}")
  if(expect STREQUAL "pass" AND NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc})")
  elseif(expect STREQUAL "fail" AND rc EQUAL 0)
    message(FATAL_ERROR "${what} succeeded; it must fail")
  endif()
endfunction()

set(example ${SOURCE_DIR}/examples/custom_shader)
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(MAKE_DIRECTORY ${WORK_DIR}/no_plugin)

step("install" pass ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
step("configure the example" pass ${CMAKE_COMMAND} -S ${example} -B ${build} -G ${GENERATOR}
     -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
step("build the example" pass ${CMAKE_COMMAND} --build ${build})
set(check ${build}/my_brougham check ${example}/scenes --golden ${example}/golden_images)
step("the example's check" pass ${CMAKE_COMMAND} -E env --unset=BROUGHAM_PLUGIN_DIR ${check}
     --report ${WORK_DIR}/report)
# BROUGHAM_PLUGIN_DIR is the only place looked in when set: a folder without the plugin fails.
step("check with BROUGHAM_PLUGIN_DIR naming a folder without the plugin" fail
     ${CMAKE_COMMAND} -E env BROUGHAM_PLUGIN_DIR=${WORK_DIR}/no_plugin ${check}
     --report ${WORK_DIR}/report_no_plugin)
# The page's picture is the example's golden (docs/render_docs_images.sh draws it with the
# example's program): every decoded value the same, whatever metadata each file carries.
step("docs/images/toon.png is the example's golden" pass ${CMAKE_COMMAND} -E env
     --unset=BROUGHAM_PLUGIN_DIR ${build}/my_brougham compare ${SOURCE_DIR}/docs/images/toon.png
     ${example}/golden_images/toon_torus.png)
