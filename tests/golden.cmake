# The project's golden suite (docs/design.md §5, tests/README.md): one CTest test per scene,
# `golden.<stem>`, running
#   brougham check scenes/<stem>.toml --golden golden_images --report <build>/check-report/<stem>
# from the source folder. Scenes are globbed with CONFIGURE_DEPENDS, so a new scene (and its
# golden, made with `brougham check --update`) is picked up by the next build.
# In this suite a WARNING (exit 1) is reported and passes; anything worse fails.
#
# This file has two modes: included from tests/CMakeLists.txt it registers the tests; run as
# `cmake -DBROUGHAM=... -DSCENE=... -DGOLDEN=... -DREPORT=... -P golden.cmake` it runs one check
# and maps its exit code to the suite's rule.

if(CMAKE_SCRIPT_MODE_FILE)
  execute_process(COMMAND ${BROUGHAM} check ${SCENE} --golden ${GOLDEN} --report ${REPORT}
                  RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    return()
  elseif(rc EQUAL 1)
    message(WARNING "${SCENE}: WARNING (passes in the project's suite); look at "
                    "${REPORT}/index.html")
    return()
  endif()
  message(FATAL_ERROR "${SCENE}: brougham check exited ${rc}; review ${REPORT}/index.html, "
                      "then accept with `brougham check ${SCENE} --golden ${GOLDEN} --update` "
                      "if the change is intended (tests/README.md)")
endif()

file(GLOB golden_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.toml)
list(SORT golden_scenes)
foreach(scene ${golden_scenes})
  get_filename_component(stem ${scene} NAME_WE)
  add_test(NAME golden.${stem}
           COMMAND ${CMAKE_COMMAND} -DBROUGHAM=$<TARGET_FILE:brougham>
                   -DSCENE=scenes/${stem}.toml -DGOLDEN=golden_images
                   -DREPORT=${PROJECT_BINARY_DIR}/check-report/${stem}
                   -P ${CMAKE_CURRENT_LIST_FILE}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(golden.${stem} PROPERTIES LABELS golden TIMEOUT 300)
endforeach()

# The report in a real browser: headless Chromium loads a report with a failing and a passing
# scene, checks every image decoded and failures come first, and saves a screenshot in
# <build>/check-report-browser/. Skipped (exit 77) when chromium is not installed.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME check_report.browser
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/check_report_browser_test.py
                   --brougham $<TARGET_FILE:brougham> --source ${PROJECT_SOURCE_DIR}
                   --out ${PROJECT_BINARY_DIR}/check-report-browser)
  set_tests_properties(check_report.browser PROPERTIES LABELS "golden;browser" TIMEOUT 180
                                                       SKIP_RETURN_CODE 77)
endif()
