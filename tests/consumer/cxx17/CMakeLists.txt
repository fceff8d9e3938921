# An engine pinned to C++17 that links phongc's C++ API: hello_library
# (phongc::library, static) and hello_shared (phongc::shared), each for the
# component found: -DPHONGC_COMPONENTS=library;shared (the default) or one.
cmake_minimum_required(VERSION 3.25)
project(phongc_cxx17 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(PHONGC_COMPONENTS library shared CACHE STRING "The phongc components to find and link")
find_package(phongc 0.1 REQUIRED COMPONENTS ${PHONGC_COMPONENTS})
foreach(form IN LISTS PHONGC_COMPONENTS)
  add_executable(hello_${form} main.cpp)
  target_link_libraries(hello_${form} PRIVATE phongc::${form})
  target_compile_definitions(hello_${form} PRIVATE HELLO_SCENE="${CMAKE_CURRENT_SOURCE_DIR}/studio.json")
endforeach()
