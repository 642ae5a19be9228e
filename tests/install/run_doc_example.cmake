# Run by the install_doc_example test (tests/install.cmake) in script mode:
#   cmake -D BUILD_DIR=... -D SOURCE_DIR=... -D WORK_DIR=... -D GENERATOR=... -D CXX_COMPILER=...
#         -P run_doc_example.cmake
# Follows docs/write-your-own-shader.md as a student would: install brougham into a prefix,
# put the page's files (docs/examples/toon/) and a mesh of brougham's (scenes/meshes/torus.obj)
# in an empty folder, build the program against the installed package alone, run it on the
# page's scene, and require the very picture the page shows (docs/images/toon.png, made by
# docs/render_docs_images.sh the same way).
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_doc_example.cmake: ${var} is not set")
  endif()
endforeach()

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${what}:\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc})")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(folder ${WORK_DIR}/my_toon)
file(MAKE_DIRECTORY ${folder})
file(GLOB page_files ${SOURCE_DIR}/docs/examples/toon/*)
file(COPY ${page_files} ${SOURCE_DIR}/scenes/meshes/torus.obj DESTINATION ${folder})

step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
step("configure" ${CMAKE_COMMAND} -S ${folder} -B ${folder}/build -G ${GENERATOR}
     -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
step("build" ${CMAKE_COMMAND} --build ${folder}/build)
step("run" ${folder}/build/my_toon ${folder}/toon.toml ${folder}/toon.png)
step("the page's picture" ${CMAKE_COMMAND} -E compare_files ${folder}/toon.png
     ${SOURCE_DIR}/docs/images/toon.png)
