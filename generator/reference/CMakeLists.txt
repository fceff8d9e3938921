add_library(phongc_reference INTERFACE)
target_include_directories(phongc_reference INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(phongc_reference INTERFACE phongc_scene)
