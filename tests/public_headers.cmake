# Public headers are self-contained (docs/design.md §1): each compiles alone, as the first and only
# include of a translation unit, with nothing but what brougham::brougham_core gives a consumer
# (its include directories and dependencies; no project-specific definitions). The one-line
# sources are generated here; the public_headers_self_contained test builds them.
file(GLOB_RECURSE public_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/brougham/*.hpp)
list(APPEND public_headers brougham/core/version.hpp) # generated into the build, installed too
set(header_check_sources "")
foreach(header ${public_headers})
  string(MAKE_C_IDENTIFIER ${header} name)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include <${header}>\n")
  list(APPEND header_check_sources ${source})
endforeach()
add_library(brougham_header_check OBJECT EXCLUDE_FROM_ALL ${header_check_sources})
target_link_libraries(brougham_header_check PRIVATE brougham_core brougham_warnings)
target_compile_options(brougham_header_check PRIVATE -O0) # only parsing matters here
add_test(NAME public_headers_self_contained
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target brougham_header_check)
set_tests_properties(public_headers_self_contained PROPERTIES LABELS headers TIMEOUT 600)
