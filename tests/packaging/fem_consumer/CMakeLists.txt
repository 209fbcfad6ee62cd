# Another project consuming the installed fem with find_package (CMAKE_PREFIX_PATH: the prefix).
cmake_minimum_required(VERSION 3.20)
project(fem_consumer LANGUAGES CXX)
find_package(fem 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fem::fem)
