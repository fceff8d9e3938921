# One static library per stage. Each links only the stages whose output it
# consumes, so the one-way data flow Scene -> Plan -> GLSL -> SPIR-V -> results
# is enforced by the linker, not by convention.
function(phongc_stage name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(phongc_${name} STATIC ${ARG_SOURCES})
  target_include_directories(phongc_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(phongc_${name} PUBLIC ${ARG_DEPENDS})
endfunction()

# Stages are listed explicitly once all exist; until then, those present.
foreach(stage common scene load analyse emit compile optimise run reference compare pipeline cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt AND NOT stage IN_LIST PHONGC_SKIP)
    add_subdirectory(${stage})
  endif()
endforeach()
