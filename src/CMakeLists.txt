# The library, one target a layer (docs/architecture.md); a layer links only the layers below it,
# so a lower layer that includes a higher one fails to link, and scripts/check-layers.py checks
# the includes themselves:
#   swarmbuild::core         lattice -> shape -> world -> algorithms -> sim (+ output), std only
#   swarmbuild::experiments  run(), invariants, §6 experiments, sweeps, configs (toml++, json)
#   swarmbuild::io           shape files (libpng), JSON summaries
#   swarmbuild::render       terminal, pictures (cairo), traces (zlib), HTML replay, video

function(swarmbuild_layer target alias)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${ARGN})
  add_library(${target} STATIC ${sources})
  add_library(swarmbuild::${alias} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${alias} OUTPUT_NAME swarmbuild_${alias})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE ${SWARMBUILD_WARNINGS})
endfunction()

# --- core ------------------------------------------------------------------------------------
set(SWARMBUILD_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
add_custom_target(swarmbuild_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${SWARMBUILD_VERSION_CPP}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${SWARMBUILD_VERSION_CPP}
  COMMENT "Recording the version and git commit")
swarmbuild_layer(swarmbuild_core core lattice/*.cpp shape/*.cpp world/*.cpp algorithms/*.cpp sim/*.cpp output/*.cpp)
target_sources(swarmbuild_core PRIVATE ${SWARMBUILD_VERSION_CPP})
# rewritten at every commit: in a unity build (scripts/test.sh) it is compiled alone, not in a batch
set_source_files_properties(${SWARMBUILD_VERSION_CPP} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_dependencies(swarmbuild_core swarmbuild_version_info)
# dlopen for plug-ins (algorithms/plugin_loader.hpp)
target_link_libraries(swarmbuild_core PRIVATE fmt::fmt OpenSSL::Crypto ${CMAKE_DL_LIBS})

# --- plugin: what a plug-in compiles against (the headers, C++20, position-independent code); it
# links none of the libraries, whose symbols the program that loads it provides (docs/plugins.md)
add_library(swarmbuild_plugin INTERFACE)
add_library(swarmbuild::plugin ALIAS swarmbuild_plugin)
set_target_properties(swarmbuild_plugin PROPERTIES EXPORT_NAME plugin INTERFACE_POSITION_INDEPENDENT_CODE ON)
target_include_directories(swarmbuild_plugin INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(swarmbuild_plugin INTERFACE cxx_std_20)

# --- experiments (toml++ for sweep and run configs) -----------------------------------------
swarmbuild_layer(swarmbuild_experiments experiments experiments/*.cpp)
target_link_libraries(swarmbuild_experiments PUBLIC swarmbuild_core nlohmann_json::nlohmann_json Threads::Threads
                                             PRIVATE fmt::fmt tomlplusplus::tomlplusplus)

# --- io (libpng for PNG shape files) ----------------------------------------------------------
swarmbuild_layer(swarmbuild_io io io/*.cpp)
target_link_libraries(swarmbuild_io PUBLIC swarmbuild_experiments nlohmann_json::nlohmann_json PRIVATE fmt::fmt PNG::PNG)

# --- render (cairo, zlib, the HTML viewer) ---------------------------------------------------
# Snapshots, panels and video frames are drawn with cairo; traces are deflated with zlib; the
# replay viewer (src/render/viewer.html) is compiled in as a string, regenerated when it changes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(ZLIB REQUIRED)
swarmbuild_layer(swarmbuild_render render render/*.cpp)
set(SWARMBUILD_VIEWER_HTML ${CMAKE_CURRENT_SOURCE_DIR}/render/viewer.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SWARMBUILD_VIEWER_HTML})
file(READ ${SWARMBUILD_VIEWER_HTML} SWARMBUILD_VIEWER_TEXT)
set(SWARMBUILD_VIEWER_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_html.cpp)
file(CONFIGURE OUTPUT ${SWARMBUILD_VIEWER_CPP} @ONLY CONTENT
  "// generated from src/render/viewer.html by src/CMakeLists.txt; do not edit\n#include <string_view>\nnamespace swarmbuild::render::detail {\nextern const std::string_view kViewerHtml;\nconst std::string_view kViewerHtml = R\"swbviewer(@SWARMBUILD_VIEWER_TEXT@)swbviewer\";\n}  // namespace swarmbuild::render::detail\n")
set_source_files_properties(${SWARMBUILD_VIEWER_CPP} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
target_sources(swarmbuild_render PRIVATE ${SWARMBUILD_VIEWER_CPP})
target_link_libraries(swarmbuild_render PUBLIC swarmbuild_io PRIVATE fmt::fmt PkgConfig::CAIRO ZLIB::ZLIB)
