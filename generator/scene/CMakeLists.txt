add_library(phongc_scene INTERFACE)
target_include_directories(phongc_scene INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
