# The files docs/ and exercises/ show whole are the repository's own (tests/doc_files.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME doc_files
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/doc_files.py ${PROJECT_SOURCE_DIR})
set_tests_properties(doc_files PROPERTIES LABELS "unit;docs")
