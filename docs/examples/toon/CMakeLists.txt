# The program of docs/write-your-own-shader.md, built against an installed brougham:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<brougham's install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(my_toon LANGUAGES CXX)

find_package(brougham 0.2 REQUIRED)

add_executable(my_toon main.cpp)
target_link_libraries(my_toon PRIVATE brougham::brougham_core)
