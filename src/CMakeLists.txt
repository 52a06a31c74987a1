# The core library: one static library, modules as folders, dependencies pointing one way
# (lattice -> shape -> world -> algorithms -> sim -> experiments -> io -> render).
file(GLOB_RECURSE SWARMBUILD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(swarmbuild_core STATIC ${SWARMBUILD_SOURCES})
add_library(swarmbuild::core ALIAS swarmbuild_core)
target_include_directories(swarmbuild_core PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(swarmbuild_core PRIVATE ${SWARMBUILD_WARNINGS})
target_link_libraries(swarmbuild_core PUBLIC fmt::fmt nlohmann_json::nlohmann_json PNG::PNG Threads::Threads)

# --- render (cairo, zlib, the HTML viewer) ---------------------------------------------------
# Snapshots, panels and video frames are drawn with cairo; traces are deflated with zlib; the
# replay viewer (src/render/viewer.html) is compiled in as a string, regenerated when it changes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(ZLIB REQUIRED)
set(SWARMBUILD_VIEWER_HTML ${CMAKE_CURRENT_SOURCE_DIR}/render/viewer.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SWARMBUILD_VIEWER_HTML})
file(READ ${SWARMBUILD_VIEWER_HTML} SWARMBUILD_VIEWER_TEXT)
set(SWARMBUILD_VIEWER_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_html.cpp)
file(CONFIGURE OUTPUT ${SWARMBUILD_VIEWER_CPP} @ONLY CONTENT
  "// generated from src/render/viewer.html by src/CMakeLists.txt; do not edit\n#include <string_view>\nnamespace swarmbuild::render::detail {\nextern const std::string_view kViewerHtml;\nconst std::string_view kViewerHtml = R\"swbviewer(@SWARMBUILD_VIEWER_TEXT@)swbviewer\";\n}  // namespace swarmbuild::render::detail\n")
set_source_files_properties(${SWARMBUILD_VIEWER_CPP} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
target_sources(swarmbuild_core PRIVATE ${SWARMBUILD_VIEWER_CPP})
target_link_libraries(swarmbuild_core PUBLIC PkgConfig::CAIRO ZLIB::ZLIB)
# --- end render --------------------------------------------------------------------------------

# --- experiments (toml++ for sweep configs) ---------------------------------------------------
# `swarmbuild sweep CONFIG.toml` reads its grid with toml++, which reports line:column positions.
find_package(tomlplusplus REQUIRED)
target_link_libraries(swarmbuild_core PUBLIC tomlplusplus::tomlplusplus)
# --- end experiments ---------------------------------------------------------------------------
