# Another project consuming the installed bem with find_package (CMAKE_PREFIX_PATH: the prefix).
cmake_minimum_required(VERSION 3.20)
project(bem_consumer LANGUAGES CXX)
find_package(bem 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE bem::bem)
