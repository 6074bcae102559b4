# A tiny client project: proves that an installed quintess is usable through find_package.
cmake_minimum_required(VERSION 3.25)
project(quintess_consumer LANGUAGES CXX)
find_package(quintess 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE quintess::quintess)
