# One static library per stage. Each links only the stages whose output it
# consumes, so the one-way data flow Scene -> Plan -> GLSL -> SPIR-V -> results
# is enforced by the linker, not by convention.
function(phongc_stage name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(phongc_${name} STATIC ${ARG_SOURCES})
  target_include_directories(phongc_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(phongc_${name} PUBLIC ${ARG_DEPENDS})
endfunction()

add_subdirectory(common)
add_subdirectory(scene)
add_subdirectory(load)
add_subdirectory(analyse)
add_subdirectory(emit)
add_subdirectory(compile)
add_subdirectory(optimise)
add_subdirectory(values)
add_subdirectory(run)
add_subdirectory(reference)
add_subdirectory(compare)
add_subdirectory(pipeline)
add_subdirectory(cli)
add_subdirectory(report)
