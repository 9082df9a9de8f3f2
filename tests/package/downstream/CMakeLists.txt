# A downstream project of the installed puma560 package: what a user of the library writes.
# Built by tests/package/downstream_test.sh against `cmake --install` output only.
cmake_minimum_required(VERSION 3.25)
project(puma560_downstream LANGUAGES CXX)

find_package(puma560 0.1 REQUIRED)

add_executable(downstream main.cpp)
# C++20, the include directory and Eigen all come with the imported target.
target_link_libraries(downstream PRIVATE puma560::puma560)
# The installed data file, as the package config names it.
target_compile_definitions(downstream PRIVATE PUMA560_MODEL_FILE="${puma560_MODEL_FILE}")
