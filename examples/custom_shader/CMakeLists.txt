# A student's own brougham with a toon shader, built against an installed brougham only:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<brougham's install prefix>
#   cmake --build build
#   ./build/my_brougham check scenes --golden golden_images
cmake_minimum_required(VERSION 3.25)
project(my_brougham LANGUAGES CXX)

find_package(brougham 0.2 REQUIRED)

add_executable(my_brougham main.cpp)
target_link_libraries(my_brougham PRIVATE brougham::brougham_cli)
