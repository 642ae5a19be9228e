# The dependency rule between the parts (docs/design.md): no include reaches up.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME include_layers
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/include_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(include_layers PROPERTIES LABELS "unit;layers")
