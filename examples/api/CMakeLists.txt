# A program that uses an installed phongc:
#   cmake -S examples/api -B build-example -DCMAKE_PREFIX_PATH=/where/phongc/is/installed
cmake_minimum_required(VERSION 3.25)
project(phongc_api_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(phongc REQUIRED)
add_executable(phongc_api_example main.cpp)
target_link_libraries(phongc_api_example PRIVATE phongc::library)
target_compile_definitions(phongc_api_example PRIVATE
  PHONGC_EXAMPLE_SCENE="${CMAKE_CURRENT_SOURCE_DIR}/../studio.json")
