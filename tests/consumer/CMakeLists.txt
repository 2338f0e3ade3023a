# A downstream project: uses the installed fuzzy engine through find_package only.
cmake_minimum_required(VERSION 3.25)
project(fuzzytrack_consumer LANGUAGES CXX)
find_package(fuzzytrack 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE fuzzytrack::fuzzy)
target_compile_features(consumer PRIVATE cxx_std_20)
