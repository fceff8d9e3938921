# phongc as a C++ library: include/phongc/phongc.hpp, which includes only
# standard headers, so a consumer sees none of the stages' headers. Static,
# like the stages it links; xxHash is used header-only (hash.cpp), so it
# adds nothing to link.
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED)
add_library(phongc_library STATIC compiler.cpp options.cpp canonical.cpp cache.cpp build_id.cpp hash.cpp version.cpp)
add_library(phongc::library ALIAS phongc_library)
target_include_directories(phongc_library
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal ${XXHASH_INCLUDE_DIR})
# bridge/api/options.h maps the public options onto the stages' types; the
# CLI in this tree shares it (one meaning per option). It names stage headers,
# so it is neither installed nor seen by a consumer of the package.
target_include_directories(phongc_library PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/bridge>)
target_link_libraries(phongc_library PRIVATE phongc_load phongc_pipeline fmt::fmt)
target_compile_definitions(phongc_library PRIVATE PHONGC_VERSION="${PROJECT_VERSION}")
