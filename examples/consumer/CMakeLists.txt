# A program built against the *installed* brougham package, the way a course or another project
# uses it:  cmake -S examples/consumer -B build -DCMAKE_PREFIX_PATH=<brougham's install prefix>
cmake_minimum_required(VERSION 3.25)
project(brougham_consumer LANGUAGES CXX)

find_package(brougham 0.2 REQUIRED)

add_executable(brougham_consumer main.cpp)
target_link_libraries(brougham_consumer PRIVATE brougham::brougham_core)
